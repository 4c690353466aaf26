// KHR_materials_transmission and KHR_materials_volume on the device, against values that do not
// come from the transmission code: a white transmissive sphere in a uniform environment L before
// a background of another colour B shows exactly what its interface reflects, E·L (measured by
// rendering the same sphere with a black, opaque base), plus the rest, (1 − E), of B — times the
// Beer–Lambert transmittance of its volume. Light from behind is checked against the CPU
// evaluation of shaders/shared/transmission.h.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "render/render_test_util.h"
#include "shared/transmission.h"

namespace {

using namespace pbr;
using namespace pbr::test;

const glm::vec3 kEnvironment(0.2f, 0.4f, 0.8f);
const glm::vec3 kBackground(0.9f, 0.5f, 0.1f);

// The unit sphere in a uniform environment before a colour background, split-sum IBL, single
// scattering (so what the interface reflects is E·L exactly, with the table's E).
Scene backdropScene() {
    Scene scene = darkSphereScene(65);
    scene.environment.color = kEnvironment;
    scene.render.ibl = IblMode::SplitSum;
    scene.render.background = BackgroundKind::Color;
    scene.render.backgroundColor = glm::vec4(kBackground, 1.0f);
    return scene;
}

MaterialOverride& glass(Scene& scene, float roughness) {
    MaterialOverride& m = material0(scene);
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = roughness;
    m.transmissionFactor = 1.0f;
    return m;
}

// The largest deviation, over sphere pixels with n·v ≥ 0.2, of `image` from
// reflected + (1 − reflected / L) · transmittance · B, `reflected` being the same pixel of the
// black opaque sphere.
float worstDeviation(const Scene& scene, const Image& image, const Image& reflected, glm::vec3 transmittance,
                     int& count) {
    const CameraMatrices cam = cameraOf(scene, image.width, image.height);
    float worst = 0.0f;
    count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const auto hit = sphereHit(cam, x, y, image.width, image.height);
            if (!hit || glm::dot(glm::normalize(*hit), glm::normalize(cam.position - *hit)) < 0.2f) continue;
            const glm::vec3 e = glm::vec3(pixel(reflected, x, y)) / kEnvironment;
            const glm::vec3 expected = e * kEnvironment + (1.0f - e) * transmittance * kBackground;
            const glm::vec3 got(pixel(image, x, y));
            worst = std::max(worst, glm::length(got - expected) / glm::length(expected));
            ++count;
        }
    return worst;
}

Image reflectedPart(const Scene& scene, float roughness) {
    Scene black = scene;
    MaterialOverride& m = material0(black);
    m.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = roughness;
    m.transmissionFactor.reset();
    m.thicknessFactor.reset();
    return render(black);
}

TEST(TransmissionRender, ThinWalledSphereShowsTheBackgroundBehindWhatItReflects) {
    for (float roughness : {0.0f, 0.5f}) {
        Scene scene = backdropScene();
        glass(scene, roughness);
        const Image image = render(scene);
        int count = 0;
        // 16-bit backdrop and prefiltered texels, table interpolation: well under 1 %.
        EXPECT_LT(worstDeviation(scene, image, reflectedPart(scene, roughness), glm::vec3(1.0f), count), 4e-3f)
            << "roughness " << roughness;
        EXPECT_GT(count, 1000);
    }
}

TEST(TransmissionRender, VolumeAbsorbsByBeerLambertOverItsThickness) {
    Scene scene = backdropScene();
    MaterialOverride& m = glass(scene, 0.0f);
    m.thicknessFactor = 0.3f;
    m.attenuationColor = glm::vec3(0.2f, 0.5f, 0.9f);
    m.attenuationDistance = 0.6f;
    const Image image = render(scene);
    const glm::vec3 transmittance = glm::pow(glm::vec3(0.2f, 0.5f, 0.9f), glm::vec3(0.3f / 0.6f));
    int count = 0;
    EXPECT_LT(worstDeviation(scene, image, reflectedPart(scene, 0.0f), transmittance, count), 4e-3f);
    EXPECT_GT(count, 1000);
}

