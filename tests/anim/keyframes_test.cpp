// Track interpolation against closed forms.
#include "anim/keyframes.h"

#include <gtest/gtest.h>

namespace pbr::anim {
namespace {

TrackDesc track(TrackInterpolation interpolation, std::vector<std::pair<float, float>> keys) {
    TrackDesc t;
    t.path = "x";
    t.interpolation = interpolation;
    for (auto [frame, value] : keys) t.keys.push_back({frame, {value}});
    return t;
}

float at(const TrackDesc& t, float frame) {
    return sampleTrack(t, frame).front();
}

TEST(Keyframes, HoldsOutsideTheKeys) {
    for (auto mode : {TrackInterpolation::Step, TrackInterpolation::Linear,
                      TrackInterpolation::Smooth, TrackInterpolation::Ease}) {
        const TrackDesc t = track(mode, {{10, 2}, {20, 4}});
        EXPECT_EQ(at(t, 0), 2.0f);
        EXPECT_EQ(at(t, 30), 4.0f);
        EXPECT_EQ(at(t, 10), 2.0f);
        EXPECT_EQ(at(t, 20), 4.0f);
    }
}

TEST(Keyframes, StepLinearAndEase) {
    EXPECT_EQ(at(track(TrackInterpolation::Step, {{0, 1}, {10, 5}}), 9.99f), 1.0f);
    EXPECT_FLOAT_EQ(at(track(TrackInterpolation::Linear, {{0, 0}, {29, 1}}), 14.5f), 0.5f);
    EXPECT_FLOAT_EQ(at(track(TrackInterpolation::Linear, {{0, 0}, {10, 1}, {20, -1}}), 15.0f),
                    0.0f);
    // ease: 3t² − 2t³ at t = 0.25 is 0.15625.
    EXPECT_FLOAT_EQ(at(track(TrackInterpolation::Ease, {{0, 0}, {4, 8}}), 1.0f), 8.0f * 0.15625f);
    EXPECT_FLOAT_EQ(easeInOut(0.5f), 0.5f);
}

TEST(Keyframes, SmoothPassesThroughKeysAndReproducesQuadratics) {
    // Central differences are exact derivatives of a quadratic, and a cubic Hermite segment with
    // exact end values and derivatives reproduces it: x² sampled between the interior keys.
    const TrackDesc t = track(TrackInterpolation::Smooth, {{0, 0}, {1, 1}, {2, 4}, {3, 9}});
    EXPECT_NEAR(at(t, 1.5f), 2.25f, 1e-5f);
    EXPECT_NEAR(at(t, 1.25f), 1.5625f, 1e-5f);
    EXPECT_FLOAT_EQ(at(t, 2.0f), 4.0f);
    // Collinear keys stay on the line, also with uneven spacing.
    const TrackDesc line = track(TrackInterpolation::Smooth, {{0, 0}, {1, 2}, {5, 10}});
    EXPECT_NEAR(at(line, 3.0f), 6.0f, 1e-5f);
}

TEST(Keyframes, ArrayValuesInterpolatePerComponent) {
    TrackDesc t;
    t.interpolation = TrackInterpolation::Linear;
    t.arrayValue = true;
    t.keys = {{0, {0, 10, 100}}, {4, {4, 10, 0}}};
    const std::vector<float> v = sampleTrack(t, 1.0f);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_FLOAT_EQ(v[0], 1.0f);
    EXPECT_FLOAT_EQ(v[1], 10.0f);
    EXPECT_FLOAT_EQ(v[2], 75.0f);
}

}  // namespace
}  // namespace pbr::anim
