// POINTS and LINES on the device: 1 px wide, unlit (base colour + emissive) without normals, lit
// with them, and never casting shadows. Expected coverage in closed form: the camera looks down
// −Z at the origin with an odd image size, so y = 0 projects onto the centre row's pixel centres
// and the origin onto the centre pixel's.
#include <gtest/gtest.h>

#include "render_test_util.h"

namespace {

using namespace pbr::test;

// One primitive of `mode` over `positions` (no NORMAL unless `normals`), material 0 with base
// colour (0.25, 0.5, 0.75) and emissive (0.125, 0, 0).
std::filesystem::path writePointLineGltf(const std::vector<glm::vec3>& positions, int mode,
                                         bool normals = false) {
    GltfBuilder b;
    std::string attributes = "\"POSITION\":" + std::to_string(b.floats(positions));
    if (normals)
        attributes += ",\"NORMAL\":" +
                      std::to_string(b.floats(std::vector<glm::vec3>(positions.size(), {0, 0, 1})));
    return b.write(
        testDir(), "pointline" + std::to_string(mode) + (normals ? "n.gltf" : ".gltf"),
        singlePrimitive(
            "\"attributes\":{" + attributes + "},\"material\":0,\"mode\":" + std::to_string(mode),
            "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.25,0.5,0.75,1],"
            "\"metallicFactor\":0},\"emissiveFactor\":[0.125,0,0]}]"));
}

pbr::Scene pointLineScene(const std::filesystem::path& gltf) {
    pbr::Scene scene = darkSphereScene(65);
    scene.models = {gltfModel(gltf)};
    // Light of every kind, which an unlit primitive must ignore.
    scene.environment.color = glm::vec3(0.7f);
    scene.render.ibl = pbr::IblMode::SplitSum;
    scene.render.ambient = 0.3f;
    scene.lights = {pointLight({0.0f, 0.0f, 3.0f}, 5.0f)};
    return scene;
}

// Each test is its own process under ctest (~1.3 s of device set-up on lavapipe), so the unlit
// cases share one test.
TEST(PointsLines, UnlitLinesAndPointsCoverExactlyTheirPixels) {
    // A horizontal line through the centre: exactly the centre row, every pixel base + emissive.
    const pbr::Image image =
        render(pointLineScene(writePointLineGltf({{-10, 0, 0}, {10, 0, 0}}, 1)));
    const int row = image.height / 2;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4 p = pixel(image, x, y);
            if (y != row) {
                ASSERT_EQ(p.a, 0.0f) << "pixel " << x << "," << y << " off the line is covered";
                continue;
            }
            ASSERT_EQ(p.a, 1.0f) << "pixel " << x << " of the line's row is not covered";
            ASSERT_FLOAT_EQ(p.r, 0.375f) << x;  // base 0.25 + emissive 0.125
            ASSERT_FLOAT_EQ(p.g, 0.5f) << x;
            ASSERT_FLOAT_EQ(p.b, 0.75f) << x;
        }

    // A point at the origin: the centre pixel only.
    const pbr::Image point = render(pointLineScene(writePointLineGltf({{0, 0, 0}}, 0)));
    EXPECT_EQ(coveredPixels(point), 1);
    EXPECT_EQ(centrePixel(point).a, 1.0f);
    EXPECT_FLOAT_EQ(centrePixel(point).g, 0.5f);

    // The strip (0.5, 0) → (10, 0) → (0, 1) → (−10, 0) covers the centre row only right of
    // x = 0.5; the loop's closing segment (−10, 0) → (0.5, 0) covers its left part too.
    const std::vector<glm::vec3> corners = {{0.5f, 0, 0}, {10, 0, 0}, {0, 1, 0}, {-10, 0, 0}};
    const pbr::Image strip = render(pointLineScene(writePointLineGltf(corners, 3)));
    const pbr::Image loop = render(pointLineScene(writePointLineGltf(corners, 2)));
    EXPECT_EQ(pixel(strip, 5, row).a, 0.0f);  // left of x = 0.5: only the closing segment
    EXPECT_EQ(pixel(loop, 5, row).a, 1.0f);
    EXPECT_EQ(pixel(loop, strip.width - 3, row).a, 1.0f);
}

// With NORMAL the line is shaded like any surface: a light in front brightens it, and it is no
// longer the flat base + emissive colour.
TEST(PointsLines, LineWithNormalsIsLit) {
    pbr::Scene scene = pointLineScene(writePointLineGltf({{-10, 0, 0}, {10, 0, 0}}, 1, true));
    scene.environment.color = glm::vec3(0.0f);
    scene.render.ambient = 0.0f;
    scene.lights = {pointLight({0.0f, 0.0f, 3.0f}, 20.0f)};
    const int row = scene.render.height / 2;
    const glm::vec4 lit = pixel(render(scene), scene.render.width / 2, row);
    scene.lights.clear();
    const glm::vec4 dark = pixel(render(scene), scene.render.width / 2, row);
    EXPECT_EQ(lit.a, 1.0f);
    EXPECT_GT(lit.g, dark.g + 0.05f);
    EXPECT_NEAR(dark.r, 0.125f, 1e-6f);  // only the emission without light
    EXPECT_NEAR(dark.g, 0.0f, 1e-6f);
}

}  // namespace
