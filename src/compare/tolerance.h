// What a comparison must satisfy to pass: per-pixel thresholds with an allowed fraction of failing
// pixels (Filament renderdiff, Blender's `idiff -fail -failpercent`), FLIP bounds on the mean and
// high percentiles (never on the maximum), and a shift radius that absorbs one-pixel raster moves.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compare/metrics.h"

namespace pbr::compare {

enum class Combine { AllOf, AnyOf };

// Every field is optional so flags can be laid over a JSON file (overlay()); the accessors below
// give the effective values.
struct Tolerance {
    std::optional<float> threshold;  // largest absolute per-channel difference, linear light
    std::optional<float> relativeThreshold;  // ... relative to (|ref| + |cand|) / 2
    std::optional<double> failFraction;      // allowed fraction of failing pixels, in [0, 1]
    std::optional<int> shiftRadius;          // search radius in pixels for a matching pixel
    std::optional<double> flipMean, flipP95, flipP99;  // upper bounds on FLIP statistics
    std::optional<Combine> combine;                    // all-of (default) or any-of the checks
    std::optional<bool> compareAlpha;                  // default true
    std::optional<float> pixelsPerDegree;              // FLIP viewing condition, default 67
};

// Fields set in `over` replace those in `base`.
Tolerance overlay(Tolerance base, const Tolerance& over);

// The pixel check runs when any of its parameters is given, or when no FLIP bound is (so a bare
// comparison demands identical pixels).
bool usesPixelCheck(const Tolerance& t);

// A tolerance file: the tolerance, and optionally warn thresholds ("warn": {...}) — the same
// checks, stricter, whose failure makes a passing comparison a warning (exit 3).
struct ToleranceSpec {
    Tolerance fail;
    Tolerance warn;  // only threshold, relative_threshold, fail_fraction and flip bounds
};

// Parses the tolerance JSON format (docs/compare.md). `where` names the source in errors, which
// are InputErrors carrying a JSON pointer, e.g. "tol.json:/flip/mean: expected a number".
ToleranceSpec parseToleranceSpec(std::string_view jsonText, const std::string& where);
ToleranceSpec readToleranceSpec(const std::filesystem::path& path);
Tolerance parseTolerance(std::string_view jsonText, const std::string& where);  // .fail
Tolerance readToleranceFile(const std::filesystem::path& path);                 // .fail

// True if `warn` sets any threshold or bound (else there is no warn check).
bool hasWarnChecks(const Tolerance& warn);

// The tolerance the warn check runs: `warn`'s thresholds and bounds, with the shift radius,
// channels, combine rule, relative threshold (unless warn sets one) and ppd of `fail`.
Tolerance warnTolerance(const Tolerance& warn, const Tolerance& fail);

// Throws InputError if a value is out of range (negative thresholds, fraction outside [0, 1], ...).
void validateTolerance(const Tolerance& t, const std::string& where);

struct CheckOutcome {
    std::string name;  // "pixels", "flip mean", "flip p95", "flip p99", "finite"
    bool pass = false;
    std::string detail;  // measured value against the limit, for people
};

struct Verdict {
    bool pass = false;
    std::vector<CheckOutcome> checks;
    std::vector<std::string> reasons() const;  // the failing checks' details (or all, if passing)
};

// Runs the checks the tolerance enables and combines them (all-of or any-of).
Verdict judge(const Tolerance& t, const PixelMetrics& pixels, const FlipStats& flip);

// The PixelCompareOptions a tolerance implies (thresholds, shift radius, channels).
PixelCompareOptions pixelOptions(const Tolerance& t);

std::string_view toString(Combine c);

}  // namespace pbr::compare
