#include "compare/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "image/oiio_plugin.h"

namespace pbr::compare {
namespace {

bool compared(const std::vector<uint8_t>& mask, size_t i) {
    return mask.empty() || mask[i] != 0;
}

// OIIO's failure rule for one value pair, with `relative` = 0 meaning "absolute only".
bool exceeds(float a, float b, float threshold, float relative) {
    const float d = std::fabs(a - b);
    if (!(d <= threshold)) {  // NaN differences fail
        if (relative <= 0.0f) return true;
        const float magnitude = 0.5f * (std::fabs(a) + std::fabs(b));
        return !(d <= relative * magnitude);
    }
    return false;
}

bool pixelsMatch(const float* a, const float* b, const PixelCompareOptions& o) {
    for (int c = 0; c < o.channels; ++c)
        if (exceeds(a[c], b[c], o.threshold, o.relativeThreshold)) return false;
    return true;
}

// True if some pixel of `other` within the shift radius of (x, y) matches `self`'s pixel there.
bool matchesNearby(const Image& self, const Image& other, int x, int y,
                   const PixelCompareOptions& o) {
    const float* p = self.at(x, y);
    if (pixelsMatch(p, other.at(x, y), o)) return true;
    const int r = o.shiftRadius;
    for (int yy = std::max(0, y - r); yy <= std::min(self.height - 1, y + r); ++yy)
        for (int xx = std::max(0, x - r); xx <= std::min(self.width - 1, x + r); ++xx)
            if (pixelsMatch(p, other.at(xx, yy), o)) return true;
    return false;
}

void countThresholds(const Image& ref, const Image& cand, const std::vector<uint8_t>& mask,
                     PixelMetrics& m) {
    const PixelCompareOptions& o = m.options;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const size_t i = size_t(y) * ref.width + x;
            if (!compared(mask, i)) continue;
            bool overAbs = false, overRel = false;
            for (int c = 0; c < o.channels; ++c) {
                overAbs |= exceeds(ref.at(x, y)[c], cand.at(x, y)[c], o.threshold, 0.0f);
                overRel |= exceeds(ref.at(x, y)[c], cand.at(x, y)[c], 0.0f, o.relativeThreshold);
            }
            m.overThreshold += overAbs;
            m.overRelative += overRel;
            const bool fails =
                !matchesNearby(ref, cand, x, y, o) || !matchesNearby(cand, ref, x, y, o);
            m.failing += fails;
        }
}

void countNonFinite(const Image& ref, const Image& cand, const std::vector<uint8_t>& mask,
                    PixelMetrics& m) {
    PixelMetrics::NonFinite& n = m.nonFinite;
    for (size_t i = 0; i < ref.pixelCount(); ++i) {
        if (!compared(mask, i)) continue;
        for (const bool inCandidate : {false, true}) {
            const float* p = (inCandidate ? cand : ref).pixels.data() + i * 4;
            const float* bad =
                std::find_if(p, p + m.channels, [](float v) { return !std::isfinite(v); });
            if (bad == p + m.channels) continue;
            if (n.total() == 0)
                n.firstX = int(i % size_t(ref.width)), n.firstY = int(i / size_t(ref.width)),
                n.firstInCandidate = inCandidate, n.firstValue = *bad;
            ++(inCandidate ? n.candidate : n.reference);
        }
    }
}

// Max / mean / RMS absolute difference via ImageBufAlgo::compare. Masked pixels are made equal
// (the candidate takes the reference's value) and the averages rescaled to the compared count.
void globalErrors(const Image& ref, const Image& cand, const std::vector<uint8_t>& mask,
                  PixelMetrics& m) {
    Image masked;
    const Image* candidate = &cand;
    if (!mask.empty()) {
        masked = cand;
        for (size_t i = 0; i < ref.pixelCount(); ++i)
            if (!mask[i]) std::copy_n(ref.pixels.data() + i * 4, 4, masked.pixels.data() + i * 4);
        candidate = &masked;
    }
    oiio::CompareStats r;
    std::string error;
    PBR_CHECK(oiio::plugin().compare(ref.pixels.data(), candidate->pixels.data(), ref.width,
                                     ref.height, 4, m.channels, r, error),
              "ImageBufAlgo::compare failed: " + error);
    const double scale = double(ref.pixelCount()) / double(m.comparedPixels);
    m.maxAbs = r.maxError;
    m.maxX = r.maxX;
    m.maxY = r.maxY;
    m.maxChannel = r.maxChannel;
    m.meanAbs = r.meanError * scale;
    m.rmse = std::sqrt(r.rmsError * r.rmsError * scale);
    m.psnr =
        m.rmse > 0.0 ? 20.0 * std::log10(1.0 / m.rmse) : std::numeric_limits<double>::infinity();
}

double percentile(const std::vector<float>& sorted, double p) {
    if (sorted.empty()) return 0.0;
    const double pos = p / 100.0 * double(sorted.size() - 1);
    const size_t lo = size_t(std::floor(pos)), hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

PixelMetrics computePixelMetrics(const Image& reference, const Image& candidate,
                                 const std::vector<uint8_t>& mask,
                                 const PixelCompareOptions& options) {
    PBR_CHECK(reference.width == candidate.width && reference.height == candidate.height &&
                  reference.channels == 4 && candidate.channels == 4,
              "computePixelMetrics needs two RGBA images of one size");
    PBR_CHECK(mask.empty() || mask.size() == reference.pixelCount(), "mask size");
    PixelMetrics m;
    m.options = options;
    m.channels = options.channels;
    m.comparedPixels =
        mask.empty()
            ? reference.pixelCount()
            : size_t(std::count_if(mask.begin(), mask.end(), [](uint8_t v) { return v != 0; }));
    if (m.comparedPixels == 0) return m;
    countNonFinite(reference, candidate, mask, m);
    // ImageBufAlgo::compare fails when a difference is not a finite float (a NaN or infinite
    // value, or finite values too far apart): such pairs are left out of its averages, and the
    // largest difference is then infinite, at the first of them.
    auto unbounded = [&](size_t i) {
        return !std::isfinite(reference.pixels[i] - candidate.pixels[i]);
    };
    size_t first = 0;
    while (first < reference.pixels.size() && !unbounded(first)) ++first;
    if (first == reference.pixels.size()) {
        globalErrors(reference, candidate, mask, m);
    } else {
        Image ref = reference, cand = candidate;
        for (size_t i = first; i < ref.pixels.size(); ++i)
            if (unbounded(i)) ref.pixels[i] = cand.pixels[i] = 0.0f;
        globalErrors(ref, cand, mask, m);
        m.maxAbs = std::numeric_limits<double>::infinity();
        m.maxX = int(first / 4 % size_t(reference.width)),
        m.maxY = int(first / 4 / size_t(reference.width));
        m.maxChannel = int(first % 4);
    }
    countThresholds(reference, candidate, mask, m);
    return m;
}

FlipStats poolFlip(const FlipMap& map, const std::vector<uint8_t>& mask) {
    std::vector<float> values;
    values.reserve(map.values.size());
    for (size_t i = 0; i < map.values.size(); ++i)
        if (compared(mask, i)) values.push_back(map.values[i]);
    if (values.empty()) return {};
    std::sort(values.begin(), values.end());
    FlipStats s;
    double sum = 0.0;
    for (float v : values) sum += v;
    s.mean = sum / double(values.size());
    s.median = percentile(values, 50.0);
    s.p95 = percentile(values, 95.0);
    s.p99 = percentile(values, 99.0);
    s.max = values.back();
    return s;
}

}  // namespace pbr::compare
