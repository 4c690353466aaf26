#include "image/tonemap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using pbr::ToneMapper;

TEST(Srgb, ExactPiecewiseTransfer) {
    EXPECT_FLOAT_EQ(pbr::linearToSrgb(0.0f), 0.0f);
    EXPECT_FLOAT_EQ(pbr::linearToSrgb(1.0f), 1.0f);
    EXPECT_NEAR(pbr::linearToSrgb(0.002f), 0.002f * 12.92f, 1e-7);              // linear segment
    EXPECT_NEAR(pbr::linearToSrgb(0.5f), 1.055f * std::pow(0.5f, 1 / 2.4f) - 0.055f, 1e-6);
    EXPECT_NEAR(pbr::linearToSrgb(0.214041f), 0.5f, 1e-4);                         // mid grey
    for (float v = 0.0f; v <= 1.0f; v += 0.01f) EXPECT_NEAR(pbr::srgbToLinear(pbr::linearToSrgb(v)), v, 1e-5);
}

TEST(ToneMap, NoneClampsAndExposureScales) {
    float out[3];
    const float in[3] = {0.25f, 2.0f, -1.0f};
    pbr::toneMapPixel(in, out, 0.0f, ToneMapper::None);
    EXPECT_FLOAT_EQ(out[0], 0.25f);
    EXPECT_FLOAT_EQ(out[1], 1.0f);
    EXPECT_FLOAT_EQ(out[2], 0.0f);
    pbr::toneMapPixel(in, out, 1.0f, ToneMapper::None);  // +1 EV doubles
    EXPECT_FLOAT_EQ(out[0], 0.5f);
}

TEST(ToneMap, ReinhardFormula) {
    float out[3];
    const float in[3] = {1.0f, 3.0f, 0.0f};
    pbr::toneMapPixel(in, out, 0.0f, ToneMapper::Reinhard);
    EXPECT_FLOAT_EQ(out[0], 0.5f);
    EXPECT_FLOAT_EQ(out[1], 0.75f);
    EXPECT_FLOAT_EQ(out[2], 0.0f);
}

TEST(ToneMap, NeutralKeepsLowValuesAndCompressesHighlights) {
    float out[3];
    const float mid[3] = {0.5f, 0.3f, 0.2f};  // min ≥ 0.08: offset 0.04 subtracted, below the knee
    pbr::toneMapPixel(mid, out, 0.0f, ToneMapper::Neutral);
    EXPECT_NEAR(out[0], 0.46f, 1e-6);
    EXPECT_NEAR(out[1], 0.26f, 1e-6);
    // Grey 100: offset 0.04, peak 99.96 is compressed to 1 − 0.24²/(99.96 + 0.24 − 0.76) and, being
    // grey, fully desaturated to that peak (the reference implementation's formulas by hand).
    const float bright[3] = {100.0f, 100.0f, 100.0f};
    pbr::toneMapPixel(bright, out, 0.0f, ToneMapper::Neutral);
    EXPECT_NEAR(out[0], 1.0 - 0.0576 / 99.44, 1e-5);
}

// Hill's fit: both matrices have unit row sums, so a grey x maps to min(1, f(x)) with his
// rational RRT+ODT curve f(x) = (x(x + 0.0245786) − 0.000090537) / (x(0.983729x + 0.432951) + 0.238081);
// f → 1/0.983729 > 1, so bright greys saturate at 1.
TEST(ToneMap, AcesFollowsHillsCurveOnGreys) {
    float prev = -1.0f;
    for (float x = 0.0f; x < 50.0f; x = x * 1.3f + 0.01f) {
        const float in[3] = {x, x, x};
        float out[3];
        pbr::toneMapPixel(in, out, 0.0f, ToneMapper::Aces);
        const double f = (x * (x + 0.0245786) - 0.000090537) / (x * (0.983729 * x + 0.4329510) + 0.238081);
        EXPECT_NEAR(out[1], std::clamp(f, 0.0, 1.0), 2e-5) << "grey " << x;
        EXPECT_GE(out[1], prev);
        prev = out[1];
    }
}

TEST(ToneMap, NamesRoundTrip) {
    for (const std::string& name : pbr::toneMapperNames()) {
        const auto op = pbr::parseToneMapper(name);
        ASSERT_TRUE(op) << name;
        EXPECT_EQ(pbr::toString(*op), name);
    }
    EXPECT_FALSE(pbr::parseToneMapper("filmic"));
    EXPECT_EQ(pbr::toneMapperNames().size(), 4u);
}

}  // namespace
