// Punctual lights on the builtin sphere in the dark (no IBL, no ambient, black environment): which
// side a light lights, switching lights off, directional lights ignoring distance, spot cones, the
// thesis attenuation (r0 / r)², and KHR_lights_punctual lights from a glTF file.
#include <gtest/gtest.h>

#include <cmath>

#include "render_test_util.h"
#include "shared/brdf.h"

namespace {

using namespace pbr::test;

// Radiance the builtin sphere's material (white, metallic 0, roughness 0.5) reflects back along
// the normal when lit along the normal with irradiance E: the centre pixel of darkSphereScene()
// with a light on the +Z axis.
float headOnRadiance(float irradiance) {
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    return pbr::shader::evalBrdf(n, n, n, glm::vec3(1.0f), 0.0f, 0.5f).r * irradiance;
}

TEST(Lights, PointLightLightsTheSideFacingIt) {
    pbr::Scene scene = darkSphereScene();
    const int w = scene.render.width, h = scene.render.height, half = w / 2;

    scene.lights = {pointLight({5.0f, 0.0f, 0.0f}, 1.0f, 5.0f)};  // world +X: image right
    const pbr::Image right = render(scene);
    const double rightHalf = sumRgb(right, half + 1, 0, w, h), leftHalf = sumRgb(right, 0, 0, half, h);
    EXPECT_GT(rightHalf, 1.0);
    EXPECT_GT(rightHalf, 50.0 * leftHalf) << "light at +X: right half " << rightHalf << ", left " << leftHalf;

    scene.lights = {pointLight({-5.0f, 0.0f, 0.0f}, 1.0f, 5.0f)};
    const pbr::Image left = render(scene);
    EXPECT_GT(sumRgb(left, 0, 0, half, h), 50.0 * sumRgb(left, half + 1, 0, w, h)) << "light at -X";

    scene.lights = {pointLight({0.0f, 5.0f, 0.0f}, 1.0f, 5.0f)};  // world +Y: image top (row 0)
    const pbr::Image top = render(scene);
    EXPECT_GT(sumRgb(top, 0, 0, w, half), 50.0 * sumRgb(top, 0, half + 1, w, h)) << "light at +Y";
}

TEST(Lights, DisabledLightsGiveABlackSphere) {
    pbr::Scene scene = darkSphereScene();
    scene.lights = {pointLight({0.0f, 0.0f, 6.0f}, 3.0f, 5.0f)};
    pbr::LightDesc directional;
    directional.type = pbr::LightType::Directional;
    directional.direction = {0.0f, 0.0f, -1.0f};
    scene.lights.push_back(directional);
    const pbr::Image lit = render(scene);
    EXPECT_GT(maxRgb(lit), 0.1f);

    for (pbr::LightDesc& light : scene.lights) light.enabled = false;
    const pbr::Image dark = render(scene);
    EXPECT_EQ(coveredPixels(dark), coveredPixels(lit));
    EXPECT_GT(coveredPixels(dark), 1000);
    EXPECT_EQ(maxRgb(dark), 0.0f);
}

// Every light counts, not only the first 16: sixteen lights behind the sphere, and a 17th (and a
// 40th) in front, which alone light the side the camera sees.
TEST(Lights, LightsBeyondTheSixteenthShine) {
    pbr::Scene scene = darkSphereScene();
    for (int i = 0; i < 16; ++i) scene.lights.push_back(pointLight({float(i % 4) - 1.5f, float(i / 4) - 1.5f, -6.0f}));
    scene.lights.push_back(pointLight({0.0f, 0.0f, 6.0f}, 1.0f, 5.0f));
    const float front = centrePixel(render(scene)).r;

    pbr::Scene only = darkSphereScene();
    only.lights = {pointLight({0.0f, 0.0f, 6.0f}, 1.0f, 5.0f)};
    const float expected = centrePixel(render(only)).r;
    EXPECT_GT(expected, 0.1f);
    EXPECT_NEAR(front, expected, 1e-5f * expected) << "light 17 was dropped";

    while (scene.lights.size() < 40) scene.lights.push_back(pointLight({0.0f, 0.0f, -6.0f}));
    scene.lights.push_back(pointLight({0.0f, 0.0f, 6.0f}, 1.0f, 5.0f));  // the 41st, in front too
    EXPECT_NEAR(centrePixel(render(scene)).r, 2.0f * expected, 1e-5f * expected) << "light 41 was dropped";
}

TEST(Lights, DirectionalLightDoesNotFallOffWithDistance) {
    pbr::Scene scene = darkSphereScene();
    pbr::LightDesc sun;
    sun.type = pbr::LightType::Directional;
    sun.direction = {0.0f, 0.0f, -3.0f};  // travels toward −Z, onto the sphere's camera side; not unit length
    sun.intensity = 1.5f;
    sun.position = {0.0f, 0.0f, 1.5f};  // ignored by directional lights
    scene.lights = {sun};
    const float nearValue = centrePixel(render(scene)).r;

    scene.models[0].transform.translation = {0.0f, 0.0f, -6.0f};  // 6 units farther away, still on the axis
    scene.lights[0].position = {0.0f, 0.0f, 100.0f};
    const float farValue = centrePixel(render(scene)).r;

    EXPECT_NEAR(nearValue, headOnRadiance(1.5f), 5e-3f * headOnRadiance(1.5f));
    EXPECT_NEAR(farValue, nearValue, 1e-4f * nearValue) << "directional light changed with distance";

    // Sanity check of the set-up: a point light does fall off when the sphere moves away.
    scene.lights = {pointLight({0.0f, 0.0f, 3.0f}, 1.5f, 2.0f)};
    scene.models[0].transform.translation = glm::vec3(0.0f);
    const float pointNear = centrePixel(render(scene)).r;
    scene.models[0].transform.translation = {0.0f, 0.0f, -6.0f};
    const float pointFar = centrePixel(render(scene)).r;
    EXPECT_LT(pointFar, 0.1f * pointNear);
}

// Radiance at the centre pixel for a point light on the axis at distance d in front of the sphere.
TEST(Lights, PointAttenuationIsR0OverRSquared) {
    pbr::Scene scene = darkSphereScene();
    const float r0 = 2.0f;
    auto centreAt = [&](float d) {
        scene.lights = {pointLight({0.0f, 0.0f, 1.0f + d}, 1.0f, r0)};
        return centrePixel(render(scene)).r;
    };
    const float atR0 = centreAt(r0), at2R0 = centreAt(2.0f * r0), atHalf = centreAt(0.5f * r0);
    // At r0 the irradiance is exactly the intensity (1): compare with the C++ BRDF.
    EXPECT_NEAR(atR0, headOnRadiance(1.0f), 5e-3f * headOnRadiance(1.0f));
    // Same n, l, v at every distance, so only the attenuation changes: ratios to 0.1%.
    EXPECT_NEAR(atR0 / at2R0, 4.0f, 4e-3f) << "doubling the distance must quarter the radiance";
    EXPECT_NEAR(atHalf / atR0, 4.0f, 4e-3f) << "halving the distance must quadruple the radiance";
}

TEST(Lights, SpotLightConeIsBlackOutsideAndFullInside) {
    pbr::Scene scene = darkSphereScene(97);
    pbr::LightDesc spot;
    spot.type = pbr::LightType::Spot;
    spot.position = {0.0f, 0.0f, 6.0f};
    spot.direction = {0.0f, 0.0f, -1.0f};
    spot.innerConeDeg = 3.0f;
    spot.outerConeDeg = 6.0f;
    spot.r0 = 5.0f;
    spot.intensity = 2.0f;
    scene.lights = {spot};
    const int w = scene.render.width, h = scene.render.height;
    const pbr::Image image = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, w, h);

