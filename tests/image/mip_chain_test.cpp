#include "image/mip_chain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

// The IEC 61966-2-1 transfer functions in double precision: the oracle for the 8-bit tables.
double decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

std::vector<uint8_t> noise(int w, int h) {
    std::vector<uint8_t> px(size_t(w) * size_t(h) * 4);
    uint32_t state = 12345;
    for (uint8_t& v : px) v = uint8_t((state = state * 1664525u + 1013904223u) >> 24);
    return px;
}

// The chain as one vector per level, from level 0.
std::vector<std::vector<uint8_t>> chainOf(const std::vector<uint8_t>& level0, int w, int h, bool srgb) {
    const std::vector<size_t> offsets = pbr::rgba8MipOffsets(w, h);
    std::vector<uint8_t> chain(offsets.back());
    std::copy(level0.begin(), level0.end(), chain.begin());
    pbr::buildRgba8Mips(chain, w, h, srgb);
    std::vector<std::vector<uint8_t>> levels;
    for (size_t m = 0; m + 1 < offsets.size(); ++m)
        levels.emplace_back(chain.begin() + std::ptrdiff_t(offsets[m]), chain.begin() + std::ptrdiff_t(offsets[m + 1]));
    return levels;
}

TEST(MipChain, LevelSizesHalveDownToOneTexel) {
    const auto levels = chainOf(noise(12, 5), 12, 5, false);
    ASSERT_EQ(levels.size(), 4u);  // 12x5, 6x2, 3x1, 1x1
    const size_t texels[] = {60, 12, 3, 1};
    for (size_t m = 0; m < levels.size(); ++m) EXPECT_EQ(levels[m].size(), texels[m] * 4) << "level " << m;
}

// Each texel is the mean of the 2×2 below it — in linear light for sRGB colour — rounded to
// nearest; an odd side repeats its edge texel.
TEST(MipChain, TexelsAreTheRoundedMeanOfTheTwoByTwoBelow) {
    for (bool srgb : {false, true}) {
        const int w = 7, h = 4;
        const std::vector<uint8_t> src = noise(w, h);
        const auto levels = chainOf(src, w, h, srgb);
        const std::vector<uint8_t>& level1 = levels[1];  // 3x2
        int worst = 0;
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 3; ++x)
                for (int c = 0; c < 4; ++c) {
                    double sum = 0;
                    for (int dy = 0; dy < 2; ++dy)
                        for (int dx = 0; dx < 2; ++dx) {
                            const int sx = std::min(2 * x + dx, w - 1), sy = 2 * y + dy;
                            const double byte = src[(size_t(sy) * w + sx) * 4 + size_t(c)];
                            sum += srgb && c < 3 ? decode(byte / 255.0) * 255.0 : byte;
                        }
                    const double mean = sum / 4;
                    const long expected = std::lround(srgb && c < 3 ? encode(mean / 255.0) * 255.0 : mean);
                    worst = std::max(worst, int(std::abs(long(level1[(size_t(y) * 3 + x) * 4 + size_t(c)]) - expected)));
                }
        // Off by one only where the exact mean lies within 1/65535 of a rounding boundary.
        EXPECT_LE(worst, srgb ? 1 : 0) << (srgb ? "sRGB" : "linear");
    }
}

// Averaging sRGB bytes as stored would darken: black and white average to 128 in linear light
// re-encoded (188), not 128.
TEST(MipChain, SrgbColourIsAveragedInLinearLight) {
    const std::vector<uint8_t> checker = {0, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0};
    const auto srgb = chainOf(checker, 2, 2, true);
    EXPECT_EQ(srgb[1][0], uint8_t(std::lround(encode(0.5) * 255)));
    EXPECT_EQ(srgb[1][3], 128);  // alpha is data
    const auto data = chainOf(checker, 2, 2, false);
    EXPECT_EQ(data[1][0], 128);
}

}  // namespace
