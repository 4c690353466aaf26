// One Renderer renders the same scene bit-identically twice, and switching between scenes that
// need different frame targets (size), pipelines (MSAA 1 / 4) and environments gives exactly what
// a fresh Renderer gives.
#include <gtest/gtest.h>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

// The sphere grid in the studio with importance-sampled IBL, MSAA 4, 64×64.
pbr::Scene sceneA() {
    pbr::Scene scene = pbr::defaultScene();
    scene.render.width = 64;
    scene.render.height = 64;
    scene.render.msaa = 4;
    scene.render.iblSamples = 8;
    return scene;
}

// One sphere under a uniform tinted sky and a spot light, no MSAA, 80×48, colour background.
pbr::Scene sceneB() {
    pbr::Scene scene = darkSphereScene();
    scene.render.width = 80;
    scene.render.height = 48;
    scene.render.msaa = 1;
    scene.render.ibl = pbr::IblMode::Importance;
    scene.render.iblSamples = 8;
    scene.render.ambient = 0.02f;
    scene.environment.color = {0.3f, 0.4f, 0.6f};
    scene.render.background = pbr::BackgroundKind::Color;
    scene.render.backgroundColor = {0.05f, 0.1f, 0.15f, 1.0f};
    pbr::LightDesc spot;
    spot.type = pbr::LightType::Spot;
    spot.position = {2.0f, 3.0f, 4.0f};
    spot.direction = -spot.position;
    spot.outerConeDeg = 20.0f;
    spot.innerConeDeg = 10.0f;
    scene.lights = {spot};
    return scene;
}

TEST(Determinism, SameSceneTwiceIsBitIdentical) {
    const pbr::Image first = render(sceneA());
    const pbr::Image second = render(sceneA());
    ASSERT_GT(coveredPixels(first), 100);
    EXPECT_TRUE(bitIdentical(first, second));
}

TEST(Determinism, SwitchingScenesMatchesFreshRenderers) {
    // A, B, A on the shared renderer: sizes 64×64 → 80×48 → 64×64, MSAA 4 → 1 → 4,
    // environment studio → uniform → studio; then C (B's settings at 40×72).
    pbr::Renderer& shared = sharedRenderer();
    const pbr::Image a1 = render(sceneA(), shared);
    const pbr::Image b1 = render(sceneB(), shared);
    const pbr::Image a2 = render(sceneA(), shared);
    EXPECT_TRUE(bitIdentical(a1, a2)) << "A after B differs from A before B";
    EXPECT_EQ(b1.width, 80);
    EXPECT_EQ(b1.height, 48);

    // Same MSAA, different size (frame targets must be rebuilt for the size alone): C right after
    // B, and C again after A (which forced new targets through its MSAA count).
    pbr::Scene sceneC = sceneB();
    sceneC.render.width = 40;
    sceneC.render.height = 72;
    const pbr::Image c1 = render(sceneC, shared);
    render(sceneA(), shared);
    const pbr::Image c2 = render(sceneC, shared);
    EXPECT_EQ(c1.width, 40);
    EXPECT_TRUE(bitIdentical(c1, c2)) << "C right after B (same MSAA, other size) differs from C after A";
    EXPECT_GT(coveredPixels(c1, 0.5f), 200);

    {
        pbr::Renderer fresh(pbr::GpuOptions{.validate = true});
        EXPECT_TRUE(bitIdentical(render(sceneB(), fresh), b1)) << "B after A differs from B on a fresh renderer";
    }
    {
        pbr::Renderer fresh(pbr::GpuOptions{.validate = true});
        EXPECT_TRUE(bitIdentical(render(sceneA(), fresh), a1)) << "A differs from A on a fresh renderer";
    }
}

// Changing only the environment (same kind, different colour) must not reuse the old one.
TEST(Determinism, EnvironmentChangeIsNotStale) {
    pbr::Scene scene = sceneB();
    const pbr::Image blue = render(scene);
    scene.environment.color = {0.6f, 0.3f, 0.1f};
    const pbr::Image orange = render(scene);
    EXPECT_FALSE(bitIdentical(blue, orange));
    const glm::vec4 b = centrePixel(blue), o = centrePixel(orange);
    EXPECT_GT(b.b - b.r, o.b - o.r) << "the second render still shows the first environment";
    scene.environment.color = {0.3f, 0.4f, 0.6f};
    EXPECT_TRUE(bitIdentical(render(scene), blue));
}

}  // namespace
