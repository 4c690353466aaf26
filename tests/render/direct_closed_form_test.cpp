// Punctual lighting of a plane against the BRDF worked out in the test (tests/reference/
// reference_brdf.h, from docs/shading.md; not the shader's brdf.h), at every covered pixel of an
// oblique view — off-axis, so n, v, l and h all differ and v·h ranges down to ~0.3, where Fresnel,
// the Smith k of punctual lights ((r + 1)²/8, not the IBL's α/2) and the diffuse weighting each
// change the result by several per cent. Also the ambient term's closed form.
//
// Scene: a 20 × 20 quad in z = 0 facing +Z, the camera low over it at (0, −4, 1.2) looking at the
// origin, a point light low on the far side at (0, 3, 0.8) with the thesis's attenuation
// (r0 / r)², no IBL, no ambient, black environment, MSAA 1. Every pixel centre's ray hits the
// plane at a point p computed here; E = intensity·(r0/|light − p|)².
// Tolerance 0.75% + 1e-5 absolute: lavapipe evaluates exp2, pow and sqrt with LLVM's fast
// approximations (the C++ brdf.h agrees with the reference to 1e-6 at the same points; the GPU is
// off by up to 0.56%, measured), plus < 0.1% for a pixel centre's position error on the steep
// highlight. Dropping Fresnel, using the IBL k, or the thesis's (1 − F(v·h)) diffuse weight each
// move pixels by several per cent.
#include <gtest/gtest.h>

#include <cstdio>

#include "reference/reference_brdf.h"
#include "render_test_util.h"

namespace {

using namespace pbr::test;

struct MaterialCase {
    const char* name;
    glm::vec3 baseColor;
    float metallic, roughness;
};

// A 20 × 20 plane in z = 0 facing +Z as a 40 × 40 grid of quads: small triangles keep the
// rasteriser's perspective-correct interpolation of positions exact to ~1e-6 (two huge triangles
// seen from this low camera interpolate with errors of ~1e-3, 0.5% near the light).
std::filesystem::path writeGridPlane(const std::filesystem::path& dir) {
    constexpr int kCells = 40;
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices;
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i)
            positions.emplace_back(-10.0f + 20.0f * i / kCells, -10.0f + 20.0f * j / kCells, 0.0f);
    for (int j = 0; j < kCells; ++j)
        for (int i = 0; i < kCells; ++i) {
            const uint32_t a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 1, d = c + 1;
            indices.insert(indices.end(), {a, b, d, a, d, c});  // counter-clockwise seen from +Z
        }
    GltfBuilder builder;
    const int pos = builder.floats(positions);
    const int nrm = builder.floats(std::vector<glm::vec3>(positions.size(), glm::vec3(0, 0, 1)));
    const int idx = builder.scalars(indices, kUInt);
    return builder.write(dir, "grid_plane.gltf",
                         singlePrimitive("\"attributes\":{\"POSITION\":" + std::to_string(pos) + ",\"NORMAL\":" +
                                             std::to_string(nrm) + "},\"indices\":" + std::to_string(idx) +
                                             ",\"material\":0",
                                         "\"materials\":[{\"name\":\"plane\"}]"));
}

pbr::Scene planeScene(const MaterialCase& m) {
    pbr::Scene scene = darkSphereScene(96);
    scene.models = {gltfModel(writeGridPlane(testDir()))};
    pbr::MaterialOverride& o = material0(scene);
    o.baseColorFactor = glm::vec4(m.baseColor, 1.0f);
    o.metallicFactor = m.metallic;
    o.roughnessFactor = m.roughness;
    scene.camera.position = {0.0f, -4.0f, 1.2f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, 1.0f};
    scene.camera.fovDeg = 50.0f;
    scene.lights = {pointLight({0.0f, 3.0f, 0.8f}, 2.0f, 1.5f)};
    return scene;
}

class DirectClosedForm : public ::testing::TestWithParam<MaterialCase> {};

