// Node hierarchy: transform composition, scene selection, cycles and bad indices, cameras and
// KHR_lights_punctual placement, mirrored transforms.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "assets/gltf_loader.h"
#include "core/error.h"
#include "gltf_builder.h"
#include "load_error.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

// One triangle mesh; `nodesEtc` supplies nodes, scenes and whatever else the test needs.
std::filesystem::path withTriangle(const std::string& name, const std::string& nodesEtc) {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    return b.write(test::testDir(), name,
                   "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) + "}}]}]," +
                       nodesEtc);
}

using test::loadError;

void expectNear(const glm::mat4& a, const glm::mat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-5f) << "column " << c << " row " << r;
}

TEST(GltfScene, TrsAndMatrixComposeDownTheParentChain) {
    // root: translate (1,2,3); child: rotate 90° about Z (quaternion); grandchild: matrix
    // scale 2 + translate (0,0,5), holding the mesh.
    const auto path = withTriangle(
        "chain.gltf",
        "\"nodes\":[{\"name\":\"root\",\"translation\":[1,2,3],\"children\":[1]},"
        "{\"rotation\":[0,0,0.70710678,0.70710678],\"children\":[2]},"
        "{\"name\":\"leaf\",\"mesh\":0,\"matrix\":[2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,5,1]}],"
        "\"scenes\":[{\"nodes\":[0]}],\"scene\":0");
    const Model m = loadGltf(path);
    ASSERT_EQ(m.instances.size(), 1u);
    EXPECT_EQ(m.instances[0].nodeName, "leaf");
    glm::mat4 expected = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
    expected = glm::rotate(expected, glm::radians(90.0f), glm::vec3(0, 0, 1));
    expected = glm::translate(expected, glm::vec3(0, 0, 5));
    expected = glm::scale(expected, glm::vec3(2.0f));
    expectNear(m.instances[0].world, expected);
    // The triangle's (1,0,0) corner: scaled to (2,0,0), rotated to (0,2,0), moved by (1,2,8).
    const glm::vec3 p = glm::vec3(m.instances[0].world * glm::vec4(1, 0, 0, 1));
    EXPECT_NEAR(p.x, 1.0f, 1e-5f);
    EXPECT_NEAR(p.y, 4.0f, 1e-5f);
    EXPECT_NEAR(p.z, 8.0f, 1e-5f);
}

TEST(GltfScene, NodeCycleIsAnInputError) {
    const auto path = withTriangle("cycle.gltf",
                                   "\"nodes\":[{\"children\":[1]},{\"mesh\":0,\"children\":[2]},{\"children\":[0]}],"
                                   "\"scenes\":[{\"nodes\":[0]}]");
    EXPECT_THAT(loadError(path), HasSubstr("node cycle"));
}

TEST(GltfScene, CycleWithoutRootsIsAnInputError) {
    // No scenes: all root nodes are drawn; a pure cycle has none and must not hang or crash.
    const auto path = withTriangle("cycle2.gltf", "\"nodes\":[{\"mesh\":0,\"children\":[1]},{\"children\":[0]}]");
    const Model m = loadGltf(path);
    EXPECT_TRUE(m.instances.empty());
    const auto path2 = withTriangle("cycle3.gltf",
                                    "\"nodes\":[{\"children\":[1]},{\"mesh\":0,\"children\":[2]},{\"children\":[1]}]");
    EXPECT_THAT(loadError(path2), HasSubstr("node cycle"));
}

TEST(GltfScene, OutOfRangeIndicesAreInputErrors) {
    EXPECT_THAT(loadError(withTriangle("child.gltf", "\"nodes\":[{\"children\":[7]}]")),
                HasSubstr("nodes[0]: child 7 out of range (1 nodes)"));
    EXPECT_THAT(loadError(withTriangle("mesh.gltf", "\"nodes\":[{\"mesh\":3}],\"scenes\":[{\"nodes\":[0]}]")),
                HasSubstr("nodes[0]: mesh 3 out of range (1 meshes)"));
    EXPECT_THAT(loadError(withTriangle("scene.gltf", "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[4]}]")),
                HasSubstr("scenes[0]: node 4 out of range"));
    EXPECT_THAT(loadError(withTriangle("defscene.gltf", "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}],"
                                                        "\"scene\":2")),
                HasSubstr("scene 2 out of range (1 scenes)"));
}

TEST(GltfScene, SharedChildIsAnInputError) {
    const auto path = withTriangle("shared.gltf",
                                   "\"nodes\":[{\"children\":[2]},{\"children\":[2]},{\"mesh\":0}],"
                                   "\"scenes\":[{\"nodes\":[0,1]}]");
    EXPECT_THAT(loadError(path), HasSubstr("reached twice"));
}

