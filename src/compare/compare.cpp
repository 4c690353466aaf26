#include "compare/compare.h"


#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "image/image_io.h"
#include "image/tonemap.h"

namespace fs = std::filesystem;

namespace pbr::compare {
namespace {

struct FileLayout {
    int channels = 0;
    bool floatingPoint = false;
};

// The stored channel count and sample type, which readImage's RGBA expansion hides.
FileLayout probe(const fs::path& path) {
    try {
        const ImageFileInfo info = imageFileInfo(path);
        return {info.channels, info.floatingPoint};
    } catch (const InputError&) {
        return {};  // readImage reports the reason
    }
}

std::string sizeOf(const Image& img) {
    return std::to_string(img.width) + "x" + std::to_string(img.height);
}

std::string layoutName(int channels) {
    switch (channels) {
        case 1:
            return "1 channel (grey)";
        case 2:
            return "2 channels (grey, alpha)";
        case 3:
            return "3 channels (RGB)";
        case 4:
            return "4 channels (RGBA)";
        default:
            return std::to_string(channels) + " channels";
    }
}

std::vector<uint8_t> maskFromFile(const fs::path& path, const Image& reference) {
    const Image m = readImage(path);
    if (m.width != reference.width || m.height != reference.height)
        throw InputError(path.string(),
                         "mask is " + sizeOf(m) + " but the reference is " + sizeOf(reference));
    std::vector<uint8_t> mask(m.pixelCount());
    for (size_t i = 0; i < mask.size(); ++i) {
        const float* p = m.pixels.data() + i * 4;
        mask[i] = std::max({p[0], p[1], p[2]}) >= 0.5f;
    }
    return mask;
}

std::vector<uint8_t> maskFromAlpha(const Image& reference) {
    std::vector<uint8_t> mask(reference.pixelCount());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = reference.pixels[i * 4 + 3] > 0.0f;
    return mask;
}

// Combines two masks (empty = all pixels) by AND.
std::vector<uint8_t> both(std::vector<uint8_t> a, const std::vector<uint8_t>& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    for (size_t i = 0; i < a.size(); ++i) a[i] = a[i] && b[i];
    return a;
}

void checkComparable(const CompareInputs& in) {
    if (in.reference.width != in.candidate.width || in.reference.height != in.candidate.height)
        throw InputError(in.candidatePath.string(),
                         "image size " + sizeOf(in.candidate) + " differs from the reference '" +
                             in.referencePath.string() + "' size " + sizeOf(in.reference));
    PBR_CHECK(in.reference.channels == 4 && in.candidate.channels == 4, "inputs must be RGBA");
    if (!in.mask.empty()) {
        PBR_CHECK(in.mask.size() == in.reference.pixelCount(), "mask size");
        bool any = false;
        for (uint8_t v : in.mask) any |= v != 0;
        if (!any) throw InputError(in.referencePath.string(), "the mask excludes every pixel");
    }
}

}  // namespace

CompareInputs loadCompareInputs(const fs::path& reference, const fs::path& candidate,
                                const MaskOptions& maskOptions) {
    CompareInputs in;
    in.referencePath = reference;
    in.candidatePath = candidate;
    in.reference = readImage(reference);
    in.candidate = readImage(candidate);
    const FileLayout ref = probe(reference), cand = probe(candidate);
    checkComparable(in);  // sizes first: the more fundamental mismatch
    if (ref.channels > 0 && cand.channels > 0 && ref.floatingPoint != cand.floatingPoint) {
        auto kind = [](const fs::path& p, const FileLayout& l) {
            return "'" + p.string() + "' is " +
                   (l.floatingPoint ? "scene-referred (floating point: linear radiance, as in EXR)"
                                    : "display-referred (8/16-bit: tone-mapped sRGB, as in PNG)");
        };
        throw InputError(candidate.string(),
                         "cannot compare these: the reference " + kind(reference, ref) +
                             " but the candidate " + kind(candidate, cand) +
                             "; compare EXR with EXR and PNG with PNG "
                             "(pbrender render -o x.exr -o x.png writes both from one render)");
    }
    if (ref.channels != cand.channels)
        throw InputError(candidate.string(), "has " + layoutName(cand.channels) +
                                                 " but the reference '" + reference.string() +
                                                 "' has " + layoutName(ref.channels));
    in.hdr = ref.floatingPoint || cand.floatingPoint;
    if (maskOptions.file) in.mask = maskFromFile(*maskOptions.file, in.reference);
    if (maskOptions.referenceAlpha) in.mask = both(std::move(in.mask), maskFromAlpha(in.reference));
    checkComparable(in);
    return in;
}

CompareInputs makeCompareInputs(Image reference, Image candidate, bool hdr,
                                std::vector<uint8_t> mask) {
    CompareInputs in;
    in.referencePath = "reference";
    in.candidatePath = "candidate";
    in.reference = std::move(reference);
    in.candidate = std::move(candidate);
    in.mask = std::move(mask);
    in.hdr = hdr;
    checkComparable(in);
    return in;
}

CompareResult compareImages(const CompareInputs& in, const Tolerance& tolerance,
                            const Tolerance& warn) {
    CompareResult r;
    r.pixels = computePixelMetrics(in.reference, in.candidate, in.mask, pixelOptions(tolerance));
    const FlipOptions flipOptions{
        tolerance.pixelsPerDegree.value_or(FlipOptions{}.pixelsPerDegree)};
    r.flip = in.hdr ? hdrFlip(in.reference, in.candidate, flipOptions, in.mask)
                    : ldrFlip(in.reference, in.candidate, flipOptions);
    r.flipStats = poolFlip(r.flip, in.mask);
    r.verdict = judge(tolerance, r.pixels, r.flipStats);
    if (hasWarnChecks(warn)) {
        const Tolerance w = warnTolerance(warn, tolerance);
        const bool samePixelCheck =
            pixelOptions(w).threshold == r.pixels.options.threshold &&
            pixelOptions(w).relativeThreshold == r.pixels.options.relativeThreshold;
        const PixelMetrics pixels = samePixelCheck ? r.pixels
                                                   : computePixelMetrics(in.reference, in.candidate,
                                                                         in.mask, pixelOptions(w));
        r.warn = judge(w, pixels, r.flipStats);
    }
    return r;
}

Status CompareResult::status() const {
    if (!verdict.pass) return Status::Fail;
    return warn && !warn->pass ? Status::Warn : Status::Pass;
}

std::string_view toString(Status s) {
    switch (s) {
        case Status::Pass:
            return "pass";
        case Status::Warn:
            return "warn";
        case Status::Fail:
            return "fail";
        case Status::Error:
            return "error";
    }
    return "?";
}

float autoDifferenceScale(const PixelMetrics& pixels) {
    return pixels.maxAbs > 0.0 ? float(1.0 / pixels.maxAbs) : 1.0f;
}

Image absDifferenceImage(const CompareInputs& in, float scale) {
    Image out(in.reference.width, in.reference.height, 4);
    for (size_t i = 0; i < in.reference.pixelCount(); ++i) {
        const bool compared = in.mask.empty() || in.mask[i];
        for (int c = 0; c < 3; ++c) {
            const float d =
                std::abs(in.reference.pixels[i * 4 + c] - in.candidate.pixels[i * 4 + c]) * scale;
            out.pixels[i * 4 + c] = compared && std::isfinite(d) ? std::clamp(d, 0.0f, 1.0f) : 0.0f;
        }
        out.pixels[i * 4 + 3] = 1.0f;
    }
    return out;
}

Image displayImage(const Image& linear, bool hdr) {
    Image out(linear.width, linear.height, 4);
    for (size_t i = 0; i < linear.pixelCount(); ++i) {
        const float* s = linear.pixels.data() + i * 4;
        float* d = out.pixels.data() + i * 4;
        for (int c = 0; c < 3; ++c) d[c] = linearToSrgb(hdr ? flipAces(s[c]) : s[c]);
        d[3] = std::clamp(s[3], 0.0f, 1.0f);
    }
    return out;
}

}  // namespace pbr::compare
