#include "compare/tolerance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/input_file.h"
#include "core/json_text.h"
#include "core/suggest.h"

namespace pbr::compare {
namespace {

using nlohmann::json;

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

double number(const json& j, const std::string& where, const std::string& pointer) {
    if (!j.is_number())
        throw InputError(where + ":" + pointer, "expected a number, got " + j.dump());
    return j.get<double>();
}

// Rejects keys outside `known`: a misspelt tolerance must not silently become "no tolerance".
void checkKeys(const json& obj, const std::vector<std::string>& known, const std::string& where,
               const std::string& pointer) {
    for (const auto& [key, value] : obj.items()) {
        if (std::find(known.begin(), known.end(), key) == known.end())
            throw InputError(where + ":" + pointer + "/" + key,
                             unknownNameMessage("tolerance key", key, known));
    }
}

void parseFlip(const json& flip, const std::string& where, const std::string& at, Tolerance& t) {
    if (!flip.is_object()) throw InputError(where + ":" + at + "/flip", "expected an object");
    checkKeys(flip, {"mean", "p95", "p99", "ppd"}, where, at + "/flip");
    if (flip.contains("mean")) t.flipMean = number(flip["mean"], where, at + "/flip/mean");
    if (flip.contains("p95")) t.flipP95 = number(flip["p95"], where, at + "/flip/p95");
    if (flip.contains("p99")) t.flipP99 = number(flip["p99"], where, at + "/flip/p99");
    if (flip.contains("ppd"))
        t.pixelsPerDegree = float(number(flip["ppd"], where, at + "/flip/ppd"));
}

void requireRange(const std::optional<double>& v, double lo, double hi, const std::string& where,
                  const char* name) {
    if (v && !(*v >= lo && *v <= hi))
        throw InputError(where, std::string(name) + " must be in [" + format("%g", lo) + ", " +
                                    format("%g", hi) + "], got " + format("%g", *v));
}

std::optional<double> widen(const std::optional<float>& v) {
    return v ? std::optional<double>(*v) : std::nullopt;
}

CheckOutcome bound(const char* name, double value, double limit) {
    return {name, value <= limit,
            std::string(name) + " " + format("%.6f", value) + (value <= limit ? " <= " : " > ") +
                format("%.6f", limit)};
}

}  // namespace

Tolerance overlay(Tolerance base, const Tolerance& over) {
    auto take = [](auto& dst, const auto& src) {
        if (src) dst = src;
    };
    take(base.threshold, over.threshold);
    take(base.relativeThreshold, over.relativeThreshold);
    take(base.failFraction, over.failFraction);
    take(base.shiftRadius, over.shiftRadius);
    take(base.flipMean, over.flipMean);
    take(base.flipP95, over.flipP95);
    take(base.flipP99, over.flipP99);
    take(base.combine, over.combine);
    take(base.compareAlpha, over.compareAlpha);
    take(base.pixelsPerDegree, over.pixelsPerDegree);
    return base;
}

bool usesPixelCheck(const Tolerance& t) {
    const bool anyFlip = t.flipMean || t.flipP95 || t.flipP99;
    return t.threshold || t.relativeThreshold || t.failFraction || t.shiftRadius || !anyFlip;
}

PixelCompareOptions pixelOptions(const Tolerance& t) {
    return {t.threshold.value_or(0.0f), t.relativeThreshold.value_or(0.0f),
            t.shiftRadius.value_or(0), t.compareAlpha.value_or(true) ? 4 : 3};
}

namespace {

// The pixel thresholds and FLIP bounds of `j` (the top level, or the "warn" object).
void parseThresholds(const json& j, const std::string& where, const std::string& at, Tolerance& t) {
    if (j.contains("threshold"))
        t.threshold = float(number(j["threshold"], where, at + "/threshold"));
    if (j.contains("relative_threshold"))
        t.relativeThreshold =
            float(number(j["relative_threshold"], where, at + "/relative_threshold"));
    if (j.contains("fail_fraction"))
        t.failFraction = number(j["fail_fraction"], where, at + "/fail_fraction");
    if (j.contains("flip")) parseFlip(j["flip"], where, at, t);
}

}  // namespace

ToleranceSpec parseToleranceSpec(std::string_view text, const std::string& where) {
    const json j = parseJsonText(text, where);
    if (!j.is_object()) throw InputError(where, "expected a JSON object of tolerances");
    checkKeys(j,
              {"threshold", "relative_threshold", "fail_fraction", "shift_radius", "flip",
               "combine", "compare_alpha", "warn"},
              where, "");
    ToleranceSpec spec;
    Tolerance& t = spec.fail;
    parseThresholds(j, where, "", t);
    if (j.contains("shift_radius")) {
        const json& r = j["shift_radius"];
        if (!r.is_number_integer())
            throw InputError(where + ":/shift_radius", "expected an integer");
        t.shiftRadius = r.get<int>();
    }
    if (j.contains("combine")) {
        const json& c = j["combine"];
        if (c == "all-of")
            t.combine = Combine::AllOf;
        else if (c == "any-of")
            t.combine = Combine::AnyOf;
        else
            throw InputError(where + ":/combine",
                             "expected \"all-of\" or \"any-of\", got " + c.dump());
    }
    if (j.contains("compare_alpha")) {
        if (!j["compare_alpha"].is_boolean())
            throw InputError(where + ":/compare_alpha", "expected true or false");
        t.compareAlpha = j["compare_alpha"].get<bool>();
    }
    validateTolerance(t, where);
    if (j.contains("warn")) {
        const json& w = j["warn"];
        if (!w.is_object())
            throw InputError(where + ":/warn", "expected an object of warn thresholds");
        checkKeys(w, {"threshold", "relative_threshold", "fail_fraction", "flip"}, where, "/warn");
        parseThresholds(w, where, "/warn", spec.warn);
        if (spec.warn.pixelsPerDegree)
            throw InputError(where + ":/warn/flip/ppd",
                             "the viewing condition is set once, in /flip/ppd");
        validateTolerance(spec.warn, where + ":/warn");
    }
    return spec;
}

Tolerance parseTolerance(std::string_view text, const std::string& where) {
    return parseToleranceSpec(text, where).fail;
}

ToleranceSpec readToleranceSpec(const std::filesystem::path& path) {
    // Bounded and regular files only: a FIFO or /dev/zero as --tolerance must not block or grow.
    return parseToleranceSpec(readInputFile(path, kMaxToleranceFileBytes, "a tolerance file"), path.string());
}

Tolerance readToleranceFile(const std::filesystem::path& path) {
    return readToleranceSpec(path).fail;
}

bool hasWarnChecks(const Tolerance& w) {
    return w.threshold || w.relativeThreshold || w.failFraction || w.flipMean || w.flipP95 ||
           w.flipP99;
}

Tolerance warnTolerance(const Tolerance& warn, const Tolerance& fail) {
    Tolerance t = warn;
    t.shiftRadius = fail.shiftRadius;
    t.compareAlpha = fail.compareAlpha;
    t.combine = fail.combine;
    t.pixelsPerDegree = fail.pixelsPerDegree;
    const bool pixelCheck = warn.threshold || warn.relativeThreshold || warn.failFraction;
    if (pixelCheck && !t.relativeThreshold) t.relativeThreshold = fail.relativeThreshold;
    if (pixelCheck && !t.threshold) t.threshold = fail.threshold;
    return t;
}

void validateTolerance(const Tolerance& t, const std::string& where) {
    constexpr double kHuge = 1e30;
    requireRange(widen(t.threshold), 0.0, kHuge, where, "threshold");
    requireRange(widen(t.relativeThreshold), 0.0, kHuge, where, "relative threshold");
    requireRange(t.failFraction, 0.0, 1.0, where, "fail fraction");
    requireRange(t.flipMean, 0.0, 1.0, where, "FLIP mean bound");
    requireRange(t.flipP95, 0.0, 1.0, where, "FLIP p95 bound");
    requireRange(t.flipP99, 0.0, 1.0, where, "FLIP p99 bound");
    requireRange(widen(t.pixelsPerDegree), 1.0, 1000.0, where, "pixels per degree");
    if (t.shiftRadius && (*t.shiftRadius < 0 || *t.shiftRadius > 16))
        throw InputError(where,
                         "shift radius must be in [0, 16], got " + std::to_string(*t.shiftRadius));
}

std::vector<std::string> Verdict::reasons() const {
    std::vector<std::string> out;
    for (const CheckOutcome& c : checks)
        if (pass || !c.pass) out.push_back((c.pass ? "ok: " : "FAIL: ") + c.detail);
    return out;
}

Verdict judge(const Tolerance& t, const PixelMetrics& pixels, const FlipStats& flip) {
    Verdict v;
    if (usesPixelCheck(t)) {
        const double allowed = t.failFraction.value_or(0.0);
        const PixelCompareOptions& o = pixels.options;
        std::string detail = std::to_string(pixels.failing) + " of " +
                             std::to_string(pixels.comparedPixels) + " pixels (" +
                             format("%.4f%%", 100.0 * pixels.failingFraction()) +
                             ") differ by more than " + format("%g", o.threshold);
        if (o.relativeThreshold > 0)
            detail += " and " + format("%g", o.relativeThreshold) + " relative";
        if (o.shiftRadius > 0) detail += " within shift radius " + std::to_string(o.shiftRadius);
        detail += "; allowed " + format("%.4f%%", 100.0 * allowed);
        if (pixels.failing > 0)
            detail += "; max difference " + format("%g", pixels.maxAbs) + " at (" +
                      std::to_string(pixels.maxX) + ", " + std::to_string(pixels.maxY) +
                      ") channel " + std::to_string(pixels.maxChannel);
        v.checks.push_back({"pixels", pixels.failingFraction() <= allowed, detail});
    }
    if (t.flipMean) v.checks.push_back(bound("FLIP mean", flip.mean, *t.flipMean));
    if (t.flipP95) v.checks.push_back(bound("FLIP p95", flip.p95, *t.flipP95));
    if (t.flipP99) v.checks.push_back(bound("FLIP p99", flip.p99, *t.flipP99));
    const bool anyOf = t.combine.value_or(Combine::AllOf) == Combine::AnyOf;
    v.pass = !anyOf;
    for (const CheckOutcome& c : v.checks) v.pass = anyOf ? (v.pass || c.pass) : (v.pass && c.pass);
    // NaN and infinity compare as nothing (a NaN image "matches" itself with difference 0, and FLIP
    // maps it to black), so they are a check of their own that no tolerance and no any-of waives.
    if (const PixelMetrics::NonFinite& n = pixels.nonFinite; n.total() > 0) {
        v.checks.push_back({"finite", false,
                            "non-finite pixels (NaN or infinity): " + std::to_string(n.reference) +
                                " in the reference, " + std::to_string(n.candidate) +
                                " in the candidate; the first at (" + std::to_string(n.firstX) + ", " +
                                std::to_string(n.firstY) + ") of the " +
                                (n.firstInCandidate ? "candidate" : "reference") + " is " +
                                format("%g", n.firstValue)});
        v.pass = false;
    }
    return v;
}

std::string_view toString(Combine c) {
    return c == Combine::AnyOf ? "any-of" : "all-of";
}

}  // namespace pbr::compare
