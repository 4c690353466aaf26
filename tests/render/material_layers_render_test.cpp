// The KHR_materials_* layers on the device, against closed forms and the CPU:
// - white furnaces (uniform environment of radiance 1, split-sum, multiple scattering on): a white
//   metal reflects exactly 1 there, and a full clearcoat and a white sheen over it must keep it at
//   1, because each layer reflects its albedo E and hands on 1 − E (docs/shading.md, Material
//   layers);
// - a black base with specular 0 under a white sheen shows the sheen albedo alone: the device's
//   table against the test oracle's integration (tests/reference/reference_brdf.h);
// - an unlit material is its base colour whatever the light;
// - the coat, sheen, IOR and specular colour lit by a point light, pixel by pixel against the CPU
//   evaluation of shaders/shared/material_layers.h at the exact sphere hit;
// - an iridescent film (shaders/shared/iridescence.h) lit by a point light and by both IBL modes.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "reference/reference_brdf.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "shared/iridescence.h"
#include "shared/material_layers.h"

namespace {

using namespace pbr;
using namespace pbr::test;

// The unit sphere in a white furnace, split-sum IBL with multiple scattering (exact for white metal).
Scene furnaceScene() {
    Scene scene = darkSphereScene(65);
    scene.environment.color = glm::vec3(1.0f);
    scene.render.ibl = IblMode::SplitSum;
    scene.render.multipleScattering = true;
    scene.render.ambient.reset();
    return scene;
}

struct PixelRange {
    float lo = 1e9f, hi = -1e9f;
    int count = 0;
};

// Min and max of channel 0 over covered pixels whose exact sphere hit has n·v ≥ minNoV.
template <class F>
PixelRange overSphere(const Scene& scene, const Image& image, float minNoV, F perPixel) {
    RenderStats stats;
    const LoadedScene loaded = loadScene(scene, stats);
    const CameraMatrices cam = computeCamera(loaded, float(image.width) / float(image.height));
    PixelRange range;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto hit = sphereHit(cam, x, y, image.width, image.height);
            if (!hit) continue;
            const glm::vec3 n = glm::normalize(*hit), v = glm::normalize(cam.position - *hit);
            if (glm::dot(n, v) < minNoV) continue;
            const float value = perPixel(pixel(image, x, y), n, v);
            range.lo = std::min(range.lo, value);
            range.hi = std::max(range.hi, value);
            ++range.count;
        }
    return range;
}

// Every (device pixel, CPU value) pair within the tolerance of tests/render/gpu_vs_cpu_test.cpp
// (tessellation: 1.5% + 0.1% of the peak) plus the device table's bilinear albedos (1% of the
// layers' share, 0.1% of the peak); the first five misses are reported.
void expectPixelsMatchCpu(const std::vector<std::pair<glm::vec4, glm::vec3>>& checks, float peak) {
    int failures = 0;
    for (const auto& [got, expected] : checks)
        for (int c = 0; c < 3; ++c)
            if (std::abs(got[c] - expected[c]) > 0.025f * expected[c] + 2e-3f * peak && ++failures <= 5)
                ADD_FAILURE() << "channel " << c << ": " << got[c] << " vs CPU " << expected[c];
    EXPECT_EQ(failures, 0);
}

TEST(MaterialLayersFurnace, CoatAndSheenOverWhiteMetalReflectExactlyOne) {
    for (const auto& [coat, sheen] : {std::pair{1.0f, 0.0f}, std::pair{0.0f, 1.0f}, std::pair{1.0f, 1.0f}}) {
        Scene scene = furnaceScene();
        MaterialOverride& m = material0(scene);
        m.baseColorFactor = glm::vec4(1.0f);
        m.metallicFactor = 1.0f;
        m.roughnessFactor = 0.5f;
        m.clearcoatFactor = coat;
        m.clearcoatRoughnessFactor = 0.2f;
        m.sheenColorFactor = glm::vec3(sheen);
        m.sheenRoughnessFactor = 0.5f;
        const Image image = render(scene);
        const PixelRange r = overSphere(scene, image, 0.2f, [](glm::vec4 p, glm::vec3, glm::vec3) { return p.r; });
        // Both terms read the same table entries, so the sum is 1 up to float rounding and the
        // prefiltered cube's 16-bit texels of a uniform 1.
        EXPECT_GT(r.count, 1000);
        EXPECT_NEAR(r.lo, 1.0f, 2e-3f) << "clearcoat " << coat << " sheen " << sheen;
        EXPECT_NEAR(r.hi, 1.0f, 2e-3f) << "clearcoat " << coat << " sheen " << sheen;
    }
}

