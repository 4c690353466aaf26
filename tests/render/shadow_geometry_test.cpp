// Shadows against geometry worked out in the test: a unit sphere floating over a floor, seen
// from above. For every pixel that sees the floor, the test intersects the segment from the floor
// point toward the light (a ray for a directional light) with the exact sphere: if it passes
// through the sphere the point is in shadow, else it is lit. Pixels closer to the shadow's
// boundary than the filter and the bias can move it are not judged: the PCF footprint reaches
// √2 (radius + 1) texels and the normal offset at most 2 (radius + 1) texels more
// (docs/shading.md, Shadows), so 3.42 (1 + radius) texels plus half a texel of rasterisation, in
// world units at the floor point (a texel of the directional light's view is 2R / size for the bounding sphere's
// radius R; of a perspective view 2 · distance · tan(half angle) / size). The render with
// shadows is compared with the same render without them: a lit pixel must be unchanged and a
// shadowed one black (no IBL, no ambient, black environment, so direct light is all there is).
//
// The cases cover each kind of shadow view (src/scene/shadow_views.h): the orthographic view of a
// directional light, a spot light's single perspective layer, a point light's cube with the
// shadow inside one face, and a low point light whose shadow spreads over three faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

constexpr float kSphereHeight = 1.5f;  // centre above the floor y = 0
constexpr float kFloorHalfSize = 4.5f;
constexpr int kSize = 160;

struct ShadowCase {
    const char* name;
    pbr::LightDesc light;
};

pbr::LightDesc light(pbr::LightType type, glm::vec3 position, glm::vec3 direction, float outerDeg = 45.0f) {
    pbr::LightDesc l;
    l.type = type;
    l.position = position;
    l.direction = glm::normalize(direction);
    l.intensity = 2.0f;
    l.r0 = 3.0f;
    l.innerConeDeg = outerDeg * 0.9f;
    l.outerConeDeg = outerDeg;
    return l;
}

