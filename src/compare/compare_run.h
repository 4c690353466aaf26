// `pbrender compare` without the command-line parser: arguments in, outputs written, exit code
// out. src/cli/compare_command.cpp only maps CLI11 flags onto CompareArgs.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "compare/tolerance.h"

namespace pbr::compare {

struct CompareArgs {
    // Two files, two folders or two frame sequences (compare_pairs.h).
    std::filesystem::path reference, candidate;
    std::optional<std::filesystem::path>
        toleranceFile;  // JSON; flags in `flags`/`warnFlags` override it
    Tolerance flags;
    Tolerance warnFlags;  // --warn-*: over these (but within the tolerance) is a warning, exit 3
    std::optional<std::filesystem::path> mask;
    bool maskAlpha = false;
    // Files for two images; folders (one PNG per pair, by relative name) for folders/sequences.
    std::optional<std::filesystem::path> diffPng, diffAbsPng;
    std::optional<float> diffScale;  // for diffAbsPng; default: the largest difference maps to 1
    std::optional<std::filesystem::path> reportHtml, junitXml;
    bool json = false;  // metrics and verdict as JSON on `out`
    std::string name;   // JUnit test case name (two files) or name prefix (folders); default below
    std::string
        suite;  // JUnit suite name and class name; default "pbrender compare" / "pbrender.compare"
};

// Exit status: kExitOk (every pair passed), kExitWarn (passed, some over a warn threshold),
// kExitFailed (some failed) or kExitBadInput (some pair could not be compared: missing or
// unreadable image, size/channel/kind mismatch). The reports (JUnit <error>, JSON error object,
// HTML) are written in every case, also when the arguments themselves are bad (bad tolerance file,
// a folder against a file): then they hold one error case and the InputError is rethrown. Human
// messages go to `err`; `out` gets only the JSON (with args.json).
int runCompare(const CompareArgs& args, std::ostream& out, std::ostream& err);

}  // namespace pbr::compare
