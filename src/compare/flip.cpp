#include "compare/flip.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compare/flip_color.h"
#include "core/error.h"

namespace pbr::compare {
namespace {

using flipcolor::Vec3;
constexpr float kPi = std::numbers::pi_v<float>;

// One float plane, row-major.
struct Plane {
    int w = 0, h = 0;
    std::vector<float> v;
    Plane() = default;
    Plane(int width, int height) : w(width), h(height), v(size_t(width) * height) {}
    // Reuses the allocation: fresh multi-megabyte buffers cost page faults on every exposure.
    void resize(int width, int height) {
        w = width;
        h = height;
        v.resize(size_t(width) * height);
    }
    float& at(int x, int y) { return v[size_t(y) * w + x]; }
};

using Kernel = std::vector<float>;  // odd length, centred

// One row convolved with `k`, borders replicated. The interior accumulates one tap at a time
// over the whole row, so the inner loop vectorises (a per-pixel dot product would be bound by
// the latency of its additions).
void convolveRow(const float* src, float* dst, int w, const Kernel& k) {
    const int r = int(k.size() / 2);
    const int lo = std::min(r, w), hi = std::max(lo, w - r);  // interior is [lo, hi)
    std::fill(dst, dst + w, 0.0f);
    for (int i = -r; i <= r; ++i) {
        const float weight = k[i + r];
        for (int x = lo; x < hi; ++x) dst[x] += weight * src[x + i];
    }
    auto edge = [&](int x) {
        float s = 0.0f;
        for (int i = -r; i <= r; ++i) s += k[i + r] * src[std::clamp(x + i, 0, w - 1)];
        dst[x] = s;
    };
    for (int x = 0; x < lo; ++x) edge(x);
    for (int x = hi; x < w; ++x) edge(x);
}

// Row y of `src` convolved with `kx` horizontally and `ky` vertically (separable, borders
// replicated per axis, so the order of the passes does not matter). Working a row at a time keeps
// the scratch to two rows instead of a whole intermediate image.
void convolvedRow(const Plane& src, const Kernel& kx, const Kernel& ky, int y,
                  std::vector<float>& column, float* dst) {
    const int ry = int(ky.size() / 2);
    column.assign(size_t(src.w), 0.0f);
    for (int i = -ry; i <= ry; ++i) {
        const float* row = src.v.data() + size_t(std::clamp(y + i, 0, src.h - 1)) * src.w;
        const float weight = ky[i + ry];
        for (int x = 0; x < src.w; ++x) column[x] += weight * row[x];
    }
    convolveRow(column.data(), dst, src.w, kx);
}

// The contrast sensitivity functions of the paper, as spatial filters: each channel's kernel is
// a sum of (at most) two Gaussians a*sqrt(pi/b)*exp(-pi^2 r^2 / b), r in degrees. A sum of
// separable Gaussians is not separable, so each term is filtered on its own and weighted.
struct CsfTerm {
    float weight;  // share of the normalised 2D kernel
    Kernel k;      // normalised 1D Gaussian
};
using Csf = std::vector<CsfTerm>;

struct GaussianParams {
    float a, b;
};

Csf makeCsf(std::initializer_list<GaussianParams> terms, int radius, float ppd) {
    Csf csf;
    float total = 0.0f;
    for (const GaussianParams& t : terms) {
        Kernel k(2 * radius + 1);
        float sum = 0.0f;
        for (int i = -radius; i <= radius; ++i) {
            const float x = float(i) / ppd;
            k[i + radius] = std::exp(-kPi * kPi * x * x / t.b);
            sum += k[i + radius];
        }
        for (float& v : k) v /= sum;
        const float mass = t.a * std::sqrt(kPi / t.b) * sum * sum;  // the 2D term's total weight
        csf.push_back({mass, std::move(k)});
        total += mass;
    }
    for (CsfTerm& t : csf) t.weight /= total;
    return csf;
}

void applyCsf(const Plane& p, const Csf& csf, Plane& out) {
    out.resize(p.w, p.h);
    std::fill(out.v.begin(), out.v.end(), 0.0f);
    std::vector<float> column, row(size_t(p.w));
    for (int y = 0; y < p.h; ++y) {
        float* dst = out.v.data() + size_t(y) * p.w;
        for (const CsfTerm& t : csf) {
            convolvedRow(p, t.k, t.k, y, column, row.data());
            for (int x = 0; x < p.w; ++x) dst[x] += t.weight * row[x];
        }
    }
}

// Feature detectors: first (edges) and second (points) derivatives of a Gaussian whose
// peak-to-trough width is 0.082 degrees. Positive and negative lobes are normalised to +1 / -1
// separately, so a flat region gives 0 and a unit step gives at most 1.
struct FeatureKernels {
    Kernel gauss, edge, point;
};

FeatureKernels makeFeatureKernels(float ppd) {
    const float sd = 0.5f * 0.082f * ppd;
    const int radius = int(std::ceil(3.0f * sd));
    FeatureKernels k{Kernel(2 * radius + 1), Kernel(2 * radius + 1), Kernel(2 * radius + 1)};
    for (int i = -radius; i <= radius; ++i) {
        const float x = float(i), g = std::exp(-x * x / (2.0f * sd * sd));
        k.gauss[i + radius] = g;
        k.edge[i + radius] = -x * g;
        k.point[i + radius] = (x * x / (sd * sd) - 1.0f) * g;
    }
    auto normalise = [](Kernel& kernel, bool signedLobes) {
        float pos = 0.0f, neg = 0.0f;
        for (float v : kernel) (v > 0 ? pos : neg) += v;
        for (float& v : kernel) v = signedLobes ? (v > 0 ? v / pos : v / -neg) : v / pos;
    };
    normalise(k.gauss, false);
    normalise(k.edge, true);
    normalise(k.point, true);
    return k;
}

struct Kernels {
    Csf achromatic, redGreen, blueYellow;
    FeatureKernels features;
};

Kernels makeKernels(float ppd) {
    // Radius from the widest Gaussian (b = 0.04, blue-yellow) at three standard deviations.
    const int radius = int(std::ceil(3.0f * std::sqrt(0.04f / (2.0f * kPi * kPi)) * ppd));
    return {makeCsf({{1.0f, 0.0047f}}, radius, ppd), makeCsf({{1.0f, 0.0053f}}, radius, ppd),
            makeCsf({{34.1f, 0.04f}, {13.5f, 0.025f}}, radius, ppd), makeFeatureKernels(ppd)};
}

// What FLIP needs of one image: Hunt-adjusted L*a*b* after CSF filtering, and the feature
// magnitudes of its luminance.
struct Prepared {
    Plane L, A, B, edges, points;
};

// Opponent-space planes, kept between calls.
struct Scratch {
    Plane y, cx, cz, lum;
};

// `toDisplay` maps a stored channel value to display-linear [0, 1] (clamping, or exposure and
// tone mapping for HDR-FLIP).
template <class ToDisplay>
void prepare(const Image& img, ToDisplay toDisplay, const Kernels& k, Scratch& s, Prepared& p) {
    const int w = img.width, h = img.height;
    for (Plane* plane : {&s.y, &s.cx, &s.cz, &s.lum, &p.edges, &p.points}) plane->resize(w, h);
    for (size_t i = 0; i < img.pixelCount(); ++i) {
        const float* px = img.pixels.data() + i * img.channels;
        const Vec3 ycc = flipcolor::xyzToYcxcz(
            flipcolor::linearRgbToXyz({toDisplay(px[0]), toDisplay(px[1]), toDisplay(px[2])}));
        s.y.v[i] = ycc[0];
        s.cx.v[i] = ycc[1];
        s.cz.v[i] = ycc[2];
        s.lum.v[i] = (ycc[0] + 16.0f) / 116.0f;  // normalised achromatic channel in [0, 1]
    }
    applyCsf(s.y, k.achromatic, p.L);
    applyCsf(s.cx, k.redGreen, p.A);
    applyCsf(s.cz, k.blueYellow, p.B);
    for (size_t i = 0; i < p.L.v.size(); ++i) {  // filtered YCxCz → Hunt L*a*b*, in place
        Vec3 c = flipcolor::xyzToLinearRgb(flipcolor::ycxczToXyz({p.L.v[i], p.A.v[i], p.B.v[i]}));
        for (float& v : c) v = std::clamp(v, 0.0f, 1.0f);  // filtering can leave the RGB cube
        const Vec3 lab = flipcolor::xyzToHuntLab(flipcolor::linearRgbToXyz(c));
        p.L.v[i] = lab[0];
        p.A.v[i] = lab[1];
        p.B.v[i] = lab[2];
    }
    const FeatureKernels& f = k.features;
    const size_t rowLength = size_t(w);
    std::vector<float> column, ex(rowLength), ey(rowLength), px(rowLength), py(rowLength);
    for (int row = 0; row < h; ++row) {
        convolvedRow(s.lum, f.edge, f.gauss, row, column, ex.data());
        convolvedRow(s.lum, f.gauss, f.edge, row, column, ey.data());
        convolvedRow(s.lum, f.point, f.gauss, row, column, px.data());
        convolvedRow(s.lum, f.gauss, f.point, row, column, py.data());
        for (int x = 0; x < w; ++x) {
            p.edges.at(x, row) = std::sqrt(ex[x] * ex[x] + ey[x] * ey[x]);
            p.points.at(x, row) = std::sqrt(px[x] * px[x] + py[x] * py[x]);
        }
    }
}

constexpr float kColorExponent = 0.7f;          // q_c
constexpr float kFeatureExponent = 0.5f;        // q_f
constexpr float kRedistributionSplit = 0.4f;    // p_c
constexpr float kRedistributionTarget = 0.95f;  // p_t

// The largest colour difference, between Hunt-adjusted green and blue, raised to q_c.
float maxColorDifference() {
    const Vec3 green = flipcolor::xyzToHuntLab(flipcolor::linearRgbToXyz({0.0f, 1.0f, 0.0f}));
    const Vec3 blue = flipcolor::xyzToHuntLab(flipcolor::linearRgbToXyz({0.0f, 0.0f, 1.0f}));
    return std::pow(flipcolor::hyab(green, blue), kColorExponent);
}

// Maps small differences (below p_c * cmax) onto [0, p_t] and the rest onto [p_t, 1], so the
// range where people tell colours apart gets most of the error scale.
float redistribute(float e, float cmax) {
    const float split = kRedistributionSplit * cmax;
    if (e < split) return kRedistributionTarget / split * e;
    return std::min(1.0f, kRedistributionTarget +
                              (e - split) / (cmax - split) * (1.0f - kRedistributionTarget));
}

// Per-pixel FLIP of two prepared images, kept where larger than what `out` holds (HDR-FLIP's
// maximum over exposures; LDR-FLIP starts from zeros).
void maxFlipOfPrepared(const Prepared& r, const Prepared& t, std::vector<float>& out) {
    const float cmax = maxColorDifference();
    for (size_t i = 0; i < out.size(); ++i) {
        const float dHyab =
            flipcolor::hyab({r.L.v[i], r.A.v[i], r.B.v[i]}, {t.L.v[i], t.A.v[i], t.B.v[i]});
        const float dColor = redistribute(std::pow(dHyab, kColorExponent), cmax);
        const float dFeature = std::max(std::fabs(r.edges.v[i] - t.edges.v[i]),
                                        std::fabs(r.points.v[i] - t.points.v[i]));
        const float f = std::pow(dFeature / std::numbers::sqrt2_v<float>, kFeatureExponent);
        // Features raise the error: dColor is in [0, 1], so a smaller exponent gives a larger
        // value. No colour difference stays 0 (the formula's 0^0 at f = 1 would claim the maximum).
        const float e = dColor <= 0.0f ? 0.0f : std::pow(dColor, 1.0f - std::min(f, 1.0f));
        out[i] = std::max(out[i], std::clamp(e, 0.0f, 1.0f));
    }
}

void checkSameSize(const Image& a, const Image& b) {
    PBR_CHECK(a.width == b.width && a.height == b.height && a.channels >= 3 && b.channels >= 3,
              "FLIP inputs " + std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
                  std::to_string(a.channels) + " and " + std::to_string(b.width) + "x" +
                  std::to_string(b.height) + "x" + std::to_string(b.channels));
}

float luminance(const float* rgb) {
    return 0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2];
}

// The ACES fit's coefficients: y = (k0 x^2 + k1 x) / (k3 x^2 + k4 x + k5).
constexpr float kAces[5] = {0.6f * 0.6f * 2.51f, 0.6f * 0.03f, 0.6f * 0.6f * 2.43f, 0.6f * 0.59f,
                            0.14f};

// The input x with flipAces(x) == t (the positive root of the quadratic).
float inverseAces(float t) {
    const float c0 = (kAces[1] - kAces[3] * t) / (kAces[0] - kAces[2] * t);
    const float c1 = (-kAces[4] * t) / (kAces[0] - kAces[2] * t);
    return -0.5f * c0 + std::sqrt(0.25f * c0 * c0 - c1);
}

constexpr float kExposureTarget = 0.85f;  // tone-mapped value the range's ends are mapped to
constexpr int kMaxExposures = 64;         // guards against absurd ranges (e.g. one 1e30 pixel)

}  // namespace