TEST(MaterialLayersFurnace, SheenAloneShowsTheDeviceTableOfItsAlbedo) {
    Scene scene = furnaceScene();
    MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallicFactor = 0.0f;
    m.specularFactor = 0.0f;  // the base reflects nothing: what is left is sheen·E_sheen(n·v)·1
    m.sheenColorFactor = glm::vec3(1.0f);
    m.sheenRoughnessFactor = 0.6f;
    const Image image = render(scene);
    const reference::NoVTable albedo([](double NoV) { return reference::sheenAlbedo(NoV, 0.6); });
    float peak = 0.0f;
    const PixelRange error = overSphere(scene, image, 0.2f, [&](glm::vec4 p, glm::vec3 n, glm::vec3 v) {
        peak = std::max(peak, p.r);
        return p.r - float(albedo(glm::dot(n, v)));
    });
    // The table is 128 texels in n·v and roughness with a 64 × 16 grid per texel; the sphere's
    // interpolated normals differ from the exact ones by ~1e-3.
    EXPECT_GT(peak, 0.1f);
    EXPECT_GT(error.lo, -0.01f);
    EXPECT_LT(error.hi, 0.01f);
}

TEST(MaterialLayersUnlit, EveryPixelIsTheBaseColourWhateverTheLight) {
    Scene scene = darkSphereScene(65);
    scene.environment.color = glm::vec3(0.7f);  // a lit material would add 0.7·albedo from IBL alone
    scene.render.ibl = IblMode::SplitSum;
    scene.render.ambient = 0.3f;
    scene.lights.push_back(pointLight({2.0f, 3.0f, 4.0f}, 5.0f));
    MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(0.2f, 0.5f, 0.8f, 1.0f);
    m.emissiveFactor = glm::vec3(1.0f);
    m.unlit = true;
    const Image image = render(scene);
    int covered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4 p = pixel(image, x, y);
            if (p.a == 0.0f) continue;
            ++covered;
            ASSERT_FLOAT_EQ(p.r, 0.2f) << x << "," << y;
            ASSERT_FLOAT_EQ(p.g, 0.5f) << x << "," << y;
            ASSERT_FLOAT_EQ(p.b, 0.8f) << x << "," << y;
        }
    EXPECT_GT(covered, 1000);
}

