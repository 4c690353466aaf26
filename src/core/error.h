// The three kinds of failure pbrender reports, and the exit codes they map to.
#pragma once

#include <stdexcept>
#include <string>

namespace pbr {

// Exit codes, documented in README.md and `pbrender --help`.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailed = 1,    // a render or a comparison failed
    kExitBadInput = 2,  // bad usage or bad input (scene, model, image, flags)
    kExitWarn = 3,      // compare: within the tolerance, but over a warn threshold
};

// Bad user input: a file, a JSON pointer or glTF element, and what was expected.
// `where` is e.g. "scenes/a.json:/models/0/path" or "Helmet.gltf: accessors[3]".
class InputError : public std::runtime_error {
public:
    InputError(const std::string& where, const std::string& what)
        : std::runtime_error(where.empty() ? what : where + ": " + what) {}
    explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// The renderer itself failed (device lost, Vulkan error, validation message).
class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An internal invariant was broken: a bug in pbrender, never compiled out.
[[noreturn]] void failCheck(const char* expr, const char* file, int line, const std::string& detail);

}  // namespace pbr

#define PBR_CHECK(cond, detail)                                        \
    do {                                                               \
        if (!(cond)) ::pbr::failCheck(#cond, __FILE__, __LINE__, (detail)); \
    } while (0)
