// The tracer's visibility against closed forms. A cosine-weighted direction projects to a point
// uniform on the unit disc (Malley), so the fraction of cosine-weighted directions with a
// property is the fraction of the disc's area that has it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "occlusion/occlusion_tracer.h"

namespace pbr {
namespace {

constexpr int kSamples = 4096;
// Four standard deviations of a binomial estimate at p = 1/2 (stratified samples do better).
const double kTolerance = 4.0 * std::sqrt(0.25 / kSamples);

// A quad from four corners (two triangles).
OccluderMesh occluderQuad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    return {{a, b, c, d}, {0, 1, 2, 0, 2, 3}};
}

// The wall x = d, y in [0, H], z in [-H, H]: beside the origin, which looks up +Y.
OccluderMesh wallAt(float d, float h) {
    return occluderQuad({d, 0, -h}, {d, h, -h}, {d, h, h}, {d, 0, h});
}

// A half-space wall at distance d beside a point looking along the plane's normal: a ray of
// length R reaches it iff its disc coordinate toward the wall exceeds a = d / R; the disc's area
// beyond the chord at a is (acos a − a √(1 − a²)) / π.
double wallVisibility(double a) {
    return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / std::numbers::pi;
}

TEST(OcclusionClosedForm, AnOpenPlaneSeesEverything) {
    const std::vector<OccluderMesh> meshes = {
        occluderQuad({-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1})};
    const OcclusionTracer tracer(meshes);
    EXPECT_EQ(tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, kSamples, 1e-4f, 100.0f, 7), 1.0f);
}

TEST(OcclusionClosedForm, AnInfiniteWallBesideAPointHidesHalfOfTheCosineWeightedHemisphere) {
    // Far larger than the ray length: for the rays it is an infinite half-space wall.
    const std::vector<OccluderMesh> meshes = {wallAt(1.0f, 1e5f)};
    const OcclusionTracer tracer(meshes);
    const float v = tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, kSamples, 1e-4f, 1e4f, 11);
    EXPECT_NEAR(v, 0.5, kTolerance);  // ≈ 1/2 + (d/R)/π… with d/R = 1e-4
    EXPECT_NEAR(v, wallVisibility(1e-4), kTolerance);
}

TEST(OcclusionClosedForm, AWallWithinTheMaximumDistanceFollowsTheChordArea) {
    for (const double ratio : {0.25, 0.5, 0.8}) {  // d / R
        const std::vector<OccluderMesh> meshes = {wallAt(1.0f, 100.0f)};
        const OcclusionTracer tracer(meshes);
        const float v =
            tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, kSamples, 1e-4f, float(1.0 / ratio), 3);
        EXPECT_NEAR(v, wallVisibility(ratio), kTolerance) << "d/R = " << ratio;
    }
}

TEST(OcclusionClosedForm, TheFloorOfAnOpenBoxSeesTheOpeningsViewFactor) {
    // Point at the centre of the floor of a box 2a wide and h tall, open at the top: the view
    // factor of a differential area to a parallel coaxial rectangle, four corner rectangles of
    // A = B = a / h each: F = (2/π) [A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))].
    const float a = 1.0f, h = 1.5f;
    const std::vector<OccluderMesh> meshes = {
        occluderQuad({-a, 0, -a}, {a, 0, -a}, {a, h, -a}, {-a, h, -a}),
        occluderQuad({-a, 0, a}, {a, 0, a}, {a, h, a}, {-a, h, a}),
        occluderQuad({-a, 0, -a}, {-a, 0, a}, {-a, h, a}, {-a, h, -a}),
        occluderQuad({a, 0, -a}, {a, 0, a}, {a, h, a}, {a, h, -a}),
        occluderQuad({-a, 0, -a}, {-a, 0, a}, {a, 0, a}, {a, 0, -a})};
    const OcclusionTracer tracer(meshes);
    const double A = a / h, s = std::sqrt(1.0 + A * A);
    const double expected = 2.0 / std::numbers::pi * (2.0 * A / s * std::atan(A / s));
    EXPECT_NEAR(tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, kSamples, 1e-4f, 1e3f, 5), expected,
                kTolerance);
}

TEST(OcclusionClosedForm, TheSameSeedGivesTheSameValueAndOtherSeedsAgreeStatistically) {
    const std::vector<OccluderMesh> meshes = {wallAt(1.0f, 100.0f)};
    const OcclusionTracer tracer(meshes);
    const float first = tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, 256, 1e-4f, 2.0f, 42);
    EXPECT_EQ(tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, 256, 1e-4f, 2.0f, 42), first);
    double mean = 0.0;
    for (uint64_t seed = 0; seed < 64; ++seed)
        mean += tracer.visibility({0, 1e-4f, 0}, {0, 1, 0}, 256, 1e-4f, 2.0f, seed);
    EXPECT_NEAR(mean / 64.0, wallVisibility(0.5), kTolerance);
}

TEST(OcclusionClosedForm, CosineDirectionsAreUnitAndAboveTheHorizon) {
    for (int i = 0; i < 64; ++i) {
        const glm::vec3 d = cosineHemisphereDirection(i, 64, 0.3f, 0.7f);
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
        EXPECT_GE(d.z, 0.0f);
    }
}

}  // namespace
}  // namespace pbr
