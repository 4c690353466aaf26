// Model files in a scene: the loader is picked by extension, and an extension no loader reads,
// or a glTF-only key on another format, is an error at the model's JSON path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/scene_json.h"
#include "scene_test_util.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;

TEST(SceneModelFormats, UnknownExtensionIsAnErrorAtThePath) {
    test::TempDir dir;
    test::writeFile(dir.path / "mesh.3ds", "x");
    const auto file =
        test::writeFile(dir.path / "s.json", R"({"version": 1, "models": [{"path": "mesh.3ds"}]})");
    const std::string msg = test::sceneErrorOf([&] { loadSceneFile(file, {}); });
    EXPECT_THAT(msg, HasSubstr(file.string() + ":/models/0/path: unsupported model format '.3ds'"));
    EXPECT_THAT(msg, HasSubstr(".obj, .fbx, .ply, .stl, .dae"));
}

TEST(SceneModelFormats, OtherFormatsLoadAndRefuseGltfOnlyKeys) {
    test::TempDir dir;
    test::writeFile(dir.path / "m.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const auto ok =
        test::writeFile(dir.path / "ok.json", R"({"version": 1, "models": [{"path": "m.OBJ"}]})");
    EXPECT_EQ(loadSceneFile(ok, {}).models.at(0).path.filename(), "m.OBJ");
    const auto bad = test::writeFile(
        dir.path / "bad.json",
        R"({"version": 1, "models": [{"path": "m.OBJ", "scene": 1, "variant": "red"}]})");
    const std::string msg = test::sceneErrorOf([&] { loadSceneFile(bad, {}); });
    EXPECT_THAT(
        msg,
        HasSubstr(
            bad.string() +
            ":/models/0/scene: 'scene' picks one of a glTF file's scenes; m.OBJ is OBJ, not glTF"));
    EXPECT_THAT(
        msg, HasSubstr(
                 "/models/0/variant: 'variant' picks one of a glTF file's KHR_materials_variants"));
}

}  // namespace
}  // namespace pbr