pbr::Scene floorScene(const pbr::LightDesc& l) {
    pbr::Scene scene = darkSphereScene(kSize);
    pbr::ModelDesc floor;
    floor.builtin = "plane";
    floor.transform.scale = glm::vec3(kFloorHalfSize);
    scene.models[0].transform.translation = {0.0f, kSphereHeight, 0.0f};
    scene.models.push_back(floor);
    scene.camera.position = {0.3f, 11.0f, 0.2f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    scene.camera.fovDeg = 50.0f;
    scene.lights = {l};
    return scene;
}

// Signed distance between the sphere's surface and the path from p toward the light: < 0 when
// the path passes through the sphere (p is shadowed).
double pathClearance(const pbr::LightDesc& l, glm::dvec3 p) {
    const glm::dvec3 centre(0.0, kSphereHeight, 0.0);
    glm::dvec3 dir;
    double length;
    if (l.type == pbr::LightType::Directional) {
        dir = -glm::normalize(glm::dvec3(l.direction));
        length = 1e9;
    } else {
        dir = glm::dvec3(l.position) - p;
        length = glm::length(dir);
        dir /= length;
    }
    const double t = std::clamp(glm::dot(centre - p, dir), 0.0, length);
    return glm::distance(p + dir * t, centre) - 1.0;
}

// The world size of a shadow-map texel at floor point p (see the file comment).
double texelSize(const pbr::Scene& scene, glm::dvec3 p) {
    const double size = scene.render.shadowMapSize;
    const pbr::LightDesc& l = scene.lights[0];
    if (l.type == pbr::LightType::Directional) {
        const double height = kSphereHeight + 1.0, side = 2.0 * kFloorHalfSize;  // the bounds' extent
        const double radius = 0.5 * std::sqrt(side * side * 2.0 + height * height) * 1.01;
        return 2.0 * radius / size;
    }
    // Along the view's axis: a spot's direction, or the cube face's major axis.
    const glm::dvec3 d = p - glm::dvec3(l.position);
    const double axial = l.type == pbr::LightType::Spot ? glm::dot(d, glm::normalize(glm::dvec3(l.direction)))
                                                        : std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    const double tanHalf = l.type == pbr::LightType::Spot ? std::tan(glm::radians(double(l.outerConeDeg))) : 1.0;
    return 2.0 * axial * tanHalf * 1.01 / size;
}

class ShadowGeometry : public ::testing::TestWithParam<ShadowCase> {};

TEST_P(ShadowGeometry, FloorIsDarkExactlyWhereTheSphereBlocksTheLight) {
    const ShadowCase& c = GetParam();
    pbr::Scene scene = floorScene(c.light);
    const pbr::Image shadowed = render(scene);
    scene.render.shadows = false;
    const pbr::Image unshadowed = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, kSize, kSize);
    int inShadow = 0, lit = 0, bad = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (sphereHit(cam, x, y, kSize, kSize, glm::vec3(0.0f, kSphereHeight, 0.0f))) continue;
            const Ray ray = pixelRay(cam, x, y, kSize, kSize);
            if (ray.dir.y >= 0.0f) continue;
            const glm::dvec3 o(ray.origin), d(ray.dir);
            const glm::dvec3 p = o - d * (o.y / d.y);
            if (std::abs(p.x) > kFloorHalfSize - 0.2 || std::abs(p.z) > kFloorHalfSize - 0.2) continue;
            const double without = pixel(unshadowed, x, y).g, with = pixel(shadowed, x, y).g;
            if (without < 1e-4) continue;  // outside a spot's cone: nothing to shadow
            const double clearance = pathClearance(c.light, p);
            const double margin = (3.42 * (1.0 + scene.render.shadowSoftness) + 0.5) * texelSize(scene, p);
            if (std::abs(clearance) < margin) continue;
            const bool expectShadow = clearance < 0.0;
            const bool ok = expectShadow ? with <= 0.01 * without : std::abs(with - without) <= 1e-5 * without;
            (expectShadow ? inShadow : lit)++;
            if (!ok && ++bad <= 5)
                ADD_FAILURE() << c.name << " pixel " << x << "," << y << " (floor " << p.x << ", " << p.z << "): "
                              << (expectShadow ? "should be in shadow" : "should be lit") << ", got " << with
                              << " of " << without << " (clearance " << clearance << ")";
        }
    std::printf("[shadow geometry] %s: %d shadowed and %d lit floor pixels judged, %d wrong\n", c.name, inShadow, lit,
                bad);
    EXPECT_GT(inShadow, 400) << "the shadow must be on the floor and in view";
    EXPECT_GT(lit, 2000);
    EXPECT_EQ(bad, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Lights, ShadowGeometry,
    ::testing::Values(
        ShadowCase{"Directional", light(pbr::LightType::Directional, {}, {-1.2f, -1.0f, 0.5f})},
        ShadowCase{"Spot", light(pbr::LightType::Spot, {1.5f, 5.0f, -1.0f}, {-1.5f, -4.0f, 1.0f}, 40.0f)},
        ShadowCase{"PointAbove", light(pbr::LightType::Point, {0.8f, 4.5f, 0.6f}, {0, -1, 0})},
        ShadowCase{"PointLowAcrossCubeFaces", light(pbr::LightType::Point, {2.2f, 1.9f, 0.3f}, {0, -1, 0})}),
    [](const auto& p) { return std::string(p.param.name); });

// lights[].shadow false: that light alone casts none, the render equals one without shadows.
TEST(ShadowSwitches, ALightWithShadowOffCastsNone) {
    pbr::Scene scene = floorScene(light(pbr::LightType::Point, {0.8f, 4.5f, 0.6f}, {0, -1, 0}));
    scene.lights[0].castsShadow = false;
    const pbr::Image perLightOff = render(scene);
    scene.lights[0].castsShadow = true;
    scene.render.shadows = false;
    EXPECT_TRUE(bitIdentical(perLightOff, render(scene)));
}

