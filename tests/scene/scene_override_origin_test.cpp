// Where a bad value came from: the file (FILE:/pointer), a --set (by number and text) or a flag
// that stands for a --set. Overrides that are not JSON where they look like JSON are errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/render_stats.h"
#include "scene/loaded_scene.h"
#include "scene/scene_json.h"
#include "scene_test_util.h"

namespace pbr {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

class OverrideOrigin : public ::testing::Test {
  protected:
    std::string errorOf(const std::string& sceneText, std::vector<std::string> sets,
                        std::vector<FlagOverride> flags = {}) {
        file_ = test::writeFile(dir_.path / "scene.json", sceneText);
        SceneLoadOptions options;
        options.sets = std::move(sets);
        options.flags = std::move(flags);
        return test::sceneErrorOf([&] { loadSceneFile(file_, options); });
    }
    test::TempDir dir_;
    fs::path file_;
};

constexpr const char* kCamera40 = R"({"version": 1, "camera": {"fov": 40}})";

TEST_F(OverrideOrigin, BadSetValueIsBlamedOnTheSetWithItsValue) {
    const std::string msg = errorOf(kCamera40, {"render.width=64", "camera.fov=abc"});
    EXPECT_THAT(
        msg,
        HasSubstr("--set 2 'camera.fov=abc': /camera/fov: expected a number, got string \"abc\""));
    EXPECT_THAT(msg, Not(HasSubstr(file_.string() + ":/camera/fov"))) << "the file says 40";
}

TEST_F(OverrideOrigin, BadFlagIsBlamedOnTheFlag) {
    const std::string msg =
        errorOf(kCamera40, {}, {{"--tonemap", "filmic", "render.tonemap=\"filmic\""}});
    EXPECT_THAT(msg, HasSubstr("--tonemap filmic: /render/tonemap: unknown tone mapper 'filmic'"));
    EXPECT_THAT(msg, Not(HasSubstr(file_.string())));
}

TEST_F(OverrideOrigin, FileValuesStayBlamedOnTheFile) {
    const std::string msg =
        errorOf(R"({"version": 1, "camera": {"fov": 400}})", {"render.width=64"});
    EXPECT_THAT(msg, HasSubstr(file_.string() + ":/camera/fov: value 400 out of range"));
}

TEST_F(OverrideOrigin, LaterOverrideReplacesTheBadOne) {
    file_ = test::writeFile(dir_.path / "scene.json", kCamera40);
    SceneLoadOptions options;
    options.sets = {"camera.fov=abc", "camera.fov=30"};
    EXPECT_EQ(loadSceneFile(file_, options).camera.fovDeg, 30.0f);
}

TEST_F(OverrideOrigin, ValuesInsideAnObjectSetByOneOverride) {
    const std::string msg = errorOf(kCamera40, {R"(camera={"fov": "wide"})"});
    EXPECT_THAT(msg,
                HasSubstr("--set 1 'camera={\"fov\": \"wide\"}': /camera/fov: expected a number"));
}

TEST_F(OverrideOrigin, ProblemOfAnObjectNamesTheOverridesInsideIt) {
    const std::string msg = errorOf(R"({"version": 1, "camera": {"position": [0, 0, 5]}})",
                                    {"camera.position=[0,0,0]"});
    EXPECT_THAT(msg,
                HasSubstr(file_.string() + ":/camera: camera position and target coincide "
                                           "(values set by --set 1 'camera.position=[0,0,0]')"));
}

TEST_F(OverrideOrigin, AppendedAndShiftedArrayElements) {
    const std::string lights =
        R"({"version": 1, "lights": [{"type": "point"}, {"type": "point"}]})";
    EXPECT_THAT(
        errorOf(lights, {R"(lights[+]={"type": "laser"})"}),
        HasSubstr("--set 1 'lights[+]={\"type\": \"laser\"}': /lights/2/type: unknown light type"));
    // Removing lights[0] moves the light --set 1 changed to index 0.
    EXPECT_THAT(
        errorOf(lights, {"lights[1].intensity=abc", "lights[0]=null"}),
        HasSubstr("--set 1 'lights[1].intensity=abc': /lights/0/intensity: expected a number"));
}

TEST_F(OverrideOrigin, MalformedJsonValueIsAnErrorNotAString) {
    for (const char* set : {"lights=[1,2", R"(camera={"fov": })", R"(render.tonemap="aces)"}) {
        const std::string msg = errorOf(kCamera40, {set});
        EXPECT_THAT(msg, HasSubstr("--set 1 '" + std::string(set) + "': value ")) << set;
        EXPECT_THAT(msg, HasSubstr("is not valid JSON")) << set;
        EXPECT_THAT(msg, Not(HasSubstr("json.exception"))) << msg;
    }
    // Plain words and paths are still strings.
    file_ = test::writeFile(dir_.path / "scene.json", kCamera40);
    SceneLoadOptions options;
    options.sets = {"render.tonemap=aces", "output=out/a b.png"};
    const Scene s = loadSceneFile(file_, options);
    EXPECT_EQ(s.render.toneMapper, ToneMapper::Aces);
    EXPECT_EQ(s.outputs.at(0).filename(), "a b.png");
}

TEST_F(OverrideOrigin, NumberOverflowIsLocatedInSetsAndFiles) {
    EXPECT_THAT(errorOf(kCamera40, {"ambient=1e999"}),
                HasSubstr("--set 1 'ambient=1e999': number '1e999' does not fit a double"));
    const std::string msg = errorOf("{\"version\": 1,\n \"lights\": [{\"intensity\": 1e999}]}", {});
    EXPECT_THAT(msg, HasSubstr(file_.string() +
                               ":/lights/0/intensity: number '1e999' does not fit a double"));
    EXPECT_THAT(msg, HasSubstr("line 2, column 27"));
    EXPECT_THAT(msg, Not(HasSubstr("json.exception")));
}

TEST_F(OverrideOrigin, MaterialOverrideFromASetIsBlamedOnItWhenTheModelLoads) {
    file_ = test::writeFile(dir_.path / "scene.json",
                            R"({"version": 1, "models": [{"builtin": "sphere"}]})");
    SceneLoadOptions options;
    options.sets = {"models[0].materials.Nope.roughness=0.5"};
    const Scene scene = loadSceneFile(file_, options);
    RenderStats stats;
    try {
        loadScene(scene, stats);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_THAT(
            e.what(),
            HasSubstr(
                "--set 1 'models[0].materials.Nope.roughness=0.5': /models/0/materials/Nope"));
    }
}

TEST(OverrideOriginText, NamesSetsByNumberAndFlagsByFlag) {
    EXPECT_EQ(setOrigin(0, "camera.fov=30"), "--set 1 'camera.fov=30'");
    EXPECT_EQ(flagOrigin({"--width", "64", "render.width=64"}), "--width 64");
    EXPECT_EQ(flagOrigin({"--tonemap", "a b", ""}), "--tonemap 'a b'");
}

}  // namespace
}  // namespace pbr
