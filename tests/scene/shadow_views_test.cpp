// The shadow views' fitting (src/scene/shadow_views.h) without a device: what each view must
// see follows from the bounds and the light, checked by projecting points through the matrices.
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/constants.hpp>

#include "scene/shadow_views.h"

namespace {

using pbr::shader::GpuLight;

GpuLight makeLight(int kind, glm::vec3 position, glm::vec3 direction, float outerDeg = 45.0f) {
    GpuLight l{};
    l.positionType = glm::vec4(position, float(kind));
    l.directionRange = glm::vec4(glm::normalize(direction), 0.0f);
    l.cone = {std::cos(glm::radians(outerDeg * 0.8f)), std::cos(glm::radians(outerDeg)), 0.0f, 0.0f};
    return l;
}

glm::vec3 ndcOf(const pbr::shader::ShadowView& view, glm::vec3 p) {
    const glm::vec4 clip = view.viewProj * glm::vec4(p, 1.0f);
    return glm::vec3(clip) / clip.w;
}

bool inside(glm::vec3 ndc, float xyLimit = 1.0f) {
    return std::abs(ndc.x) <= xyLimit && std::abs(ndc.y) <= xyLimit && ndc.z >= 0.0f && ndc.z <= 1.0f;
}

const glm::vec3 kLo{-3.0f, -0.5f, -2.0f}, kHi{4.0f, 2.5f, 1.0f};

TEST(ShadowViews, DirectionalViewHoldsEveryCornerOfTheBounds) {
    std::vector<GpuLight> lights = {makeLight(pbr::shader::kLightDirectional, {}, {-0.3f, -1.0f, 0.7f})};
    const pbr::ShadowPlan plan = pbr::planShadowViews(lights, kLo, kHi, 1024, 1.5f);
    ASSERT_EQ(plan.views.size(), 1u);
    EXPECT_EQ(lights[0].cone.w, 0.0f);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? kHi.x : kLo.x, (corner & 2) ? kHi.y : kLo.y, (corner & 4) ? kHi.z : kLo.z);
        EXPECT_TRUE(inside(ndcOf(plan.views[0], p))) << "corner " << corner;
    }
    // Depth grows along the light's travel: a point further down the beam is deeper.
    const glm::vec3 centre = 0.5f * (kLo + kHi), dir = glm::normalize(glm::vec3(lights[0].directionRange));
    EXPECT_LT(ndcOf(plan.views[0], centre).z, ndcOf(plan.views[0], centre + dir).z);
}

TEST(ShadowViews, SpotViewHoldsItsConeAndPointCubeFacesHoldEveryDirectionWithAMargin) {
    std::vector<GpuLight> lights = {makeLight(pbr::shader::kLightSpot, {0, 2, 0}, {0.2f, -1.0f, 0.1f}, 40.0f),
                                    makeLight(pbr::shader::kLightPoint, {1, 1, 0}, {0, -1, 0})};
    const int size = 512;
    const float radius = 1.5f;
    const pbr::ShadowPlan plan = pbr::planShadowViews(lights, kLo, kHi, size, radius);
    ASSERT_EQ(plan.views.size(), 7u);
    EXPECT_EQ(lights[0].cone.w, 0.0f);
    EXPECT_EQ(lights[1].cone.w, 1.0f);
    EXPECT_EQ(plan.views[0].params.z, 0.0f);
    for (int face = 1; face < 7; ++face) EXPECT_EQ(plan.views[size_t(face)].params.z, 1.0f);
    // The filter's taps reach radius + 1 texels: a point on a face's 90° edge must stay that far inside.
    const float margin = 1.0f - 2.0f * (radius + 1.0f) / float(size);
    std::mt19937 rng(7);
    std::normal_distribution<float> gauss;
    for (int i = 0; i < 2000; ++i) {
        const glm::vec3 d = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
        const glm::vec3 a = glm::abs(d);
        const int face = a.x >= a.y && a.x >= a.z ? (d.x > 0 ? 0 : 1) : a.y >= a.z ? (d.y > 0 ? 2 : 3) : (d.z > 0 ? 4 : 5);
        const glm::vec3 p = glm::vec3(1, 1, 0) + d * 2.0f;
        EXPECT_TRUE(inside(ndcOf(plan.views[size_t(1 + face)], p), margin)) << "direction " << i;
        // Inside the spot's cone (here 30° off its axis) is inside the spot's view.
        const glm::vec3 axis = glm::normalize(glm::vec3(lights[0].directionRange));
        if (glm::dot(d, axis) > std::cos(glm::radians(30.0f))) {
            EXPECT_TRUE(inside(ndcOf(plan.views[0], glm::vec3(0, 2, 0) + d * 2.0f), margin)) << "spot " << i;
        }
    }
}

