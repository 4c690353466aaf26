// Golden-image comparison: load a reference and a candidate (EXR, HDR, PNG, JPG), check they are
// comparable, and compute pixel metrics, FLIP and a pass/fail verdict under a Tolerance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "compare/flip.h"
#include "compare/metrics.h"
#include "compare/tolerance.h"
#include "image/image.h"

namespace pbr::compare {

struct MaskOptions {
    std::optional<std::filesystem::path> file;  // compared where the mask is >= 50% grey
    bool referenceAlpha = false;                // ignore pixels whose reference alpha is 0
};

struct CompareInputs {
    std::filesystem::path referencePath, candidatePath;  // for messages and reports
    Image reference, candidate;                          // linear RGBA
    std::vector<uint8_t> mask;  // empty = every pixel; else one byte per pixel, nonzero = compared
    bool hdr = false;           // an input stores floating-point (scene-linear) data → HDR-FLIP
};

// Reads both images (PNG/JPG are sRGB-decoded to linear) and the mask. Throws InputError naming
// the file that cannot be read, both sizes on a size mismatch, both channel layouts on a channel
// mismatch, a scene-referred file (floating point: EXR, HDR) against a display-referred one
// (8/16-bit: PNG, JPG), and when the mask leaves no pixel to compare.
CompareInputs loadCompareInputs(const std::filesystem::path& reference,
                                const std::filesystem::path& candidate,
                                const MaskOptions& mask = {});

// The same checks for images already in memory (tests, the renderer's own regression runs).
CompareInputs makeCompareInputs(Image reference, Image candidate, bool hdr,
                                std::vector<uint8_t> mask = {});

// Pass, warn (within the tolerance but over a warn threshold), fail; error = not comparable.
enum class Status { Pass, Warn, Fail, Error };
std::string_view toString(Status s);  // "pass", "warn", "fail", "error"

struct CompareResult {
    PixelMetrics pixels;
    FlipMap flip;
    FlipStats flipStats;
    Verdict verdict;
    std::optional<Verdict> warn;  // the warn checks, when warn thresholds are given
    bool pass() const { return verdict.pass; }
    Status status() const;
};

// `warn` (see warnTolerance) adds the warn checks when hasWarnChecks(warn).
CompareResult compareImages(const CompareInputs& inputs, const Tolerance& tolerance,
                            const Tolerance& warn = {});

// The plain difference image: |reference - candidate| per channel times `scale`, clamped to
// [0, 1], alpha 1, ignored pixels black (its PNG values are proportional to the difference).
Image absDifferenceImage(const CompareInputs& inputs, float scale);
// The scale that maps the largest difference of the compared pixels to 1 (1 when identical).
float autoDifferenceScale(const PixelMetrics& pixels);

// Display-referred (sRGB-encoded, [0, 1]) copy of an input for people: LDR inputs as stored, HDR
// inputs through the same ACES curve HDR-FLIP uses, at 0 EV.
Image displayImage(const Image& linear, bool hdr);

}  // namespace pbr::compare
