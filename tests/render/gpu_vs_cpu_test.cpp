// The GPU renders an analytic scene — a finely tessellated unit sphere under one point light, no
// environment, no ambient, no tone mapping — and every covered pixel is compared with the CPU
// evaluation of the same C++ BRDF (shaders/shared/brdf.h) at the exact ray-sphere hit.
//
// Tolerance: the GPU shades the tessellated sphere (128×64 segments), the CPU the exact one, so
// hit points and interpolated normals differ by the chord error (≈ 1 − cos(π/128) ≈ 3e-4 of the
// radius) — more at the silhouette, which is excluded (n·v < 0.25). Normal differences of ~1e-3
// rad matter most near the terminator, where n·l → 0 and relative error grows, so the bound is
// 1.5% relative plus 0.1% of the image's peak radiance per channel. No MSAA, so no edge blending.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "render_test_util.h"
#include "shared/brdf.h"

namespace {

pbr::Scene analyticScene(float roughness, float metallic) {
    pbr::Scene scene = pbr::test::pointLitSphereScene();
    pbr::MaterialOverride mat;
    mat.index = 0;
    mat.baseColorFactor = glm::vec4(0.9f, 0.5f, 0.2f, 1.0f);
    mat.roughnessFactor = roughness;
    mat.metallicFactor = metallic;
    scene.models[0].materials.push_back(mat);
    // The CPU reference is the single-scattering BRDF at the material's roughness.
    scene.render.multipleScattering = false;
    scene.render.specularAntiAliasing = false;
    return scene;
}

struct Case {
    float roughness, metallic;
};

class GpuVsCpu : public ::testing::TestWithParam<Case> {};

TEST_P(GpuVsCpu, EveryCoveredPixelMatchesTheCpuBrdf) {
    const Case c = GetParam();
    pbr::RenderStats stats;
    const pbr::LoadedScene loaded = pbr::loadScene(analyticScene(c.roughness, c.metallic), stats);
    const pbr::Image image = pbr::test::sharedRenderer().render(loaded, stats);
    const pbr::Scene& scene = loaded.scene;
    const pbr::CameraMatrices cam = pbr::computeCamera(loaded, float(image.width) / float(image.height));
    const glm::mat4 invViewProj = glm::inverse(cam.projection * cam.view);
    const pbr::LightDesc& light = scene.lights[0];
    const glm::vec3 base(0.9f, 0.5f, 0.2f);

    struct Expected {
        int x, y;
        glm::vec3 value;
    };
    std::vector<Expected> expectations;
    float peak = 0.0f;
    int covered = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const glm::vec2 ndc((x + 0.5f) / image.width * 2.0f - 1.0f, (y + 0.5f) / image.height * 2.0f - 1.0f);
            const glm::vec4 nearH = invViewProj * glm::vec4(ndc, 0.0f, 1.0f);
            const glm::vec4 farH = invViewProj * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 origin = glm::vec3(nearH) / nearH.w;
            const glm::vec3 dir = glm::normalize(glm::vec3(farH) / farH.w - origin);
            const float b = glm::dot(origin, dir), cc = glm::dot(origin, origin) - 1.0f;
            const float disc = b * b - cc;
            const float* px = image.at(x, y);
            if (disc <= 0.0f) {
                EXPECT_EQ(px[3], 0.0f) << "background pixel " << x << "," << y;
                continue;
            }
            ++covered;
            const glm::vec3 p = origin + dir * (-b - std::sqrt(disc));
            const glm::vec3 n = glm::normalize(p), v = -dir;
            if (glm::dot(n, v) < 0.25f) continue;  // silhouette band: tessellation dominates
            const glm::vec3 toLight = light.position - p;
            const float r = glm::length(toLight);
            const glm::vec3 l = toLight / r;
            const float atten = (light.r0 / std::max(r, 1e-4f)) * (light.r0 / std::max(r, 1e-4f));
            const glm::vec3 expected = pbr::shader::evalBrdf(n, l, v, base, c.metallic, c.roughness) * light.color *
                                       light.intensity * atten * std::max(glm::dot(n, l), 0.0f);
            expectations.push_back({x, y, expected});
            peak = std::max({peak, expected.r, expected.g, expected.b});
        }
    }
    for (const Expected& e : expectations) {
        const float* px = image.at(e.x, e.y);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(px[ch], e.value[ch], 0.015f * e.value[ch] + 1e-3f * peak)
                << "pixel " << e.x << "," << e.y << " channel " << ch;
        EXPECT_FLOAT_EQ(px[3], 1.0f);
    }
    EXPECT_GT(peak, 0.05f);
    EXPECT_GT(covered, 1500);
    EXPECT_GT(int(expectations.size()), covered / 2);
}

INSTANTIATE_TEST_SUITE_P(Materials, GpuVsCpu,
                         ::testing::Values(Case{0.5f, 0.0f}, Case{0.25f, 1.0f}, Case{0.9f, 0.5f}),
                         [](const auto& param) { return "case" + std::to_string(param.index); });

}  // namespace