TEST(GltfScene, DefaultSceneIsChosen) {
    const auto path = withTriangle("scenes.gltf",
                                   "\"nodes\":[{\"name\":\"a\",\"mesh\":0},{\"name\":\"b\",\"mesh\":0}],"
                                   "\"scenes\":[{\"nodes\":[0]},{\"nodes\":[1]}],\"scene\":1");
    const Model m = loadGltf(path);
    ASSERT_EQ(m.instances.size(), 1u);
    EXPECT_EQ(m.instances[0].nodeName, "b");
    // Without "scene", scene 0; without scenes, every root node.
    EXPECT_EQ(loadGltf(withTriangle("s0.gltf", "\"nodes\":[{\"name\":\"a\",\"mesh\":0},{\"name\":\"b\",\"mesh\":0}],"
                                               "\"scenes\":[{\"nodes\":[0]},{\"nodes\":[1]}]"))
                  .instances.at(0)
                  .nodeName,
              "a");
    EXPECT_EQ(loadGltf(withTriangle("roots.gltf", "\"nodes\":[{\"mesh\":0,\"children\":[1]},{\"mesh\":0},{\"mesh\":0}]"))
                  .instances.size(),
              3u);
}

TEST(GltfScene, NegativeScaleIsKeptInWorld) {
    const auto path = withTriangle("mirror.gltf", "\"nodes\":[{\"mesh\":0,\"scale\":[-1,1,1]}],\"scenes\":[{\"nodes\":[0]}]");
    const Model m = loadGltf(path);
    EXPECT_FLOAT_EQ(glm::determinant(m.instances.at(0).world), -1.0f);
    // Geometry itself is not flipped: the renderer handles winding from the determinant.
    EXPECT_EQ(m.meshes[0].primitives[0].indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(GltfScene, LightsArePlacedInTheWorld) {
    const auto path = withTriangle(
        "lights.gltf",
        "\"extensionsUsed\":[\"KHR_lights_punctual\"],"
        "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":["
        "{\"name\":\"sun\",\"type\":\"directional\",\"color\":[1,0.5,0.25],\"intensity\":3},"
        "{\"type\":\"spot\",\"intensity\":40,\"range\":10,\"spot\":{\"innerConeAngle\":0.1,\"outerConeAngle\":0.5}}]}},"
        "\"nodes\":[{\"translation\":[0,4,0],\"children\":[1]},"
        "{\"rotation\":[-0.70710678,0,0,0.70710678],\"extensions\":{\"KHR_lights_punctual\":{\"light\":0}}},"
        "{\"translation\":[1,2,3],\"extensions\":{\"KHR_lights_punctual\":{\"light\":1}}}],"
        "\"scenes\":[{\"nodes\":[0,2]}]");
    const Model m = loadGltf(path);
    ASSERT_EQ(m.lights.size(), 2u);
    const PunctualLight& sun = m.lights[0];
    EXPECT_EQ(sun.name, "sun");
    EXPECT_EQ(sun.type, LightType::Directional);
    EXPECT_EQ(sun.color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(sun.intensity, 3.0f);
    EXPECT_NEAR(sun.position.y, 4.0f, 1e-6f);
    // -90° about X turns -Z into -Y: the sun shines straight down.
    EXPECT_NEAR(sun.direction.x, 0.0f, 1e-5f);
    EXPECT_NEAR(sun.direction.y, -1.0f, 1e-5f);
    EXPECT_NEAR(sun.direction.z, 0.0f, 1e-5f);
    const PunctualLight& spot = m.lights[1];
    EXPECT_EQ(spot.type, LightType::Spot);
    EXPECT_EQ(spot.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(spot.direction, glm::vec3(0, 0, -1));
    EXPECT_FLOAT_EQ(spot.range, 10.0f);
    EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.1f);
    EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.5f);
    EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

TEST(GltfScene, CamerasCarryWorldMatrices) {
    const auto path = withTriangle(
        "cams.gltf",
        "\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.5,\"znear\":0.1,\"aspectRatio\":1.5}},"
        "{\"name\":\"top\",\"type\":\"orthographic\",\"orthographic\":{\"xmag\":2,\"ymag\":3,\"znear\":0.5,"
        "\"zfar\":50}}],"
        "\"nodes\":[{\"camera\":0,\"translation\":[0,0,10]},{\"camera\":1,\"translation\":[0,5,0]}],"
        "\"scenes\":[{\"nodes\":[0,1]}]");
    const Model m = loadGltf(path);
    ASSERT_EQ(m.cameras.size(), 2u);
    EXPECT_TRUE(m.cameras[0].perspective);
    EXPECT_FLOAT_EQ(m.cameras[0].yfov, 0.5f);
    EXPECT_FLOAT_EQ(m.cameras[0].aspectRatio, 1.5f);
    EXPECT_FLOAT_EQ(m.cameras[0].zfar, 0.0f);  // infinite
    EXPECT_EQ(glm::vec3(m.cameras[0].world[3]), glm::vec3(0, 0, 10));
    EXPECT_FALSE(m.cameras[1].perspective);
    EXPECT_EQ(m.cameras[1].name, "top");
    EXPECT_FLOAT_EQ(m.cameras[1].ymag, 3.0f);
    EXPECT_FLOAT_EQ(m.cameras[1].zfar, 50.0f);
    EXPECT_EQ(glm::vec3(m.cameras[1].world[3]), glm::vec3(0, 5, 0));
}

}  // namespace
}  // namespace pbr