float flipAces(float x) {
    x = std::max(x, 0.0f);
    if (!std::isfinite(x)) return 1.0f;
    const float y =
        (kAces[0] * x * x + kAces[1] * x) / (kAces[2] * x * x + kAces[3] * x + kAces[4]);
    return std::clamp(y, 0.0f, 1.0f);
}

FlipMap ldrFlip(const Image& reference, const Image& test, const FlipOptions& options) {
    checkSameSize(reference, test);
    const Kernels k = makeKernels(options.pixelsPerDegree);
    auto clamp01 = [](float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; };
    FlipMap map{reference.width, reference.height,
                std::vector<float>(reference.pixelCount(), 0.0f)};
    Scratch scratch;
    Prepared r, t;
    prepare(reference, clamp01, k, scratch, r);
    prepare(test, clamp01, k, scratch, t);
    maxFlipOfPrepared(r, t, map.values);
    return map;
}

ExposureRange hdrExposureRange(const Image& reference, const std::vector<uint8_t>& mask) {
    std::vector<float> positive;  // luminances > 0 of the pixels that count
    float highest = 0.0f;
    for (size_t i = 0; i < reference.pixelCount(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        const float y = luminance(reference.pixels.data() + i * reference.channels);
        if (!(y > 0.0f) || !std::isfinite(y)) continue;
        highest = std::max(highest, y);
        positive.push_back(y);
    }
    if (positive.empty()) return {};  // an all-black reference: a single exposure at 0 EV
    auto mid = positive.begin() + positive.size() / 2;
    std::nth_element(positive.begin(), mid, positive.end());
    const float median = *mid;
    // In double: for a subnormal luminance (1e-40) the float quotient overflows to inf, and
    // int(ceil(inf - inf)) was undefined (fuzz_compare).
    const double start = std::log2(double(inverseAces(kExposureTarget)) / double(highest));
    const double stop = std::log2(double(inverseAces(kExposureTarget)) / double(median));
    ExposureRange r;
    r.start = float(start);
    r.stop = float(stop);
    r.count = int(std::clamp(std::ceil(double(r.stop - r.start)), 2.0, double(kMaxExposures)));
    return r;
}

FlipMap hdrFlip(const Image& reference, const Image& test, const FlipOptions& options,
                const std::vector<uint8_t>& mask) {
    checkSameSize(reference, test);
    const Kernels k = makeKernels(options.pixelsPerDegree);
    const ExposureRange range = hdrExposureRange(reference, mask);
    const int w = reference.width, h = reference.height;
    FlipMap map{w,          h,          std::vector<float>(size_t(w) * h, 0.0f), true, range.start,
                range.stop, range.count};
    const float step = range.count > 1 ? (range.stop - range.start) / float(range.count - 1) : 0.0f;
    Scratch scratch;
    Prepared r, t;
    for (int e = 0; e < range.count; ++e) {
        const double scale = std::exp2(double(range.start) + double(e) * step);  // > FLT_MAX for tiny values
        auto toneMap = [scale](float v) { return flipAces(float(scale * v)); };
        prepare(reference, toneMap, k, scratch, r);
        prepare(test, toneMap, k, scratch, t);
        maxFlipOfPrepared(r, t, map.values);
    }
    return map;
}

}  // namespace pbr::compare