    int outside = 0, inside = 0, litOutside = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const auto hit = sphereHit(cam, x, y, w, h);
            if (!hit) continue;
            const glm::vec3 toPoint = *hit - spot.position;
            const float r = glm::length(toPoint);
            const float angle = glm::degrees(std::acos(glm::dot(glm::normalize(toPoint), spot.direction)));
            const glm::vec4 p = pixel(image, x, y);
            if (angle > spot.outerConeDeg + 0.25f) {
                ++outside;
                if (std::max({p.r, p.g, p.b}) > 0.0f) {
                    ++litOutside;
                    ADD_FAILURE() << "pixel " << x << "," << y << " at " << angle << "° outside the outer cone is "
                                  << p.r;
                }
            } else if (angle < spot.innerConeDeg - 0.25f) {
                ++inside;
                const glm::vec3 n = glm::normalize(*hit), l = -toPoint / r, v = glm::normalize(cam.position - *hit);
                const float atten = (spot.r0 / r) * (spot.r0 / r);
                const float expected = pbr::shader::evalBrdf(n, l, v, glm::vec3(1.0f), 0.0f, 0.5f).r * spot.intensity *
                                       atten * glm::dot(n, l);
                EXPECT_NEAR(p.r, expected, 0.02f * expected) << "pixel " << x << "," << y << " at " << angle
                                                             << "° inside the inner cone";
            }
            if (litOutside > 5) return;
        }
    EXPECT_GT(outside, 1500);
    EXPECT_GT(inside, 100);
}

