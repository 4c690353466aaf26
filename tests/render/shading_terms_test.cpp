// The terms pbrender adds to the thesis's pipeline (docs/shading.md, "Beyond the thesis"), each
// through its debug view, against values computed here: specular anti-aliasing from the sphere's
// screen-space curvature, the multiple-scattering compensation from an independently integrated
// directional albedo (tests/reference/reference_brdf.h), specular occlusion from Lagarde's formula.
// Each switch off must give the thesis's value exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "image/image_io.h"
#include "reference/reference_brdf.h"
#include "render_test_util.h"

namespace {

using namespace pbr::test;
using pbr::DebugView;

pbr::Scene sphereView(DebugView view, float roughness) {
    pbr::Scene scene = darkSphereScene();
    pbr::MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = roughness;
    scene.render.view = view;
    scene.render.multipleScattering = true;  // each test turns off what it does not look at
    scene.render.specularAntiAliasing = true;
    scene.render.specularOcclusion = true;
    return scene;
}

// n·v of the sphere at pixel (x, y), if the pixel's centre ray hits it.
std::optional<double> sphereNoV(const pbr::Scene& scene, const pbr::Image& image, int x, int y) {
    const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);
    const std::optional<glm::vec3> hit = sphereHit(cam, x, y, image.width, image.height);
    if (!hit) return std::nullopt;
    return glm::dot(glm::normalize(*hit), glm::normalize(cam.position - *hit));
}

TEST(SpecularAntiAliasing, WidensRoughnessByTheNormalsScreenSpaceVariance) {
    constexpr float kAaRoughness = 0.1f;
    pbr::Scene scene = sphereView(DebugView::AaRoughness, kAaRoughness);
    const pbr::Image on = render(scene);
    scene.render.specularAntiAliasing = false;
    const pbr::Image off = render(scene);

    // Off: the material's roughness, everywhere.
    for (int y = 0; y < off.height; ++y)
        for (int x = 0; x < off.width; ++x)
            if (pixel(off, x, y).a > 0.0f) {
                ASSERT_NEAR(pixel(off, x, y).r, kAaRoughness, 1e-6f) << x << "," << y;
            }

    // On, at the sphere's apex: the unit sphere's normal turns by one pixel's width in world
    // units per pixel, w = 2·d·tan(fov/2)/H at distance d = 3, so σ² = ¼(|∂n/∂x|² + |∂n/∂y|²) =
    // w²/2 and α² grows by 2σ² (Tokuyoshi & Kaplanyan 2019).
    const double w = 2.0 * 3.0 * std::tan(glm::radians(double(scene.camera.fovDeg)) / 2.0) / on.height;
    const double alpha2 = std::pow(kAaRoughness, 4.0) + w * w;
    const double want = std::pow(alpha2, 0.25);
    const float got = centrePixel(on).r;
    std::printf("[specular AA] apex roughness %.4f, expected %.4f (material %.2f)\n", got, want, kAaRoughness);
    EXPECT_NEAR(got, want, 0.1 * (want - kAaRoughness));
    // Towards the silhouette the normal turns faster per pixel: wider still.
    float rim = 0.0f;
    for (int x = 0; x < on.width / 2; ++x)
        if (pixel(on, x, on.height / 2).a > 0.0f) { rim = pixel(on, x + 1, on.height / 2).r; break; }
    EXPECT_GT(rim, got + 0.05f);
}

TEST(MultipleScattering, CompensationIsOneOverTheIntegratedAlbedoOfAWhiteMetal) {
    for (float roughness : {0.3f, 0.6f, 0.9f}) {
        pbr::Scene scene = sphereView(DebugView::EnergyCompensation, roughness);
        scene.render.ibl = pbr::IblMode::SplitSum;  // the BRDF-table compensation (importance uses its samples)
        scene.render.specularAntiAliasing = false;
        const pbr::Image image = render(scene);
        int checked = 0;
        double worst = 0.0;
        for (int y = 0; y < image.height; y += 3)
            for (int x = 0; x < image.width; x += 3) {
                const std::optional<double> NoV = sphereNoV(scene, image, x, y);
                if (!NoV || *NoV < 0.1 || pixel(image, x, y).a < 1.0f) continue;
                // F0 = 1: 1 + (1/Ess − 1) − 1.
                const pbr::reference::SpecularAlbedo ab = pbr::reference::specularAlbedo(*NoV, roughness, 128);
                const double want = 1.0 / (ab.a + ab.b) - 1.0;
                const double error = std::abs(pixel(image, x, y).r - want);
                worst = std::max(worst, error);
                ++checked;
                if (error > 0.01 + 0.03 * want)
                    ADD_FAILURE() << "roughness " << roughness << " n·v " << *NoV << ": " << pixel(image, x, y).r
                                  << ", expected " << want;
            }
        std::printf("[multiple scattering] roughness %.1f: %d pixels, worst error %.4f\n", roughness, checked, worst);
        EXPECT_GT(checked, 100);
    }
    pbr::Scene off = sphereView(DebugView::EnergyCompensation, 0.9f);
    off.render.multipleScattering = false;
    EXPECT_EQ(maxRgb(render(off)), 0.0f) << "switched off, the compensation is exactly 1";
}

TEST(SpecularOcclusion, FollowsLagardeFromTheOcclusionTexture) {
    const std::filesystem::path ao = testDir() / "occlusion_0.4.exr";
    pbr::Image flat(4, 4);
    for (size_t i = 0; i < flat.pixels.size(); ++i) flat.pixels[i] = 0.4f;
    pbr::writeExr(ao, flat, {}, pbr::ExrOptions{.fullFloat = true});

    for (float roughness : {0.2f, 0.5f}) {
        pbr::Scene scene = sphereView(DebugView::SpecularOcclusion, roughness);
        material0(scene).occlusionTexture = ao;
        scene.render.specularAntiAliasing = false;
        const pbr::Image image = render(scene);
        scene.render.specularOcclusion = false;
        const pbr::Image thesis = render(scene);
        const double alpha = double(roughness) * roughness;
        int checked = 0;
        for (int y = 0; y < image.height; y += 4)
            for (int x = 0; x < image.width; x += 4) {
                const std::optional<double> NoV = sphereNoV(scene, image, x, y);
                if (!NoV || *NoV < 0.1 || pixel(image, x, y).a < 1.0f) continue;
                // Lagarde & de Rousiers 2014, eq. in "Moving Frostbite to PBR", §4.10.2.
                const double want = std::clamp(std::pow(*NoV + 0.4, std::exp2(-16.0 * alpha - 1.0)) - 1.0 + 0.4, 0.0, 1.0);
                EXPECT_NEAR(pixel(image, x, y).r, want, 2e-3) << "roughness " << roughness << " n·v " << *NoV;
                EXPECT_NEAR(pixel(thesis, x, y).r, 0.4f, 1e-5f) << "the thesis scales specular by the occlusion";
                ++checked;
            }
        EXPECT_GT(checked, 50);
    }
}

}  // namespace
