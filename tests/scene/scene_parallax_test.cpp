// Parallax occlusion mapping's scene keys: the material overrides heightTexture and heightScale,
// models[].parallax and render.parallax — parsed, validated with located errors, dumped, reached
// by --set, and applied when the scene is loaded (the height slot and its tangent frame).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "image/image_io.h"
#include "scene/loaded_scene.h"
#include "scene/scene_json.h"
#include "scene_compare.h"
#include "scene_test_util.h"

namespace pbr {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A scene file in `dir` with a grey height map beside it: the built-in plane, its material
// overridden with `material` (JSON members), the model given `modelKeys`.
fs::path parallaxTestSceneFile(const fs::path& dir, const std::string& material,
                               const std::string& modelKeys = "",
                               const std::string& render = "{}") {
    Image height(4, 4, 4);
    std::fill(height.pixels.begin(), height.pixels.end(), 1.0f);
    writePng(dir / "tex" / "height.png", height, {}, {0.0f, ToneMapper::None});
    return test::writeFile(dir / "s.json", R"({"version": 1, "models": [{"builtin": "plane", )" +
                                               modelKeys + R"("materials": {"plane": {)" +
                                               material + R"(}}}], "render": )" + render + "}");
}

TEST(SceneParallax, KeysParseDumpAndReadBack) {
    test::TempDir dir;
    const fs::path file =
        parallaxTestSceneFile(dir.path, R"("heightTexture": "tex/height.png", "heightScale": 0.05)",
                              R"("parallax": false, )", R"({"parallax": false})");
    const Scene first = loadSceneFile(file, {});
    ASSERT_EQ(first.models[0].materials.size(), 1u);
    const MaterialOverride& m = first.models[0].materials[0];
    EXPECT_EQ(m.heightTexture, dir.path / "tex" / "height.png") << "relative to the scene file";
    EXPECT_EQ(m.heightScale, 0.05f);
    EXPECT_FALSE(first.models[0].parallax);
    EXPECT_FALSE(first.render.parallax);
    const json dumped = sceneToJson(first);
    EXPECT_EQ(dumped["models"][0]["materials"]["plane"]["heightScale"].get<float>(), 0.05f);
    EXPECT_EQ(dumped["models"][0]["materials"]["plane"]["heightTexture"],
              (dir.path / "tex" / "height.png").string());
    EXPECT_EQ(dumped["models"][0]["parallax"], false);
    EXPECT_EQ(dumped["render"]["parallax"], false);
    const Scene second = parseScene(dumped, file, {});
    test::expectSameScene(first, second);
    EXPECT_EQ(sceneToJson(second), dumped);
    // The defaults: on, and not written out.
    const json plain =
        sceneToJson(loadSceneFile(parallaxTestSceneFile(dir.path, R"("roughness": 0.5)"), {}));
    EXPECT_FALSE(plain["models"][0].contains("parallax"));
    EXPECT_FALSE(plain["render"].contains("parallax"));
}

TEST(SceneParallax, BadValuesNameTheFileAndPointer) {
    test::TempDir dir;
    const fs::path file =
        parallaxTestSceneFile(dir.path, R"("heightScale": -0.1, "heightTexture": "tex/none.png")",
                              R"("parallax": "no", )", R"({"parallax": 1})");
    const std::string msg = test::sceneErrorOf([&] { loadSceneFile(file, {}); });
    EXPECT_THAT(msg, HasSubstr(file.string() + ":/models/0/materials/plane/heightScale: "));
    EXPECT_THAT(msg, HasSubstr(file.string() + ":/models/0/materials/plane/heightTexture: "));
    EXPECT_THAT(msg, HasSubstr("none.png"));
    EXPECT_THAT(msg, HasSubstr(file.string() + ":/models/0/parallax: "));
    EXPECT_THAT(msg, HasSubstr(file.string() + ":/render/parallax: "));
}

TEST(SceneParallax, SetReachesTheOverrides) {
    test::TempDir dir;
    const fs::path file = parallaxTestSceneFile(dir.path, R"("heightTexture": "tex/height.png")");
    SceneLoadOptions options;
    options.sets = {"models[0].materials.plane.heightScale=0.125", "models[0].parallax=false",
                    "render.parallax=false"};
    const Scene s = loadSceneFile(file, options);
    EXPECT_EQ(s.models[0].materials[0].heightScale, 0.125f);
    EXPECT_FALSE(s.models[0].parallax);
    EXPECT_FALSE(s.render.parallax);
    options.sets = {"models[0].materials.plane.heightScale=-1"};
    EXPECT_THAT(test::sceneErrorOf([&] { loadSceneFile(file, options); }),
                HasSubstr("--set 1 'models[0].materials.plane.heightScale=-1': "
                          "/models/0/materials/plane/heightScale: "));
}

TEST(SceneParallax, LoadingAddsTheHeightSlotUnlessTheModelSwitchesItOff) {
    test::TempDir dir;
    RenderStats stats;
    const auto loadedMaterial = [&](const std::string& modelKeys) {
        const Scene scene = loadSceneFile(
            parallaxTestSceneFile(
                dir.path, R"("heightTexture": "tex/height.png", "heightScale": 0.03)", modelKeys),
            {});
        return loadScene(scene, stats).models[0].model.materials[0];
    };
    const Material on = loadedMaterial("");
    ASSERT_TRUE(on.height.texture.present());
    EXPECT_EQ(on.height.scale, 0.03f);
    EXPECT_EQ(on.height.texture.texCoord, 0);
    EXPECT_FALSE(loadedMaterial(R"("parallax": false, )").height.texture.present());
    // Without an override the scale keeps its documented default.
    EXPECT_EQ(Material{}.height.scale, 0.02f);
}

}  // namespace
}  // namespace pbr