TEST_P(DirectClosedForm, PlaneUnderAPointLightMatchesTheBrdfAtEveryPixel) {
    const MaterialCase m = GetParam();
    const pbr::Scene scene = planeScene(m);
    const pbr::Image image = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, image.width, image.height);
    const glm::dvec3 light(scene.lights[0].position);
    const double intensity = scene.lights[0].intensity, r0 = scene.lights[0].r0;
    int checked = 0, bad = 0;
    double worst = 0.0, minVoH = 1.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Ray ray = pixelRay(cam, x, y, image.width, image.height);
            if (ray.dir.z >= -1e-3f) continue;
            const glm::dvec3 o(ray.origin), d(ray.dir);
            const glm::dvec3 p = o - d * (o.z / d.z);
            if (std::abs(p.x) > 9.5 || std::abs(p.y) > 9.5) continue;
            const glm::dvec3 n(0, 0, 1), v = glm::normalize(o - p), l = glm::normalize(light - p);
            const double NoL = glm::dot(n, l), NoV = glm::dot(n, v);
            if (NoL < 0.05 || NoV < 0.05) continue;
            const double r = glm::length(light - p), irradiance = intensity * (r0 / r) * (r0 / r);
            const glm::dvec3 f = pbr::reference::diffuseBrdf(glm::dvec3(m.baseColor), m.metallic, NoL, NoV) +
                                 pbr::reference::specularBrdf(n, l, v, glm::dvec3(m.baseColor), m.metallic, m.roughness);
            const glm::dvec3 expected = f * irradiance * NoL;
            const glm::vec4 got = pixel(image, x, y);
            minVoH = std::min(minVoH, glm::dot(v, glm::normalize(l + v)));
            ++checked;
            for (int c = 0; c < 3; ++c) {
                const double error = std::abs(got[c] - expected[c]);
                worst = std::max(worst, error / std::max(expected[c], 1e-6));
                if (!(error <= 0.0075 * expected[c] + 1e-5) && ++bad <= 5)
                    ADD_FAILURE() << m.name << " pixel " << x << "," << y << " channel " << c << ": " << got[c]
                                  << ", expected " << expected[c] << " (n·l " << NoL << ", n·v " << NoV << ")";
            }
        }
    std::printf("[direct closed form] %s: %d pixels, min v·h %.3f, worst relative error %.5f\n", m.name, checked, minVoH,
                worst);
    EXPECT_GT(checked, 4000);
    EXPECT_LT(minVoH, 0.45) << "the view must reach low v·h, where Fresnel matters";
}

INSTANTIATE_TEST_SUITE_P(Materials, DirectClosedForm,
                         ::testing::Values(MaterialCase{"WhiteDielectricR50", {1.0f, 1.0f, 1.0f}, 0.0f, 0.5f},
                                           MaterialCase{"CopperMetalR30", {0.95f, 0.64f, 0.54f}, 1.0f, 0.3f},
                                           MaterialCase{"GreenDielectricR80", {0.2f, 0.7f, 0.3f}, 0.0f, 0.8f},
                                           MaterialCase{"HalfMetalR15", {0.8f, 0.8f, 0.2f}, 0.5f, 0.15f}),
                         [](const auto& p) { return std::string(p.param.name); });

// The ambient term alone: ambient × base colour × occlusion (no occlusion texture: 1), exactly.
TEST(AmbientClosedForm, IsAmbientTimesBaseColour) {
    pbr::Scene scene = darkSphereScene();
    scene.render.ambient = 0.25f;
    material0(scene).baseColorFactor = glm::vec4(0.8f, 0.4f, 0.2f, 1.0f);
    const glm::vec4 c = centrePixel(render(scene));
    EXPECT_NEAR(c.r, 0.25f * 0.8f, 1e-6f);
    EXPECT_NEAR(c.g, 0.25f * 0.4f, 1e-6f);
    EXPECT_NEAR(c.b, 0.25f * 0.2f, 1e-6f);
}

}  // namespace
