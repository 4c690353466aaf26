// Pixel metrics and the verdicts built on them: the regression cases every golden-image tool
// must get right.
#include <gtest/gtest.h>

#include <cmath>

#include "compare/compare.h"
#include "compare_test_util.h"
#include "core/error.h"

namespace pbr::compare {
namespace {

using testutil::flat;
using testutil::makeImage;
using testutil::pattern;

CompareResult run(const Image& ref, const Image& cand, const Tolerance& t,
                  std::vector<uint8_t> mask = {}) {
    return compareImages(makeCompareInputs(ref, cand, false, std::move(mask)), t);
}

TEST(CompareMetrics, IdenticalImagesPassWithZeroMetrics) {
    const Image img = pattern(32, 24);
    const CompareResult r = run(img, img, {});
    EXPECT_TRUE(r.pass());
    EXPECT_EQ(r.pixels.comparedPixels, 32u * 24u);
    EXPECT_EQ(r.pixels.maxAbs, 0.0);
    EXPECT_EQ(r.pixels.meanAbs, 0.0);
    EXPECT_EQ(r.pixels.rmse, 0.0);
    EXPECT_TRUE(std::isinf(r.pixels.psnr));
    EXPECT_EQ(r.pixels.overThreshold, 0u);
    EXPECT_EQ(r.pixels.failing, 0u);
    EXPECT_EQ(r.flipStats.mean, 0.0);
    EXPECT_EQ(r.flipStats.max, 0.0);
}

TEST(CompareMetrics, OneChangedPixelFailsExactButPassesWithFraction) {
    const Image ref = pattern(64, 64);
    Image cand = ref;
    cand.at(10, 20)[1] += 0.25f;
    Tolerance exact;
    exact.threshold = 0.0f;
    exact.failFraction = 0.0;
    const CompareResult strict = run(ref, cand, exact);
    EXPECT_FALSE(strict.pass());
    EXPECT_EQ(strict.pixels.failing, 1u);
    EXPECT_EQ(strict.pixels.overThreshold, 1u);
    EXPECT_NEAR(strict.pixels.maxAbs, 0.25, 1e-6);
    EXPECT_EQ(strict.pixels.maxX, 10);
    EXPECT_EQ(strict.pixels.maxY, 20);
    EXPECT_EQ(strict.pixels.maxChannel, 1);
    EXPECT_NEAR(strict.pixels.meanAbs, 0.25 / (64.0 * 64.0 * 4.0), 1e-9);
    EXPECT_NEAR(strict.pixels.rmse, std::sqrt(0.25 * 0.25 / (64.0 * 64.0 * 4.0)), 1e-7);
    ASSERT_EQ(strict.verdict.reasons().size(), 1u);
    EXPECT_NE(strict.verdict.reasons()[0].find("1 of 4096 pixels"), std::string::npos)
        << strict.verdict.reasons()[0];

    Tolerance loose = exact;
    loose.failFraction = 1e-3;  // 4.1 pixels of 4096
    EXPECT_TRUE(run(ref, cand, loose).pass());
}

// Shift the pattern right by one pixel, replicating the left edge.
Image shiftedRight(const Image& img) {
    return makeImage(img.width, img.height,
                     [&](int x, int y, int c) { return img.at(std::max(x - 1, 0), y)[c]; });
}

// The pattern inside a 2-pixel flat frame, as a rendered object on a background: a one-pixel move
// then loses no content over the image edge.
Image framedPattern(int w, int h) {
    const Image p = pattern(w, h);
    return makeImage(w, h, [&](int x, int y, int c) {
        const bool frame = x < 2 || y < 2 || x >= w - 2 || y >= h - 2;
        return frame ? (c == 3 ? 1.0f : 0.05f) : p.at(x, y)[c];
    });
}

TEST(CompareMetrics, OnePixelShiftPassesWithinRadiusOne) {
    const Image ref = framedPattern(48, 48);
    const Image cand = shiftedRight(ref);
    Tolerance t;
    t.threshold = 0.0f;
    t.failFraction = 0.0;
    t.shiftRadius = 0;
    const CompareResult r0 = run(ref, cand, t);
    EXPECT_FALSE(r0.pass());
    EXPECT_GT(r0.pixels.failingFraction(), 0.1);
    t.shiftRadius = 1;
    const CompareResult r1 = run(ref, cand, t);
    EXPECT_TRUE(r1.pass()) << r1.verdict.reasons()[0];
    EXPECT_EQ(r1.pixels.failing, 0u);
    EXPECT_EQ(r1.pixels.overThreshold, r0.pixels.overThreshold);  // raw counts ignore the shift
}

TEST(CompareMetrics, ShiftRadiusStillCatchesAnAddedSpot) {
    // Matching in both directions: a spot present only in the candidate has no match in the
    // reference's neighbourhood, even though the reference pixel finds background nearby.
    const Image ref = flat(16, 16, 0.2f, 0.2f, 0.2f);
    Image cand = ref;
    for (int c = 0; c < 3; ++c) cand.at(8, 8)[c] = 1.0f;
    Tolerance t;
    t.threshold = 0.01f;
    t.shiftRadius = 2;
    const CompareResult r = run(ref, cand, t);
    EXPECT_FALSE(r.pass());
    EXPECT_EQ(r.pixels.failing, 1u);
}

TEST(CompareMetrics, TenPercentBrighterIsCaught) {
    const Image ref = pattern(64, 64);
    const Image cand = makeImage(
        64, 64, [&](int x, int y, int c) { return c == 3 ? 1.0f : 1.1f * ref.at(x, y)[c]; });
    Tolerance pixels;
    pixels.threshold = 0.01f;
    pixels.failFraction = 0.01;
    const CompareResult r = run(ref, cand, pixels);
    EXPECT_FALSE(r.pass());
    EXPECT_GT(r.pixels.overThresholdFraction(), 0.4);
    EXPECT_NEAR(r.pixels.maxAbs, 0.1 * 0.7, 0.01);  // brightest channel ~0.7
    // The relative threshold sees the change as ~9.5% of the mean magnitude everywhere.
    Tolerance relative;
    relative.relativeThreshold = 0.05f;
    EXPECT_FALSE(run(ref, cand, relative).pass());
    relative.relativeThreshold = 0.11f;
    EXPECT_TRUE(run(ref, cand, relative).pass());
    // FLIP notices it too, while it passes a strict bound on identical images.
    Tolerance flip;
    flip.flipMean = 0.01;
    const CompareResult f = run(ref, cand, flip);
    EXPECT_FALSE(f.pass());
    EXPECT_GT(f.flipStats.mean, 0.01);
    EXPECT_TRUE(run(ref, ref, flip).pass());
}

TEST(CompareMetrics, MaskedPixelsAreIgnored) {
    const Image ref = pattern(16, 16);
    Image cand = ref;
    cand.at(3, 3)[0] = 5.0f;
    std::vector<uint8_t> mask(16 * 16, 1);
    mask[3 * 16 + 3] = 0;
    const CompareResult r = run(ref, cand, {}, mask);
    EXPECT_TRUE(r.pass());
    EXPECT_EQ(r.pixels.comparedPixels, 16u * 16u - 1u);
    EXPECT_EQ(r.pixels.maxAbs, 0.0);
    EXPECT_FALSE(run(ref, cand, {}).pass());
}

TEST(CompareMetrics, AlphaIsComparedUnlessDisabled) {
    const Image ref = flat(8, 8, 0.5f, 0.5f, 0.5f, 1.0f);
    const Image cand = flat(8, 8, 0.5f, 0.5f, 0.5f, 0.5f);
    EXPECT_FALSE(run(ref, cand, {}).pass());
    Tolerance rgbOnly;
    rgbOnly.compareAlpha = false;
    EXPECT_TRUE(run(ref, cand, rgbOnly).pass());
}

TEST(CompareMetrics, MeanAndRmseRenormaliseOverComparedPixels) {
    const Image ref = flat(4, 4, 0.0f, 0.0f, 0.0f, 0.0f);
    const Image cand = flat(4, 4, 0.5f, 0.5f, 0.5f, 0.5f);
    std::vector<uint8_t> mask(16, 0);
    mask[0] = mask[5] = 1;
    const CompareResult r = run(ref, cand, {}, mask);
    EXPECT_NEAR(r.pixels.meanAbs, 0.5, 1e-9);
    EXPECT_NEAR(r.pixels.rmse, 0.5, 1e-9);
    EXPECT_NEAR(r.pixels.psnr, 20.0 * std::log10(2.0), 1e-9);
}

TEST(CompareMetrics, AnyOfPassesWhenOneCheckDoes) {
    const Image ref = pattern(32, 32);
    Image cand = ref;
    cand.at(5, 5)[0] += 0.5f;
    Tolerance t;
    t.threshold = 0.0f;
    t.flipMean = 0.5;
    EXPECT_FALSE(run(ref, cand, t).pass());  // all-of: pixel check fails
    t.combine = Combine::AnyOf;
    const CompareResult r = run(ref, cand, t);
    EXPECT_TRUE(r.pass());
    ASSERT_EQ(r.verdict.checks.size(), 2u);
    EXPECT_FALSE(r.verdict.checks[0].pass);
    EXPECT_TRUE(r.verdict.checks[1].pass);
}

CompareResult runHdr(const Image& ref, const Image& cand, const Tolerance& t) {
    return compareImages(makeCompareInputs(ref, cand, true), t);
}

const CheckOutcome* findCheck(const CompareResult& r, const std::string& name) {
    for (const CheckOutcome& c : r.verdict.checks)
        if (c.name == name) return &c;
    return nullptr;
}

// A NaN image compared with itself used to fail saying only "max difference 0"; now the failure
// says why, counts the pixels and names the first.
TEST(CompareMetrics, NaNPixelsAreCountedAndFailEvenAgainstThemselves) {
    Image img = flat(8, 8, 0.5f, 0.5f, 0.5f);
    img.at(3, 2)[1] = std::nanf("");
    img.at(6, 5)[0] = std::nanf("");
    const CompareResult r = runHdr(img, img, {});
    EXPECT_FALSE(r.pass());
    EXPECT_EQ(r.pixels.nonFinite.reference, 2u);
    EXPECT_EQ(r.pixels.nonFinite.candidate, 2u);
    const CheckOutcome* finite = findCheck(r, "finite");
    ASSERT_NE(finite, nullptr);
    EXPECT_NE(finite->detail.find("2 in the reference, 2 in the candidate; the first at (3, 2) of the reference is nan"),
              std::string::npos)
        << finite->detail;
}

// An all-NaN candidate used to pass a FLIP-only tolerance (FLIP maps NaN to black); any-of cannot
// waive the check either.
TEST(CompareMetrics, AnAllNaNImageFailsAFlipOnlyAndAnAnyOfTolerance) {
    const Image ref = flat(8, 8, 0.0f, 0.0f, 0.0f);
    const Image nan = flat(8, 8, std::nanf(""), std::nanf(""), std::nanf(""), std::nanf(""));
    Tolerance t;
    t.flipMean = 0.5;
    EXPECT_FALSE(runHdr(nan, nan, t).pass());
    t.threshold = 1e9f;
    t.combine = Combine::AnyOf;
    const CompareResult r = runHdr(ref, nan, t);
    EXPECT_FALSE(r.pass());
    EXPECT_EQ(r.pixels.nonFinite.candidate, 64u);
}

TEST(CompareMetrics, AnInfinitePixelIsAFailureNotAnInternalError) {
    Image ref = flat(8, 8, 1.0f, 1.0f, 1.0f);
    Image cand = ref;
    cand.at(1, 1)[2] = INFINITY;
    ref.at(4, 4)[0] = cand.at(4, 4)[0] = INFINITY;  // inf - inf: ImageBufAlgo::compare gave up
    CompareResult r;
    ASSERT_NO_THROW(r = runHdr(ref, cand, {}));
    EXPECT_FALSE(r.pass());
    ASSERT_NE(findCheck(r, "finite"), nullptr);
    EXPECT_NE(findCheck(r, "finite")->detail.find("1 in the reference, 2 in the candidate"), std::string::npos)
        << findCheck(r, "finite")->detail;
    EXPECT_TRUE(std::isinf(r.pixels.maxAbs));
    EXPECT_EQ(r.pixels.maxX, 1);
    EXPECT_EQ(r.pixels.maxY, 1);
    EXPECT_EQ(r.pixels.meanAbs, 0.0) << "the averages skip the unbounded pairs";
}

// Found by fuzz_compare: two finite values too far apart for a float difference (±3.0e38) made
// ImageBufAlgo::compare fail, which ended on an internal check.
TEST(CompareMetrics, FiniteValuesWhoseDifferenceOverflowsAreAnInfiniteDifference) {
    const Image ref = flat(4, 4, 3.0e38f, 0.0f, 0.0f);
    const Image cand = flat(4, 4, -3.0e38f, 0.0f, 0.0f);
    CompareResult r;
    ASSERT_NO_THROW(r = runHdr(ref, cand, {}));
    EXPECT_FALSE(r.pass());
    EXPECT_TRUE(std::isinf(r.pixels.maxAbs));
    EXPECT_EQ(r.pixels.failing, 16u);
    EXPECT_EQ(findCheck(r, "finite"), nullptr) << "every value is finite";
}

TEST(CompareMetrics, SizeMismatchInMemoryNamesBothSizes) {
    try {
        makeCompareInputs(flat(8, 6, 0, 0, 0), flat(8, 5, 0, 0, 0), false);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("8x5"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("8x6"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace pbr::compare