// innerCone == outerCone is valid scene input (outerCone must be >= innerCone): a hard-edged
// spot. The shader's smoothstep(cos outer, cos inner, x) is undefined in GLSL when both edges are
// equal, so this checks the result is still finite, black outside and fully lit inside.
TEST(Lights, SpotLightWithEqualConesHasAHardEdge) {
    pbr::Scene scene = darkSphereScene(97);
    pbr::LightDesc spot;
    spot.type = pbr::LightType::Spot;
    spot.position = {0.0f, 0.0f, 6.0f};
    spot.direction = {0.0f, 0.0f, -1.0f};
    spot.innerConeDeg = 5.0f;
    spot.outerConeDeg = 5.0f;
    spot.r0 = 5.0f;
    scene.lights = {spot};
    const int w = scene.render.width, h = scene.render.height;
    const pbr::Image image = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, w, h);
    int nonFinite = 0, wrongOutside = 0, wrongInside = 0, inside = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec4 p = pixel(image, x, y);
            nonFinite += !std::isfinite(p.r) || !std::isfinite(p.a);
            const auto hit = sphereHit(cam, x, y, w, h);
            if (!hit) continue;
            const glm::vec3 toPoint = *hit - spot.position;
            const float angle = glm::degrees(std::acos(glm::dot(glm::normalize(toPoint), spot.direction)));
            if (angle > spot.outerConeDeg + 0.25f) wrongOutside += p.r != 0.0f;
            if (angle < spot.innerConeDeg - 0.25f) {
                ++inside;
                const float r = glm::length(toPoint);
                const glm::vec3 n = glm::normalize(*hit), l = -toPoint / r, v = glm::normalize(cam.position - *hit);
                const float expected = pbr::shader::evalBrdf(n, l, v, glm::vec3(1.0f), 0.0f, 0.5f).r *
                                       (spot.r0 / r) * (spot.r0 / r) * glm::dot(n, l);
                wrongInside += !(std::abs(p.r - expected) <= 0.02f * expected);
            }
        }
    EXPECT_EQ(nonFinite, 0);
    EXPECT_EQ(wrongOutside, 0);
    EXPECT_GT(inside, 100);
    EXPECT_EQ(wrongInside, 0) << "of " << inside << " pixels inside the cone";
}

// A glTF holding only a KHR_lights_punctual point light of 8 cd on a node at (0, 0, 3).
std::filesystem::path writeLightGltf(const std::filesystem::path& dir) {
    return writeFile(dir, "light.gltf",
                     R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],
                         "extensions":{"KHR_lights_punctual":{"lights":[{"name":"bulb","type":"point","intensity":8}]}},
                         "nodes":[{"translation":[0,0,3],"extensions":{"KHR_lights_punctual":{"light":0}}}],
                         "scenes":[{"nodes":[0]}],"scene":0})");
}