// A point light on a sphere of every layer at once; expected values from material_layers.h on the
// CPU, with the layer albedos from the test oracle (coat: 0.04·A + B; sheen: its integration).
TEST(MaterialLayersGpuVsCpu, CoatSheenIorAndSpecularColourMatchTheCpuLayers) {
    Scene scene = darkSphereScene(81);
    LightDesc light = pointLight({2.0f, 3.0f, 4.0f}, 2.0f, 5.0f);
    scene.lights.push_back(light);
    MaterialOverride& m = material0(scene);
    // A dark base and a moderate roughness, so that the specular lobe (IOR, weight, colour) carries
    // as much of each pixel as the diffuse, the coat and the sheen.
    const glm::vec3 base(0.3f, 0.15f, 0.05f), sheenColor(0.3f, 0.5f, 0.8f), specularColor(1.0f, 0.6f, 0.3f);
    m.baseColorFactor = glm::vec4(base, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.35f;
    m.ior = 1.8f;
    m.specularFactor = 0.7f;
    m.specularColorFactor = specularColor;
    m.clearcoatFactor = 0.8f;
    m.clearcoatRoughnessFactor = 0.3f;
    m.sheenColorFactor = sheenColor;
    m.sheenRoughnessFactor = 0.5f;
    const Image image = render(scene);
    const reference::NoVTable coatAlbedo([](double NoV) {
        const reference::SpecularAlbedo ab = reference::specularAlbedo(NoV, 0.3, 128);
        return 0.04 * ab.a + ab.b;
    });
    const reference::NoVTable sheenAlbedo([](double NoV) { return reference::sheenAlbedo(NoV, 0.5); });

    float peak = 0.0f;
    std::vector<std::pair<glm::vec4, glm::vec3>> checks;
    overSphere(scene, image, 0.25f, [&](glm::vec4 p, glm::vec3 n, glm::vec3 v) {
        using namespace pbr::shader;
        const glm::vec3 hit = n;  // the unit sphere at the origin
        const glm::vec3 toLight = light.position - hit;
        const float r = glm::length(toLight);
        const glm::vec3 l = toLight / r;
        const float attenuation = (light.r0 / r) * (light.r0 / r) * light.intensity;
        LayeredSurface s{};
        s.baseColor = base;
        s.metallic = 0.0f;
        s.roughness = 0.35f;
        s.specularWeight = 0.7f;
        s.f0 = layeredF0(base, 0.0f, dielectricF0(1.8f, specularColor), 0.7f);
        s.f90 = layeredF90(0.0f, 0.7f);
        s.specularCompensation = glm::vec3(1.0f);
        s.n = n;
        s.sheenColor = sheenColor;
        s.sheenRoughness = 0.5f;
        s.sheenAlbedoV = float(sheenAlbedo(glm::dot(n, v)));
        s.clearcoat = 0.8f;
        s.clearcoatRoughness = 0.3f;
        s.clearcoatNormal = n;
        s.clearcoatAlbedoV = float(coatAlbedo(glm::dot(n, v)));
        s.clearcoatCompensation = 1.0f;  // darkSphereScene has no multiple scattering
        const LayerReflectance out = layeredReflectance(s, l, v, float(sheenAlbedo(std::max(glm::dot(n, l), 0.0f))));
        const glm::vec3 expected = (out.diffuse + out.specular + out.sheen + out.coat) * attenuation;
        checks.emplace_back(p, expected);
        peak = std::max({peak, expected.r, expected.g, expected.b});
        return 0.0f;
    });
    ASSERT_GT(checks.size(), 1500u);
    EXPECT_GT(peak, 0.05f);
    expectPixelsMatchCpu(checks, peak);
}

// The core material at a sphere point n as CPU layers (IOR 1.5, specular 1, no coat or sheen, no
// multiple scattering); a test adds its layer.
shader::LayeredSurface coreLayersAt(glm::vec3 base, float metallic, float roughness, glm::vec3 n) {
    using namespace pbr::shader;
    LayeredSurface s{};
    s.baseColor = base;
    s.metallic = metallic;
    s.roughness = roughness;
    s.specularWeight = 1.0f;
    s.f0 = layeredF0(base, metallic, dielectricF0(1.5f, glm::vec3(1.0f)), 1.0f);
    s.f90 = layeredF90(metallic, 1.0f);
    s.specularCompensation = glm::vec3(1.0f);
    s.n = n;
    s.clearcoatNormal = n;
    s.clearcoatCompensation = 1.0f;
    return s;
}

// The sphere of `scene` lit by `light`, pixel by pixel against the CPU layers `layersAt(n, v)`
// gives (their diffuse + specular); `layersAt` returns nullopt for a pixel to skip.
template <class LayersAt>
void expectPointLitSphereMatchesCpu(const Scene& scene, const LightDesc& light, LayersAt layersAt,
                                    float minPeak) {
    const Image image = render(scene);
    float peak = 0.0f;
    std::vector<std::pair<glm::vec4, glm::vec3>> checks;
    overSphere(scene, image, 0.25f, [&](glm::vec4 p, glm::vec3 n, glm::vec3 v) {
        const std::optional<shader::LayeredSurface> s = layersAt(n, v);
        if (!s) return 0.0f;
        const glm::vec3 toLight = light.position - n;  // the unit sphere at the origin
        const float r = glm::length(toLight);
        const shader::LayerReflectance out = shader::layeredReflectance(*s, toLight / r, v, 0.0f);
        const glm::vec3 expected =
            (out.diffuse + out.specular) * (light.r0 / r) * (light.r0 / r) * light.intensity;
        checks.emplace_back(p, expected);
        peak = std::max({peak, expected.r, expected.g, expected.b});
        return 0.0f;
    });
    ASSERT_GT(checks.size(), 1500u);
    EXPECT_GT(peak, minPeak);
    expectPixelsMatchCpu(checks, peak);
}

// KHR_materials_anisotropy on the builtin sphere, whose tangents run along its azimuth
// (t = (cos φ, 0, −sin φ) at normal (sin θ sin φ, cos θ, sin θ cos φ)): a point light's highlight
// against the CPU layers with the same direction. Near the poles the azimuth degenerates; skipped.
TEST(MaterialLayersGpuVsCpu, AnisotropicHighlightMatchesTheCpuLayers) {
    Scene scene = darkSphereScene(81);
    const LightDesc light = pointLight({2.0f, 3.0f, 4.0f}, 2.0f, 5.0f);
    scene.lights.push_back(light);
    MaterialOverride& m = material0(scene);
    const glm::vec3 base(0.95f, 0.64f, 0.54f);
    m.baseColorFactor = glm::vec4(base, 1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.3f;
    m.anisotropyStrength = 0.8f;
    expectPointLitSphereMatchesCpu(
        scene, light,
        [&](glm::vec3 n, glm::vec3) -> std::optional<shader::LayeredSurface> {
            if (std::abs(n.y) > 0.9f) return std::nullopt;
            shader::LayeredSurface s = coreLayersAt(base, 1.0f, 0.3f, n);
            s.anisotropy = 0.8f;
            s.anisotropicT = glm::normalize(glm::vec3(n.z, 0.0f, -n.x));
            s.anisotropicB = glm::cross(n, s.anisotropicT);
            return s;
        },
        0.3f);
}

// KHR_materials_iridescence in a white furnace, multiple scattering off, over a black dielectric:
// what is left is the film's specular alone, F_film(n·v)·Ess(n·v), in both IBL modes. Split-sum:
// Ess = A + B from the test oracle's integration. Importance sampling estimates Ess with its own
// samples (3% above A + B at roughness 0.4, 256 samples), so there Ess is the same render of a
// white metal (F = 1): the film must multiply that pixel by F_film.
TEST(MaterialLayersFurnace, IridescentFilmReflectsItsFresnelInBothIblModes) {
    const reference::NoVTable ess([](double NoV) {
        const reference::SpecularAlbedo ab = reference::specularAlbedo(NoV, 0.4, 128);
        return ab.a + ab.b;
    });
    for (IblMode mode : {IblMode::SplitSum, IblMode::Importance}) {
        Scene scene = furnaceScene();
        scene.render.ibl = mode;
        scene.render.iblSamples = 256;
        scene.render.multipleScattering = false;
        MaterialOverride& m = material0(scene);
        m.baseColorFactor = glm::vec4(1.0f);
        m.metallicFactor = 1.0f;
        m.roughnessFactor = 0.4f;
        std::vector<float> whiteMetal;  // Ess per covered pixel, in overSphere's order
        overSphere(scene, render(scene), 0.25f, [&](glm::vec4 p, glm::vec3, glm::vec3) {
            whiteMetal.push_back(p.r);
            return 0.0f;
        });
        m.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        m.metallicFactor = 0.0f;
        m.iridescenceFactor = 1.0f;
        m.iridescenceIor = 1.8f;
        m.iridescenceThickness = glm::vec2(380.0f, 380.0f);
        const Image image = render(scene);
        std::vector<std::pair<glm::vec4, glm::vec3>> checks;
        float peak = 0.0f;
        overSphere(scene, image, 0.25f, [&](glm::vec4 p, glm::vec3 n, glm::vec3 v) {
            const float NoV = glm::dot(n, v);
            const glm::vec3 film =
                shader::iridescentFresnel(1.8f, NoV, 380.0f, glm::vec3(0.04f), glm::vec3(1.0f));
            const float lobe = mode == IblMode::SplitSum ? float(ess(NoV)) : whiteMetal[checks.size()];
            const glm::vec3 expected = film * lobe;
            checks.emplace_back(p, expected);
            peak = std::max({peak, expected.r, expected.g, expected.b});
            return 0.0f;
        });
        ASSERT_EQ(checks.size(), whiteMetal.size());
        ASSERT_GT(checks.size(), 1500u);
        EXPECT_GT(peak, 0.05f);
        SCOPED_TRACE(mode == IblMode::SplitSum ? "split-sum" : "importance");
        expectPixelsMatchCpu(checks, peak);
    }
}

// The film lit by a point light over a dark dielectric, against the CPU layers at the exact hit.
TEST(MaterialLayersGpuVsCpu, IridescentFilmMatchesTheCpuLayers) {
    Scene scene = darkSphereScene(81);
    const LightDesc light = pointLight({2.0f, 3.0f, 4.0f}, 2.0f, 5.0f);
    scene.lights.push_back(light);
    MaterialOverride& m = material0(scene);
    const glm::vec3 base(0.05f, 0.08f, 0.1f);
    m.baseColorFactor = glm::vec4(base, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.35f;
    m.iridescenceFactor = 0.9f;
    m.iridescenceIor = 1.8f;
    m.iridescenceThickness = glm::vec2(100.0f, 450.0f);  // the maximum without a thickness texture
    expectPointLitSphereMatchesCpu(
        scene, light,
        [&](glm::vec3 n, glm::vec3 v) -> std::optional<shader::LayeredSurface> {
            shader::LayeredSurface s = coreLayersAt(base, 0.0f, 0.35f, n);
            s.iridescence = 0.9f;
            s.iridescenceFresnel =
                shader::iridescentFresnel(1.8f, glm::dot(n, v), 450.0f, s.f0, s.f90);
            return s;
        },
        0.1f);
}

}  // namespace
