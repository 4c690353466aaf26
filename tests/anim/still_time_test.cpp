// animation.time: a still at a time in seconds is the frame of the sequence at that time (glTF
// clips at t, tracks and turntables at frame t · fps), validated, settable with --set and dumped.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "anim/frame_scene.h"
#include "anim_test_util.h"
#include "scene/scene_json.h"

namespace pbr::anim {
namespace {

using nlohmann::json;

// The animated triangle's "move" clip (x: 0 → 2 over 1 s), a models turntable over 20 frames and
// a track on the camera's field of view, at 10 fps; `time` appended to the animation block.
std::string timedScene(const std::filesystem::path& gltf, const std::string& time = "") {
    return R"({"version": 1, "models": [{"path": ")" + gltf.string() + R"("}],
        "animation": {"fps": 10, "frames": 20, "turntable": {"rotate": "models", "degrees": 90},
                      "gltf": {"animation": "move"},
                      "tracks": [{"path": "camera.fov", "keys": [[0, 30], [10, 50]]}])" +
           (time.empty() ? "" : ", \"time\": " + time) + "}}";
}

LoadedScene loadText(const std::string& text) {
    RenderStats stats;
    return loadScene(parseScene(json::parse(text), {}, {}), stats);
}

// The errors of loading scene file `text` (written beside `gltf`) with `sets`.
std::string timeError(const std::filesystem::path& gltf, const std::string& text,
                      const std::vector<std::string>& sets = {}) {
    const auto file = test::writeFile(gltf.parent_path(), "scene.json", text);
    SceneLoadOptions options;
    options.sets = sets;
    try {
        loadSceneFile(file, options);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(StillTime, AStillAtTimeTIsTheFrameAtT) {
    const auto gltf = test::writeAnimatedTriangle("clip.gltf");
    LoadedScene sequence = loadText(timedScene(gltf));
    const FrameEvaluator frames(sequence);
    EXPECT_EQ(frames.frameCount(), 20);
    frames.apply(sequence, 5);  // t = 0.5 s

    LoadedScene still = loadText(timedScene(gltf, "0.5"));
    const FrameEvaluator one(still);
    EXPECT_EQ(one.frameCount(), 1);
    one.apply(still, 0);

    EXPECT_FLOAT_EQ(still.models[0].model.instances[0].world[3][0],
                    1.0f);  // half of the 2 units moved
    EXPECT_EQ(still.models[0].model.instances[0].world,
              sequence.models[0].model.instances[0].world);
    EXPECT_EQ(still.models[0].transform, sequence.models[0].transform);  // the turntable's angle
    EXPECT_FLOAT_EQ(still.scene.camera.fovDeg, 40.0f);                   // the track half-way
    EXPECT_EQ(still.scene.camera.fovDeg, sequence.scene.camera.fovDeg);
    EXPECT_EQ(one.framing().lo, frames.framing().lo);  // framed over the whole sequence, as it is
    EXPECT_EQ(one.framing().hi, frames.framing().hi);
}

TEST(StillTime, FractionalFramesInterpolate) {
    const auto gltf = test::writeAnimatedTriangle("clip.gltf");
    LoadedScene still = loadText(timedScene(gltf, "0.25"));
    const FrameEvaluator one(still);
    one.apply(still, 0);
    EXPECT_FLOAT_EQ(still.models[0].model.instances[0].world[3][0], 0.5f);
    EXPECT_FLOAT_EQ(still.scene.camera.fovDeg, 35.0f);  // frame 2.5 of the 0 → 10 ramp
}

TEST(StillTime, BadTimesNameTheirJsonPath) {
    const auto gltf = test::writeAnimatedTriangle("clip.gltf");
    std::string e = timeError(gltf, timedScene(gltf, "-1"));
    EXPECT_NE(e.find("/animation/time"), std::string::npos) << e;
    e = timeError(gltf, timedScene(gltf, "\"noon\""));
    EXPECT_NE(e.find("/animation/time"), std::string::npos) << e;
    e = timeError(gltf, timedScene(gltf), {"animation.time=-0.5"});
    EXPECT_NE(e.find("--set 1 'animation.time=-0.5': /animation/time"), std::string::npos) << e;
    e = timeError(gltf, timedScene(gltf), {"animation.time=1e999"});
    EXPECT_NE(e.find("animation.time"), std::string::npos) << e;
    // Nothing to pose: an error rather than a silent rest pose.
    e = timeError(gltf, R"({"version": 1, "models": [{"path": ")" + gltf.string() +
                            R"("}], "animation": {"time": 1}})");
    EXPECT_NE(e.find("/animation/time"), std::string::npos) << e;
    EXPECT_NE(e.find("add 'gltf'"), std::string::npos) << e;
}

TEST(StillTime, SetAndDumpCarryTheTime) {
    const auto gltf = test::writeAnimatedTriangle("clip.gltf");
    const auto file = test::writeFile(gltf.parent_path(), "scene.json", timedScene(gltf));
    SceneLoadOptions options;
    options.sets = {"animation.time=0.75"};
    const Scene scene = loadSceneFile(file, options);
    ASSERT_TRUE(scene.animation.time.has_value());
    EXPECT_FLOAT_EQ(*scene.animation.time, 0.75f);
    const json dumped = sceneToJson(scene);
    EXPECT_EQ(dumped["animation"]["time"], 0.75);
    const Scene again = parseScene(dumped, file, {});
    EXPECT_EQ(again.animation.time, scene.animation.time);
    EXPECT_EQ(sceneToJson(again), dumped);
    EXPECT_FALSE(
        sceneToJson(parseScene(json::parse(timedScene(gltf)), {}, {}))["animation"].contains(
            "time"));
}

}  // namespace
}  // namespace pbr::anim
