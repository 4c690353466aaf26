// FLIP sanity cases whose answers follow from the papers' definitions.
#include "compare/flip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "compare/metrics.h"
#include "compare_test_util.h"
#include "image/tonemap.h"

namespace pbr::compare {
namespace {

using testutil::flat;
using testutil::hashNoise;
using testutil::makeImage;
using testutil::pattern;

float centre(const FlipMap& m) {
    return m.values[size_t(m.height / 2) * m.width + m.width / 2];
}

double mean(const FlipMap& m) {
    return poolFlip(m, {}).mean;
}

TEST(Flip, IdenticalImagesGiveZeroEverywhere) {
    const Image img = pattern(40, 30);
    const FlipMap m = ldrFlip(img, img);
    ASSERT_EQ(m.values.size(), 40u * 30u);
    EXPECT_EQ(*std::max_element(m.values.begin(), m.values.end()), 0.0f);
    const FlipMap h = hdrFlip(img, img);
    EXPECT_EQ(*std::max_element(h.values.begin(), h.values.end()), 0.0f);
}

TEST(Flip, BlackVersusWhiteFlatRegionsIsNearOne) {
    // HyAB(white, black) = 100; 100^0.7 = 25.1 lies above p_c * cmax = 16.5, so the redistributed
    // colour error is 0.95 + (25.1 - 16.5) / (41.2 - 16.5) * 0.05 = 0.967, and flat regions have no
    // feature difference to change it.
    const FlipMap m = ldrFlip(flat(64, 64, 0, 0, 0), flat(64, 64, 1, 1, 1));
    EXPECT_NEAR(centre(m), 0.967f, 0.005f);
    EXPECT_GT(mean(m), 0.95);
}

TEST(Flip, SmallNoiseGivesSmallError) {
    const Image ref = flat(64, 64, 0.2f, 0.2f, 0.2f);
    const Image noisy = makeImage(64, 64, [&](int x, int y, int c) {
        return c == 3
                   ? 1.0f
                   : srgbToLinear(linearToSrgb(0.2f) + 0.01f * (2.0f * hashNoise(x, y, c) - 1.0f));
    });
    const double m = mean(ldrFlip(ref, noisy));
    EXPECT_GT(m, 0.0);
    EXPECT_LT(m, 0.05);
}

TEST(Flip, GrowsMonotonicallyWithTheColourChange) {
    const Image ref = flat(48, 48, 0.2f, 0.2f, 0.2f);
    double previous = 0.0;
    for (float d : {0.01f, 0.03f, 0.1f, 0.2f, 0.4f, 0.8f}) {
        const Image cand = flat(48, 48, 0.2f + d, 0.2f, 0.2f);
        const double m = mean(ldrFlip(ref, cand));
        EXPECT_GT(m, previous) << "red change " << d;
        previous = m;
    }
}

TEST(Flip, ValuesStayInUnitRange) {
    const Image a = makeImage(
        50, 40, [](int x, int y, int c) { return c == 3 ? 1.0f : hashNoise(x, y, c, 7); });
    const Image b = makeImage(
        50, 40, [](int x, int y, int c) { return c == 3 ? 1.0f : hashNoise(x, y, c, 9); });
    for (const FlipMap& m : {ldrFlip(a, b), hdrFlip(a, b)}) {
        const auto [lo, hi] = std::minmax_element(m.values.begin(), m.values.end());
        EXPECT_GE(*lo, 0.0f);
        EXPECT_LE(*hi, 1.0f);
        EXPECT_GT(mean(m), 0.1);  // unrelated noise is clearly visible
    }
}

TEST(Flip, EdgesMakeAShiftMoreVisibleThanTheColourDifferenceAlone) {
    // A thin white line on black moved by one pixel: the feature term raises the error above
    // what the (spatially filtered, hence small) colour difference gives.
    auto line = [](int at) {
        return makeImage(32, 32,
                         [=](int x, int, int c) { return c == 3 || x == at ? 1.0f : 0.0f; });
    };
    const FlipMap m = ldrFlip(line(15), line(16));
    EXPECT_GT(m.values[16 * 32 + 15], 0.3f);
    EXPECT_LT(m.values[16 * 32 + 2], 0.01f);  // far from the line nothing changes
}

TEST(Flip, ExposureRangeMapsBrightestAndMedianLuminanceTo085) {
    // Luminance 1 on half the image, 16 on the other half, and a single pixel at 64.
    Image ref = makeImage(16, 16, [](int x, int, int c) {
        return c == 3 ? 1.0f : x < 8 ? 1.0f : 16.0f;
    });
    for (int c = 0; c < 3; ++c) ref.at(0, 0)[c] = 64.0f;
    const ExposureRange r = hdrExposureRange(ref);
    EXPECT_NEAR(flipAces(std::exp2(r.start) * 64.0f), 0.85f, 1e-4f);
    const float median = 16.0f;  // 128 pixels at 1 (one replaced by 64), 128 at 16: upper median
    EXPECT_NEAR(flipAces(std::exp2(r.stop) * median), 0.85f, 1e-4f);
    EXPECT_EQ(r.count, int(std::ceil(r.stop - r.start)) < 2 ? 2 : int(std::ceil(r.stop - r.start)));
    EXPECT_EQ(hdrExposureRange(flat(4, 4, 0, 0, 0)).count, 1);  // black: one exposure, no NaN
}

TEST(Flip, HdrFlipSeesDifferencesInHighlightsThatLdrClips) {
    // Both highlights clip to white in LDR; some exposure of HDR-FLIP tells 40 from 20 apart.
    Image ref = flat(48, 48, 0.18f, 0.18f, 0.18f);
    Image cand = ref;
    for (int y = 16; y < 32; ++y)
        for (int x = 16; x < 32; ++x)
            for (int c = 0; c < 3; ++c) {
                ref.at(x, y)[c] = 40.0f;
                cand.at(x, y)[c] = 20.0f;
            }
    EXPECT_EQ(centre(ldrFlip(ref, cand)), 0.0f);
    const FlipMap h = hdrFlip(ref, cand);
    EXPECT_TRUE(h.hdr);
    EXPECT_GE(h.exposures, 2);
    EXPECT_GT(centre(h), 0.1f);
    EXPECT_LT(h.values[2 * 48 + 2], 0.01f);  // the unchanged grey stays unchanged
}

TEST(Flip, AcesCurveIsMonotonicAndClamped) {
    EXPECT_EQ(flipAces(0.0f), 0.0f);
    EXPECT_EQ(flipAces(-1.0f), 0.0f);
    EXPECT_EQ(flipAces(INFINITY), 1.0f);
    float previous = 0.0f;
    for (float x = 0.01f; x < 100.0f; x *= 1.5f) {
        EXPECT_GE(flipAces(x), previous);
        previous = flipAces(x);
    }
    EXPECT_LE(previous, 1.0f);
}

}  // namespace
// Found by fuzz_compare: a reference whose luminances are subnormal (1e-40) overflowed the float
// exposure range to inf - inf, and int(NaN) is undefined behaviour.
TEST(Flip, ExposureRangeOfSubnormalLuminancesIsFinite) {
    const Image ref = flat(2, 2, 1e-40f, 1e-40f, 1e-40f);
    const ExposureRange r = hdrExposureRange(ref);
    EXPECT_TRUE(std::isfinite(r.start)) << r.start;
    EXPECT_FLOAT_EQ(r.start, r.stop);  // one luminance: brightest and median are the same
    EXPECT_EQ(r.count, 2);
    // The brightest luminance (the value itself: the weights sum to 1) maps to 0.85.
    EXPECT_NEAR(flipAces(float(std::exp2(double(r.start)) * 1e-40)), 0.85f, 1e-3f);
    const FlipMap map = hdrFlip(ref, ref);
    for (float v : map.values) EXPECT_EQ(v, 0.0f);
}

}  // namespace pbr::compare
