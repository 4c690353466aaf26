// The device applies the CPU bake of render.ambientOcclusion: the ambient-occlusion view equals
// the baked per-vertex values interpolated over each triangle, the final image is the image
// without it times that value (uniform light: occlusion scales IBL diffuse and specular alike),
// and a material with an occlusion texture is left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "assets/asset_root.h"
#include "occlusion/ambient_occlusion_bake.h"
#include "render_test_util.h"

namespace pbr {
namespace {

constexpr int kSize = 96;
constexpr float kPlaneScale = 3.0f;  // the builtin plane (32 × 32 cells over [-1, 1]²) × 3
constexpr int kCells = 32;

// The builtin plane with the unit sphere resting on it, under a uniform white sky, seen from above.
Scene sphereOnPlane(bool ambientOcclusion, DebugView view) {
    Scene scene;
    ModelDesc plane, sphere;
    plane.builtin = "plane";
    plane.transform.scale = glm::vec3(kPlaneScale);
    sphere.builtin = "sphere";
    sphere.transform.translation = {0.0f, 1.0f, 0.0f};
    scene.models = {plane, sphere};
    scene.environment.kind = EnvironmentKind::Uniform;
    scene.environment.color = glm::vec3(1.0f);
    scene.camera.mode = CameraMode::LookAt;
    scene.camera.position = {0.0f, 7.0f, 4.0f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.fovDeg = 45.0f;
    scene.render.width = scene.render.height = kSize;
    scene.render.msaa = 1;
    scene.render.ibl = IblMode::SplitSum;
    scene.render.background = BackgroundKind::Transparent;
    scene.render.ambientOcclusion = ambientOcclusion;
    scene.render.ambientOcclusionSamples = 64;
    scene.render.view = view;
    return scene;
}

// The baked value at world point p on the plane: its triangle's vertex values, interpolated.
float planeBakeAt(const BakedOcclusion& baked, glm::vec3 p) {
    const float u = (p.x / kPlaneScale + 1.0f) * 0.5f * kCells,
                w = (p.z / kPlaneScale + 1.0f) * 0.5f * kCells;
    const int i = std::clamp(int(std::floor(u)), 0, kCells - 1),
              j = std::clamp(int(std::floor(w)), 0, kCells - 1);
    const float fx = u - float(i), fz = w - float(j);
    const int64_t first = baked.firstOf(0, 0, 0);
    auto at = [&](int ci, int cj) { return baked.values[size_t(first + cj * (kCells + 1) + ci)]; };
    const float a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
    // Triangles (a, c, d) where fz ≥ fx and (a, d, b) elsewhere (src/assets/builtin_models.cpp).
    return fz >= fx ? a + fz * (c - a) + fx * (d - c) : a + fx * (b - a) + fz * (d - b);
}

TEST(BakedOcclusionRender, TheViewEqualsTheCpuBakeInterpolatedOverThePlane) {
    const Scene scene = sphereOnPlane(true, DebugView::AmbientOcclusion);
    RenderStats stats;
    const LoadedScene loaded = loadScene(scene, stats);
    const BakedOcclusion baked = bakeAmbientOcclusion(loaded, scene.render.ambientOcclusionSamples,
                                                      scene.render.ambientOcclusionDistance);
    ASSERT_GE(baked.firstOf(0, 0, 0), 0);
    const Image image = test::sharedRenderer().render(loaded, stats);
    const CameraMatrices cam = test::cameraOf(scene, kSize, kSize);
    int judged = 0, darkened = 0;
    float worst = 0.0f;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const test::Ray ray = test::pixelRay(cam, x, y, kSize, kSize);
            if (ray.dir.y >= 0.0f) continue;
            const glm::vec3 hit = ray.origin + ray.dir * (-ray.origin.y / ray.dir.y);
            if (std::abs(hit.x) > 0.98f * kPlaneScale || std::abs(hit.z) > 0.98f * kPlaneScale)
                continue;
            // Not on or near the sphere's silhouette (its tessellation is not the exact sphere).
            const glm::vec3 o = ray.origin - glm::vec3(0.0f, 1.0f, 0.0f);
            const float b = glm::dot(o, ray.dir), c = glm::dot(o, o) - 1.1f * 1.1f;
            if (b * b - c > 0.0f) continue;
            const float expected = planeBakeAt(baked, hit);
            const float got = test::pixel(image, x, y).r;
            worst = std::max(worst, std::abs(got - expected));
            ++judged;
            if (expected < 0.8f) ++darkened;
        }
    EXPECT_GT(judged, kSize * kSize / 4);
    EXPECT_GT(darkened, 50) << "the sphere should occlude the plane around its contact";
    EXPECT_LT(worst, 2e-3f);
}

TEST(BakedOcclusionRender, UnderAUniformSkyTheFinalImageIsScaledByTheBakedValue) {
    const Image off = test::render(sphereOnPlane(false, DebugView::Final));
    const Image on = test::render(sphereOnPlane(true, DebugView::Final));
    const Image ao = test::render(sphereOnPlane(true, DebugView::AmbientOcclusion));
    int judged = 0;
    double worst = 0.0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec4 a = test::pixel(off, x, y), b = test::pixel(on, x, y),
                            v = test::pixel(ao, x, y);
            if (a.a < 1.0f) continue;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, double(std::abs(b[c] - a[c] * v.r)));
            ++judged;
        }
    EXPECT_GT(judged, kSize * kSize / 3);
    EXPECT_LT(worst, 2e-5);
    EXPECT_FALSE(test::bitIdentical(off, on));
}

TEST(BakedOcclusionRender, OffRendersTheSameAsBeforeAndTheViewIsOne) {
    const Image view = test::render(sphereOnPlane(false, DebugView::AmbientOcclusion));
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec4 p = test::pixel(view, x, y);
            if (p.a > 0.0f) {
                ASSERT_NEAR(p.r, p.a, 1e-6f) << x << "," << y;  // premultiplied: 1 × coverage
            }
        }
}

TEST(BakedOcclusionRender, AMaterialWithAnOcclusionTextureKeepsItsTexture) {
    REQUIRE_ASSETS();
    Scene scene;
    ModelDesc helmet;
    helmet.path = test::assetRoot() / "models/DamagedHelmet/glTF/DamagedHelmet.gltf";
    scene.models = {helmet};
    scene.render.width = scene.render.height = 64;
    const Image off = test::render(scene);
    scene.render.ambientOcclusion = true;
    EXPECT_TRUE(test::bitIdentical(off, test::render(scene)));
}

}  // namespace
}  // namespace pbr
