// Format features are checked, not assumed: a device that lacks one pbrender uses is reported
// with the format, its use and the missing feature (and auto-selection skips it), while lavapipe
// has them all.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gpu/format_requirements.h"
#include "render_test_util.h"

namespace {

using ::testing::HasSubstr;

TEST(FormatRequirements, ADeviceWithEveryFeatureMissesNothing) {
    EXPECT_TRUE(pbr::gpu::missingFormatFeatures([](vk::Format) { return ~vk::FormatFeatureFlags(); }).empty());
}

TEST(FormatRequirements, MissingLinearFilteringOfFloatCubesIsNamed) {
    const auto missing = pbr::gpu::missingFormatFeatures([](vk::Format f) {
        vk::FormatFeatureFlags all = ~vk::FormatFeatureFlags();
        if (f == vk::Format::eR32G32B32A32Sfloat) all &= ~vk::FormatFeatureFlags(vk::FormatFeatureFlagBits::eSampledImageFilterLinear);
        return all;
    });
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_THAT(missing[0], HasSubstr("R32G32B32A32Sfloat for environment cube maps"));
    EXPECT_THAT(missing[0], HasSubstr("SampledImageFilterLinear"));
}

TEST(FormatRequirements, UploadsOfSrgbTexturesAreRequired) {
    const auto missing = pbr::gpu::missingFormatFeatures([](vk::Format f) {
        vk::FormatFeatureFlags all = ~vk::FormatFeatureFlags();
        if (f == vk::Format::eR8G8B8A8Srgb) all &= ~vk::FormatFeatureFlags(vk::FormatFeatureFlagBits::eTransferDst);
        return all;
    });
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_THAT(missing[0], HasSubstr("sRGB textures"));
}

TEST(FormatRequirements, TheTestDeviceHasThemAll) {
    EXPECT_TRUE(pbr::test::sharedRenderer().device().usable) << pbr::test::sharedRenderer().device().rejectReason;
}

}  // namespace