TEST(Lights, GltfLightsAreUsedOnlyWhenEnabled) {
    pbr::Scene scene = darkSphereScene();
    scene.models.push_back(gltfModel(writeLightGltf(testDir())));

    scene.render.useGltfLights = true;
    const pbr::Image on = render(scene);
    // KHR point lights are physical: 8 cd at distance 2 from the sphere's front gives 2 lux.
    EXPECT_NEAR(centrePixel(on).r, headOnRadiance(2.0f), 0.01f * headOnRadiance(2.0f));

    // The scene transform moves the light with its model: 3 units away gives 8/9.
    scene.models[1].transform.translation = {0.0f, 0.0f, 1.0f};
    EXPECT_NEAR(centrePixel(render(scene)).r, headOnRadiance(8.0f / 9.0f), 0.01f * headOnRadiance(8.0f / 9.0f));

    scene.render.useGltfLights = false;
    const pbr::Image off = render(scene);
    EXPECT_GT(coveredPixels(off), 1000);
    EXPECT_EQ(maxRgb(off), 0.0f) << "gltfLights false must ignore the file's lights";
}

// KHR_lights_punctual's spot falloff is the squared linear ramp of cos θ between the cones
// (the extension's reference code: t = saturate((cos θ − cos outer)/(cos inner − cos outer)), t²).
// A spot 2 units in front of the sphere, turned by θ about +Y, lights the centre point (0, 0, 1) at
// θ off its axis; against θ = 0 (fully inside) only the cone factor changes.
TEST(Lights, GltfSpotFalloffIsTheSquaredLinearRamp) {
    auto spotGltf = [](float turn) {
        const std::string q = "[0," + std::to_string(std::sin(turn / 2)) + ",0," + std::to_string(std::cos(turn / 2)) + "]";
        return writeFile(testDir(), "spot.gltf",
                         R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],
                             "extensions":{"KHR_lights_punctual":{"lights":[{"type":"spot","intensity":8,
                               "spot":{"innerConeAngle":0.1,"outerConeAngle":0.3}}]}},
                             "nodes":[{"translation":[0,0,3],"rotation":)" + q + R"(,
                                       "extensions":{"KHR_lights_punctual":{"light":0}}}],
                             "scenes":[{"nodes":[0]}],"scene":0})");
    };
    auto centreFor = [&](float turn) {
        pbr::Scene scene = darkSphereScene();
        scene.models.push_back(gltfModel(spotGltf(turn)));
        return centrePixel(render(scene)).r;
    };
    const float full = centreFor(0.0f);
    EXPECT_NEAR(full, headOnRadiance(2.0f), 0.01f * headOnRadiance(2.0f));
    for (float turn : {0.15f, 0.2f, 0.27f}) {
        const double t = (std::cos(double(turn)) - std::cos(0.3)) / (std::cos(0.1) - std::cos(0.3));
        EXPECT_NEAR(centreFor(turn) / full, t * t, 2e-3) << "θ = " << turn << " rad";
    }
    EXPECT_EQ(centreFor(0.31f), 0.0f) << "outside the outer cone";
}

// docs/scene-format.md: "visible: false keeps the model (e.g. for its camera or lights) but does
// not draw it".
TEST(Lights, GltfLightsOfAnInvisibleModelStillShine) {
    pbr::Scene scene = darkSphereScene();
    scene.models.push_back(gltfModel(writeLightGltf(testDir())));
    scene.models[1].visible = false;
    const pbr::Image image = render(scene);
    // (Regression test: loadScene used to drop invisible models with their lights; fixed in 107d9af.)
    EXPECT_GT(maxRgb(image), 0.0f) << "the invisible model's glTF light was dropped";
    EXPECT_NEAR(centrePixel(image).r, headOnRadiance(2.0f), 0.01f * headOnRadiance(2.0f));
}

}  // namespace
