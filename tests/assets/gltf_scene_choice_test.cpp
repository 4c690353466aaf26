// Which of a glTF file's scenes is drawn: GltfLoadOptions::sceneIndex / sceneName (the scene
// file's models[].scene), else the file's `scene`, else 0; a scene the file lacks is an error
// listing the scenes it has. MultipleScenes: scene 0 holds node 0, scene 1 (the default) node 1.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "asset_root.h"
#include "assets/gltf_loader.h"
#include "core/error.h"
#include "gltf_builder.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

// Three nodes, one triangle each; scenes "Left" (node 0), "Right" (node 1), unnamed (node 2);
// the file's default `scene` is 1.
std::filesystem::path threeScenes() {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    return b.write(
        test::testDir(), "scenes.gltf",
        "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(pos) +
            "}}]}],\"nodes\":[{\"name\":\"a\",\"mesh\":0},{\"name\":\"b\",\"mesh\":0},{\"name\":"
            "\"c\","
            "\"mesh\":0}],\"scenes\":[{\"name\":\"Left\",\"nodes\":[0]},{\"name\":\"Right\","
            "\"nodes\":[1]},"
            "{\"nodes\":[2]}],\"scene\":1");
}

std::string onlyNode(const Model& m) {
    EXPECT_EQ(m.instances.size(), 1u);
    return m.instances.empty() ? "" : m.instances[0].nodeName;
}

std::string errorOf(const std::filesystem::path& path, const GltfLoadOptions& options) {
    try {
        loadGltf(path, options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

TEST(GltfSceneChoice, ByIndexByNameOrTheFilesDefault) {
    const auto path = threeScenes();
    EXPECT_EQ(onlyNode(loadGltf(path)), "b");  // the file's "scene": 1
    EXPECT_EQ(onlyNode(loadGltf(path, {.sceneIndex = 0})), "a");
    EXPECT_EQ(onlyNode(loadGltf(path, {.sceneIndex = 2})), "c");
    EXPECT_EQ(onlyNode(loadGltf(path, {.sceneName = "Left"})), "a");
    EXPECT_EQ(onlyNode(loadGltf(path, {.sceneName = "Right"})), "b");
}

TEST(GltfSceneChoice, AMissingSceneListsTheFilesScenes) {
    const auto path = threeScenes();
    const std::string listed = "the file has scenes[0] \"Left\", scenes[1] \"Right\", scenes[2]";
    EXPECT_THAT(errorOf(path, {.sceneIndex = 3}),
                HasSubstr("scenes.gltf: scenes: no scene 3: " + listed));
    EXPECT_THAT(errorOf(path, {.sceneName = "Middle"}),
                HasSubstr("scenes.gltf: scenes: no scene named \"Middle\": " + listed));
}

TEST(GltfSceneChoice, MultipleScenesSample) {
    REQUIRE_ASSETS();
    const auto path = test::assetRoot() / "models/MultipleScenes/glTF/MultipleScenes.gltf";
    const Model byDefault = loadGltf(path), first = loadGltf(path, {.sceneIndex = 0}),
                second = loadGltf(path, {.sceneIndex = 1});
    ASSERT_EQ(first.instances.size(), 1u);
    ASSERT_EQ(second.instances.size(), 1u);
    ASSERT_EQ(byDefault.instances.size(), 1u);
    EXPECT_EQ(first.instances[0].node, 0);
    EXPECT_EQ(second.instances[0].node, 1);
    EXPECT_EQ(byDefault.instances[0].node, 1);  // the file says "scene": 1
    // Scene 0 draws the triangle (1 triangle), scene 1 the square (2).
    EXPECT_EQ(first.meshes[size_t(first.instances[0].mesh)].primitives.at(0).indices.size(), 3u);
    EXPECT_EQ(second.meshes[size_t(second.instances[0].mesh)].primitives.at(0).indices.size(), 6u);
}

}  // namespace
}  // namespace pbr