TEST(TransmissionRender, ThicknessScalesWithTheModel) {
    // Twice the size: twice the path, the square of the transmittance (seen at the centre).
    Scene scene = backdropScene();
    scene.camera.position = {0.0f, 0.0f, 8.0f};
    scene.models[0].transform.scale = glm::vec3(2.0f);
    MaterialOverride& m = glass(scene, 0.0f);
    m.thicknessFactor = 0.3f;
    m.attenuationColor = glm::vec3(0.2f, 0.5f, 0.9f);
    m.attenuationDistance = 0.6f;
    const glm::vec3 got(centrePixel(render(scene)));
    const glm::vec3 e = glm::vec3(centrePixel(reflectedPart(scene, 0.0f))) / kEnvironment;
    const glm::vec3 transmittance = glm::pow(glm::vec3(0.2f, 0.5f, 0.9f), glm::vec3(0.6f / 0.6f));
    const glm::vec3 expected = e * kEnvironment + (1.0f - e) * transmittance * kBackground;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 4e-3f * expected[c] + 1e-4f) << "channel " << c;
}

TEST(TransmissionRender, TransmissionViewIsWhatPassesThroughTheOpaqueSceneAsItLooks) {
    // The view shows (1 − E)·wall: the final image less what the interface reflects. The backdrop
    // is the opaque scene in the final view whatever view is rendered.
    Scene scene = backdropScene();
    glass(scene, 0.0f);
    // An unlit wall behind the sphere: its colour in the final view, 0 in the transmission view.
    ModelDesc wall;
    wall.builtin = "plane";
    wall.transform.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    wall.transform.translation = {0.0f, 0.0f, -2.0f};
    wall.transform.scale = glm::vec3(20.0f);
    scene.models.push_back(wall);
    MaterialOverride& paint = material0(scene, 1);
    paint.unlit = true;
    paint.baseColorFactor = glm::vec4(0.3f, 0.7f, 0.2f, 1.0f);
    const Image final = render(scene);
    const Image reflected = reflectedPart(scene, 0.0f);
    scene.render.view = DebugView::Transmission;
    const Image view = render(scene);
    const glm::ivec2 c(view.width / 2, view.height / 2);
    const glm::vec3 expected = glm::vec3(pixel(final, c.x, c.y)) - glm::vec3(pixel(reflected, c.x, c.y));
    const glm::vec3 got(pixel(view, c.x, c.y));
    EXPECT_GT(expected.g, 0.5f);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], expected[ch], 4e-3f * expected[ch] + 1e-4f) << "channel " << ch;
    // The wall itself (a corner) is its colour in the final image and transmits nothing.
    EXPECT_NEAR(pixel(final, 1, 1).g, 0.7f, 1e-5f);
    EXPECT_EQ(glm::vec3(pixel(view, 1, 1)), glm::vec3(0.0f));
}

TEST(TransmissionRender, FactorZeroIsTheMaterialWithoutTheExtension) {
    Scene plain = backdropScene();
    MaterialOverride& m = material0(plain);
    m.baseColorFactor = glm::vec4(0.8f, 0.6f, 0.4f, 1.0f);
    m.roughnessFactor = 0.3f;
    Scene zero = plain;
    material0(zero).transmissionFactor = 0.0f;
    material0(zero).thicknessFactor = 0.5f;
    EXPECT_TRUE(bitIdentical(render(plain), render(zero)));
}

TEST(TransmissionRender, LightFromBehindMatchesTheCpuLobe) {
    Scene scene = darkSphereScene(65);
    glass(scene, 0.5f);
    LightDesc light;
    light.type = LightType::Directional;
    light.direction = {0.0f, 0.0f, 1.0f};  // travels toward the camera: the sphere is lit from behind
    light.intensity = 3.0f;
    scene.lights.push_back(light);
    const glm::vec3 got(centrePixel(render(scene)));
    // The centre sees the vertex (0, 0, 1): n = v = +Z, the light arrives from −Z.
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    const glm::vec3 expected = 3.0f * shader::punctualTransmission(n, n, -n, 0.5f, 1.5f, glm::vec3(0.04f),
                                                                   glm::vec3(1.0f), glm::vec3(1.0f));
    EXPECT_GT(expected.x, 0.1f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 0.02f * expected[c]) << "channel " << c;
}

}  // namespace
