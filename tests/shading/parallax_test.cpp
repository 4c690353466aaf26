// The parallax occlusion march and its self-shadowing (shaders/shared/parallax.h) on CPU-side
// height fields whose intersections are known in closed form: a constant height, a constant
// slope, a step (a wall), and the light's ray over that wall.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/glm.hpp>

namespace pbr::shader {
// The height field the shared header samples; each test sets it.
std::function<float(glm::vec2)> parallaxTestHeightField;
inline float parallaxHeight(glm::vec2 uv) {
    return parallaxTestHeightField(uv);
}
}  // namespace pbr::shader

#include "shared/parallax.h"

namespace {

using namespace pbr::shader;

// Unit tangent-space direction at `polarDeg` from the normal, `azimuthDeg` from the tangent.
vec3 parallaxTestDirection(float polarDeg, float azimuthDeg) {
    const float p = glm::radians(polarDeg), a = glm::radians(azimuthDeg);
    return {std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p)};
}

// UV moved per unit depth along the view ray, worked out here: the ray runs along −v, so its
// tangent-plane part is −(vx, vy)·t; t = depth · scale / vz; +y (the bitangent) is −V in UV.
vec2 parallaxTestUvPerDepth(vec3 v, float scale) {
    return vec2(-v.x, v.y) * (scale / v.z);
}

TEST(Parallax, ConstantHeightShiftsByTheClosedForm) {
    for (float h : {0.0f, 0.25f, 0.5f, 0.9f})
        for (float polar : {0.0f, 30.0f, 60.0f, 80.0f})
            for (float azimuth : {0.0f, 45.0f, 200.0f}) {
                parallaxTestHeightField = [h](vec2) { return h; };
                const vec3 v = parallaxTestDirection(polar, azimuth);
                const vec3 hit = parallaxMarch(vec2(0.3f, 0.7f), v, 0.05f);
                const vec2 want = parallaxTestUvPerDepth(v, 0.05f) * (1.0f - h);
                EXPECT_NEAR(hit.z, 1.0f - h, 1e-5f) << "h " << h << " polar " << polar;
                EXPECT_NEAR(hit.x, want.x, 1e-6f)
                    << "h " << h << " polar " << polar << " azimuth " << azimuth;
                EXPECT_NEAR(hit.y, want.y, 1e-6f)
                    << "h " << h << " polar " << polar << " azimuth " << azimuth;
            }
}

TEST(Parallax, ConstantSlopeIsHitExactlyByTheSecant) {
    // height(u) = a + k·u: the surface depth along the ray is linear, 1 − a − k(u0 + d·pu), so
    // the hit is d = (1 − a − k·u0) / (1 + k·pu); the linear search alone is off by up to a layer.
    const float a = 0.2f, k = 0.5f;
    parallaxTestHeightField = [a, k](vec2 uv) { return a + k * uv.x; };
    for (float polar : {10.0f, 45.0f, 70.0f})
        for (float azimuth : {0.0f, 180.0f, 90.0f}) {
            const vec3 v = parallaxTestDirection(polar, azimuth);
            const vec2 uv0(0.4f, 0.5f), perDepth = parallaxTestUvPerDepth(v, 0.1f);
            const float depth = (1.0f - a - k * uv0.x) / (1.0f + k * perDepth.x);
            const vec3 hit = parallaxMarch(uv0, v, 0.1f);
            EXPECT_NEAR(hit.z, depth, 1e-5f) << "polar " << polar << " azimuth " << azimuth;
            EXPECT_NEAR(hit.x, perDepth.x * depth, 1e-6f);
            EXPECT_NEAR(hit.y, perDepth.y * depth, 1e-6f);
        }
}