TEST(ShadowViews, LightsPastTheLayerBudgetAndLightsWithShadowOffGetNone) {
    std::vector<GpuLight> lights;
    for (int i = 0; i < 5; ++i) lights.push_back(makeLight(pbr::shader::kLightPoint, {float(i), 3, 0}, {0, -1, 0}));
    lights[1].cone.w = -1.0f;  // this one casts no shadow
    lights.push_back(makeLight(pbr::shader::kLightDirectional, {}, {0, -1, 0}));
    const pbr::ShadowPlan plan = pbr::planShadowViews(lights, kLo, kHi, 256, 1.5f, 19);
    // 6 + (off) + 6 + 6 = 18 layers; the fifth point light does not fit in 19, the directional one does.
    EXPECT_EQ(lights[0].cone.w, 0.0f);
    EXPECT_EQ(lights[1].cone.w, -1.0f);
    EXPECT_EQ(lights[2].cone.w, 6.0f);
    EXPECT_EQ(lights[3].cone.w, 12.0f);
    EXPECT_EQ(lights[4].cone.w, -1.0f);
    EXPECT_EQ(lights[5].cone.w, 18.0f);
    EXPECT_EQ(plan.views.size(), 19u);
    EXPECT_EQ(plan.unshadowedLights, 1);
    pbr::disableShadows(lights);
    for (const GpuLight& l : lights) EXPECT_EQ(l.cone.w, -1.0f);
}

// A point light beside the bounds: the faces looking away see nothing and are marked empty,
// the faces toward the bounds are not.
TEST(ShadowViews, CubeFacesThatSeeNoneOfTheSceneAreMarkedEmpty) {
    std::vector<GpuLight> lights = {makeLight(pbr::shader::kLightPoint, {10, 1, 0}, {0, -1, 0})};
    const pbr::ShadowPlan plan = pbr::planShadowViews(lights, kLo, kHi, 256, 1.5f);
    ASSERT_EQ(plan.views.size(), 6u);
    const float expectedEmpty[6] = {1, 0, 1, 1, 1, 1};  // only −X looks toward the bounds
    for (int face = 0; face < 6; ++face) EXPECT_EQ(plan.views[size_t(face)].params.w, expectedEmpty[face]) << face;
    std::vector<GpuLight> inside = {makeLight(pbr::shader::kLightPoint, {0, 1, 0}, {0, -1, 0})};
    for (const auto& view : pbr::planShadowViews(inside, kLo, kHi, 256, 1.5f).views) EXPECT_EQ(view.params.w, 0.0f);
}

TEST(ShadowViews, WideSpotsUseACube) {
    std::vector<GpuLight> lights = {makeLight(pbr::shader::kLightSpot, {0, 2, 0}, {0, -1, 0}, 75.0f)};
    EXPECT_EQ(pbr::shadowLayersOf(lights[0]), 6);
    EXPECT_EQ(pbr::planShadowViews(lights, kLo, kHi, 256, 1.5f).views.size(), 6u);
}

}  // namespace
