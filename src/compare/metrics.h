// Numeric difference metrics between two linear-light images of the same size: max / mean
// absolute difference, RMSE, PSNR, and counts of pixels over per-pixel thresholds, optionally
// allowing each pixel to match a neighbour within a shift radius. Also pooling of FLIP maps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "compare/flip.h"
#include "image/image.h"

namespace pbr::compare {

struct PixelCompareOptions {
    float threshold = 0.0f;          // absolute per-channel difference allowed
    float relativeThreshold = 0.0f;  // relative to (|ref| + |cand|) / 2; 0 = not used
    int shiftRadius = 0;             // a pixel may match any pixel within this Chebyshev radius
    int channels = 4;                // 3 = RGB only, 4 = RGB and alpha
};

struct PixelMetrics {
    size_t comparedPixels = 0;  // pixels not excluded by the mask
    int channels = 4;
    double maxAbs = 0.0;                     // largest absolute channel difference ...
    int maxX = 0, maxY = 0, maxChannel = 0;  // ... and where it is
    double meanAbs = 0.0;                    // over compared pixels and channels
    double rmse = 0.0;
    double psnr = 0.0;  // 20 log10(1 / rmse), peak 1.0; +infinity when identical

    // Counts under PixelCompareOptions. "over" counts ignore the shift radius; `failing` is the
    // tolerance's count: a pixel fails when a channel exceeds both the absolute and the relative
    // threshold (OIIO idiff's rule) and no pixel within the shift radius matches, in either
    // direction (reference → candidate and candidate → reference).
    PixelCompareOptions options;
    size_t overThreshold = 0;  // pixels with a channel difference > threshold
    size_t overRelative = 0;   // pixels with a relative channel difference > relativeThreshold
    size_t failing = 0;

    // Compared pixels with a NaN or infinite value in a compared channel, per image, and the
    // first one (row by row) of either. Such an image never passes (tolerance.h judge()).
    struct NonFinite {
        size_t reference = 0, candidate = 0;
        int firstX = 0, firstY = 0;
        bool firstInCandidate = false;
        float firstValue = 0.0f;
        size_t total() const { return reference + candidate; }
    } nonFinite;

    double overThresholdFraction() const { return fraction(overThreshold); }
    double overRelativeFraction() const { return fraction(overRelative); }
    double failingFraction() const { return fraction(failing); }

  private:
    double fraction(size_t n) const {
        return comparedPixels ? double(n) / double(comparedPixels) : 0.0;
    }
};

// `mask` is empty (compare every pixel) or one byte per pixel, nonzero = compared.
// Max/mean/RMS come from OpenImageIO's ImageBufAlgo::compare.
PixelMetrics computePixelMetrics(const Image& reference, const Image& candidate,
                                 const std::vector<uint8_t>& mask,
                                 const PixelCompareOptions& options);

// Pooled FLIP values over the compared pixels. Percentiles interpolate linearly between order
// statistics (plain, not the FLIP tool's error-weighted percentiles).
struct FlipStats {
    double mean = 0.0, median = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};
FlipStats poolFlip(const FlipMap& map, const std::vector<uint8_t>& mask);

}  // namespace pbr::compare
