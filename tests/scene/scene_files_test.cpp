// Every example scene in scenes/ parses; those needing the shared assets skip when they are absent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "scene/scene_json.h"
#include "scene/scene_paths.h"
#include "scene_compare.h"

namespace pbr {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> exampleScenes() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::path(PBR_SOURCE_DIR) / "scenes", ec))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

class ExampleSceneTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleSceneTest, Parses) {
    const fs::path file = fs::path(PBR_SOURCE_DIR) / "scenes" / (GetParam() + ".json");
    try {
        const Scene s = loadSceneFile(file, {});
        // Examples stay small enough to render in seconds on a CPU device.
        EXPECT_LE(s.render.width * s.render.height, 1024 * 1024);
        // And the dump of each reads back to the same scene.
        test::expectSameScene(s, parseScene(sceneToJson(s), file, {}));
    } catch (const SceneError& e) {
        std::error_code ec;
        if (e.onlyMissingFiles() && !fs::is_directory(assetRoot(), ec))
            GTEST_SKIP() << "shared asset root " << assetRoot() << " is absent; missing:\n" << e.what();
        FAIL() << e.what();
    }
}

std::string exampleSceneName(const ::testing::TestParamInfo<std::string>& p) {
    std::string n = p.param;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
}
INSTANTIATE_TEST_SUITE_P(Scenes, ExampleSceneTest, ::testing::ValuesIn(exampleScenes()), exampleSceneName);

TEST(ExampleScenes, TheDocumentedOnesExist) {
    const auto names = exampleScenes();
    for (const char* required : {"sphere-grid", "damaged-helmet", "normal-tangent", "alpha-modes",
                                 "lights", "material-override", "cubemap", "furnace"})
        EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
}

TEST(ExampleScenes, SphereGridIsTheDefaultScene) {
    const Scene s = loadSceneFile(fs::path(PBR_SOURCE_DIR) / "scenes" / "sphere-grid.json", {});
    test::expectSameScene(s, defaultScene());
}

TEST(ExampleScenes, FurnaceIsAWhiteFurnace) {
    try {
        const Scene s = loadSceneFile(fs::path(PBR_SOURCE_DIR) / "scenes" / "furnace.json", {});
        EXPECT_EQ(s.environment.kind, EnvironmentKind::Uniform);
        EXPECT_EQ(s.environment.color, glm::vec3(1.0f));
        EXPECT_EQ(s.render.ambient, 0.0f);
        EXPECT_TRUE(s.lights.empty());
        EXPECT_FALSE(s.render.useGltfLights);
    } catch (const SceneError& e) {
        FAIL() << e.what();
    }
}

// Every ```json block in docs/scene-format.md is a valid scene; only files the reader would
// supply (or absent shared assets) may be missing.
TEST(ExampleScenes, DocumentationExamplesParse) {
    const fs::path doc = fs::path(PBR_SOURCE_DIR) / "docs" / "scene-format.md";
    std::ifstream in(doc);
    ASSERT_TRUE(in) << doc;
    std::stringstream text;
    text << in.rdbuf();
    const std::string md = text.str();
    int blocks = 0;
    for (size_t at = md.find("```json\n"); at != std::string::npos; at = md.find("```json\n", at)) {
        const size_t start = at + 8, end = md.find("```", start);
        ASSERT_NE(end, std::string::npos);
        const std::string block = md.substr(start, end - start);
        at = end + 3;
        ++blocks;
        SCOPED_TRACE(block);
        nlohmann::json j;
        ASSERT_NO_THROW(j = nlohmann::json::parse(block));
        try {
            parseScene(j, doc, {});
        } catch (const SceneError& e) {
            EXPECT_TRUE(e.onlyMissingFiles()) << e.what();
        }
    }
    EXPECT_GE(blocks, 14);  // as many as the document has today
}

}  // namespace
}  // namespace pbr