// An alpha-masked quad casts a shadow only where it is drawn: the quad's COLOR_0 alpha rises from
// 0 at x = −1 to 1 at x = +1 and the cutoff is 0.5, so only its x > 0 half blocks the light. It
// lies 1 above the floor, facing up; the light travels along (0.5, −1, 0), so the floor point p is
// lit through the quad at x = p.x − 0.5. Floor pixels the camera sees (beside the quad or through
// its cut-out half) are judged away from the cutoff line and the quad's edges.
TEST(ShadowSwitches, AnAlphaMaskedQuadShadowsOnlyWhereItIsDrawn) {
    pbr::Scene scene = darkSphereScene(kSize);
    scene.models = {gltfModel(writeQuadGltf(testDir(), true))};
    pbr::MaterialOverride& m = material0(scene);
    m.alphaMode = pbr::AlphaMode::Mask;
    m.alphaCutoff = 0.5f;
    scene.models[0].transform.rotation = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
    scene.models[0].transform.translation = {0.0f, 1.0f, 0.0f};
    pbr::ModelDesc floor;
    floor.builtin = "plane";
    floor.transform.scale = glm::vec3(2.0f);
    scene.models.push_back(floor);
    scene.camera.position = {0.0f, 8.0f, 0.01f};
    scene.camera.target = {0.0f, 0.0f, 0.0f};
    scene.camera.up = {0.0f, 0.0f, -1.0f};
    scene.camera.fovDeg = 30.0f;
    scene.lights = {light(pbr::LightType::Directional, {}, {0.5f, -1.0f, 0.0f})};
    const pbr::Image shadowed = render(scene);
    scene.render.shadows = false;
    const pbr::Image unshadowed = render(scene);
    const pbr::CameraMatrices cam = cameraOf(scene, kSize, kSize);
    constexpr double kEdge = 0.08;  // world units kept from the cutoff line and the quad's edges
    // Where a line crosses the quad's plane y = 1: 1 = solid, 0 = cut out or beside it, -1 = near an edge.
    const auto coverage = [&](double x, double z) {
        if (std::abs(z) > 1.0 + kEdge || std::abs(x) > 1.0 + kEdge) return 0;
        if (std::abs(z) > 1.0 - kEdge || std::abs(x) > 1.0 - kEdge || std::abs(x) < kEdge) return -1;
        return x > 0.0 ? 1 : 0;
    };
    int inShadow = 0, lit = 0, bad = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const Ray ray = pixelRay(cam, x, y, kSize, kSize);
            const glm::dvec3 o(ray.origin), d(ray.dir);
            const glm::dvec3 atQuad = o + d * ((1.0 - o.y) / d.y);
            if (coverage(atQuad.x, atQuad.z) != 0) continue;  // the camera sees the quad there (or nearly)
            const glm::dvec3 p = o - d * (o.y / d.y);
            if (std::abs(p.x) > 1.8 || std::abs(p.z) > 1.8) continue;
            const int blocker = coverage(p.x - 0.5, p.z);
            if (blocker < 0) continue;
            const double with = pixel(shadowed, x, y).g, without = pixel(unshadowed, x, y).g;
            const bool ok = blocker == 1 ? with <= 0.01 * without : std::abs(with - without) <= 1e-5 * without;
            (blocker == 1 ? inShadow : lit)++;
            if (!ok && ++bad <= 5)
                ADD_FAILURE() << "floor " << p.x << ", " << p.z << ": " << (blocker ? "should be in shadow" : "should be lit")
                              << ", got " << with << " of " << without;
        }
    std::printf("[masked shadow] %d shadowed and %d lit floor pixels judged, %d wrong\n", inShadow, lit, bad);
    EXPECT_GT(inShadow, 300);
    EXPECT_GT(lit, 1000);
    EXPECT_EQ(bad, 0);
}

}  // namespace

namespace {

// A convex sphere never shadows its own lit side, whatever the filter width. A perspective
// layer stores depth along its view axis, which off the layer's centre is up to 45° from the ray
// to the light: with the normal offset worked out from the ray alone, softness 4 left visibility
// down to 0.947 around the point lit head-on (27 of 3300 pixels here), and softness 8 down to 0.93.
TEST(ShadowSelf, ALitConvexSurfaceIsUnshadowedAtEveryFilterWidth) {
    for (const float softness : {1.5f, 4.0f, 8.0f, 16.0f}) {
        pbr::Scene scene = pointLitSphereScene();
        scene.render.shadowSoftness = softness;
        scene.render.view = pbr::DebugView::Shadow;
        const pbr::Image image = render(scene);
        int covered = 0, dimmed = 0;
        float lowest = 1.0f;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const float* p = image.at(x, y);
                if (p[3] < 0.999f) continue;
                ++covered;
                if (p[0] > 0.5f && p[0] < 0.999f) ++dimmed, lowest = std::min(lowest, p[0]);
            }
        EXPECT_GT(covered, 3000) << softness;
        EXPECT_EQ(dimmed, 0) << "softness " << softness << ": lit-side pixels in their own shadow, lowest visibility "
                             << lowest;
    }
}

}  // namespace