TEST(Parallax, TheTopOfTheReliefAndZeroScaleGiveNoOffset) {
    parallaxTestHeightField = [](vec2) { return 1.0f; };  // white: the surface itself
    EXPECT_EQ(parallaxMarch(vec2(0.5f), parallaxTestDirection(60.0f, 30.0f), 0.05f), vec3(0.0f));
    parallaxTestHeightField = [](vec2 uv) { return 0.5f + 0.5f * std::sin(40.0f * uv.x); };
    EXPECT_EQ(parallaxMarch(vec2(0.5f), parallaxTestDirection(60.0f, 30.0f), 0.0f), vec3(0.0f));
    EXPECT_EQ(parallaxShadow(vec2(0.5f), 0.7f, parallaxTestDirection(60.0f, 30.0f), 0.0f), 1.0f);
}

TEST(Parallax, StepCountGrowsTowardGrazingAngles) {
    EXPECT_EQ(parallaxStepCount(1.0f), kParallaxMinSteps);
    EXPECT_EQ(parallaxStepCount(0.0f), kParallaxMaxSteps);
    for (float c = 0.0f; c < 1.0f; c += 0.05f)
        EXPECT_GE(parallaxStepCount(c), parallaxStepCount(c + 0.05f));
}

// A wall: height 0 (the bottom) for u < 0.5, 1 (the top) from u = 0.5 on.
float parallaxTestWall(vec2 uv) {
    return uv.x < 0.5f ? 0.0f : 1.0f;
}

TEST(Parallax, AViewRayTowardAWallStopsAtItsFace) {
    parallaxTestHeightField = parallaxTestWall;
    // Entering 0.05 before the wall, looking toward +u (the viewer on the −u side): the ray
    // reaches u = 0.5 at depth 0.05 / pu, within one layer (a step is not linear).
    for (float polar : {40.0f, 60.0f, 75.0f}) {
        const vec3 v = parallaxTestDirection(polar, 180.0f);
        const float pu = parallaxTestUvPerDepth(v, 0.1f).x;
        const float wallDepth = 0.05f / pu;
        ASSERT_LT(wallDepth, 1.0f);
        const vec3 hit = parallaxMarch(vec2(0.45f, 0.5f), v, 0.1f);
        EXPECT_NEAR(hit.z, wallDepth, 1.0f / float(parallaxStepCount(v.z))) << "polar " << polar;
        EXPECT_NEAR(hit.x, pu * hit.z, 1e-6f)
            << "polar " << polar << ": the hit is on the view ray";
    }
    // Looking away from the wall the ray reaches the bottom: depth 1.
    const vec3 away = parallaxTestDirection(60.0f, 0.0f);
    EXPECT_NEAR(parallaxMarch(vec2(0.45f, 0.5f), away, 0.1f).z, 1.0f, 1e-6f);
}

TEST(Parallax, TheWallShadowsTheFloorWhereTheLightRayMeetsIt) {
    parallaxTestHeightField = parallaxTestWall;
    // A floor point (depth 1) 0.1 before the wall. The ray toward a light at tan θ over +u rises
    // through the relief (scale 0.1) in 0.1·tan θ of UV: it meets the wall when that exceeds 0.1.
    const vec2 floor(0.4f, 0.5f);
    const vec3 steep = parallaxTestDirection(std::atan(0.8f) * 57.29578f, 0.0f);  // reaches 0.08
    const vec3 low = parallaxTestDirection(std::atan(2.0f) * 57.29578f, 0.0f);  // wall at mid-rise
    const vec3 behind = parallaxTestDirection(std::atan(2.0f) * 57.29578f, 180.0f);
    EXPECT_EQ(parallaxShadow(floor, 1.0f, steep, 0.1f), 1.0f);
    EXPECT_EQ(parallaxShadow(floor, 1.0f, low, 0.1f), 0.0f);
    EXPECT_EQ(parallaxShadow(floor, 1.0f, behind, 0.1f), 1.0f);  // the light behind: open floor
    // On top of the wall nothing is above: lit whatever the direction.
    EXPECT_EQ(parallaxShadow(vec2(0.6f, 0.5f), 0.0f, low, 0.1f), 1.0f);
    EXPECT_EQ(parallaxShadow(floor, 1.0f, parallaxTestDirection(0.0f, 0.0f), 0.1f),
              1.0f);  // from above
}

}  // namespace
