// Frames of animated scenes: turntables, tracks and glTF clips evaluated without a device, and
// the animation block's validation errors.
#include "anim/frame_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "anim_test_util.h"
#include "scene/camera.h"
#include "scene/scene_json.h"

namespace pbr::anim {
namespace {

using nlohmann::json;

Scene parse(const std::string& text) {
    return parseScene(json::parse(text), {}, {});
}

LoadedScene load(const Scene& scene) {
    RenderStats stats;
    return loadScene(scene, stats);
}

std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(FrameScene, CameraTurntableOrbitsAboutTheTargetFromPlusZTowardPlusX) {
    const Scene scene = parse(R"({"version": 1, "models": [{"builtin": "sphere"}],
        "camera": {"position": [0, 1, 4], "target": [0, 1, 0]},
        "animation": {"frames": 72, "turntable": "camera"}})");
    LoadedScene loaded = load(scene);
    const FrameEvaluator eval(loaded);
    EXPECT_EQ(eval.frameCount(), 72);
    for (int frame : {0, 18, 36, 45}) {
        eval.apply(loaded, frame);
        const float angle = glm::radians(5.0f * float(frame));  // 360° over 72 frames
        const glm::vec3 eye = computeCamera(loaded, 1.0f).position;
        EXPECT_NEAR(eye.x, 4.0f * std::sin(angle), 1e-5f) << frame;
        EXPECT_NEAR(eye.y, 1.0f, 1e-5f) << frame;
        EXPECT_NEAR(eye.z, 4.0f * std::cos(angle), 1e-5f) << frame;
    }
}

TEST(FrameScene, AutomaticCameraTurntableKeepsItsRadius) {
    const Scene scene = parse(R"({"version": 1, "models": [{"builtin": "sphere"}],
        "animation": {"frames": 4, "turntable": {"rotate": "camera", "degrees": 90}}})");
    LoadedScene loaded = load(scene);
    const glm::vec3 still = computeCamera(loaded, 1.0f).position;
    const FrameEvaluator eval(loaded);
    eval.apply(loaded, 2);  // 45°
    const glm::vec3 eye = computeCamera(loaded, 1.0f).position;
    EXPECT_NEAR(glm::length(eye), glm::length(still), 1e-4f);
    EXPECT_NEAR(eye.y, still.y, 1e-5f);
    EXPECT_NEAR(eye.x, eye.z, 1e-4f);  // 45° between +Z and +X
}

TEST(FrameScene, EnvironmentAndModelTurntables) {
    LoadedScene env = load(parse(R"({"version": 1, "models": [{"builtin": "sphere"}],
        "environment": {"type": "sky", "rotation": 10},
        "animation": {"frames": 10, "turntable": {"rotate": "environment", "degrees": 180}}})"));
    const FrameEvaluator envEval(env);
    EXPECT_FLOAT_EQ(envEval.sceneAt(5).environment.rotationDeg, 100.0f);
    EXPECT_FLOAT_EQ(envEval.sceneAt(0).environment.rotationDeg, 10.0f);

    LoadedScene spin = load(parse(R"({"version": 1,
        "models": [{"builtin": "sphere", "transform": {"translation": [3, 0, 0]}}],
        "animation": {"frames": 4, "turntable": {"rotate": "models"}}})"));
    const FrameEvaluator spinEval(spin);
    spinEval.apply(spin, 1);  // 90° about the vertical axis through the model's own centre
    EXPECT_NEAR(spin.models[0].transform[3][0], 3.0f, 1e-5f);
    EXPECT_NEAR(spin.models[0].transform[0][2], -1.0f, 1e-5f);  // +X turned to −Z
}

TEST(FrameScene, TracksSetValuesByTheirSetPaths) {
    LoadedScene loaded = load(parse(R"({"version": 1, "models": [{"builtin": "sphere-grid"}],
        "lights": [{"position": [0, 3, 3]}],
        "animation": {"frames": 11, "tracks": [
          {"path": "models[0].materials[\"*\"].roughness", "keys": [[0, 0], [10, 1]]},
          {"path": "lights[0].position", "interpolation": "step", "keys": [[0, [0, 3, 3]], {"frame": 5, "value": [1, 2, 3]}]},
          {"path": "camera.fov", "keys": [{"time": 0, "value": 30}, {"time": 0.25, "value": 60}]}]}})"));
    const FrameEvaluator eval(loaded);
    eval.apply(loaded, 3);
    for (const Material& m : loaded.models[0].model.materials)
        EXPECT_FLOAT_EQ(m.roughnessFactor, 0.3f);
    EXPECT_EQ(loaded.scene.lights[0].position, glm::vec3(0, 3, 3));
    EXPECT_FLOAT_EQ(loaded.scene.camera.fovDeg,
                    30.0f + 30.0f * 3.0f / 6.0f);  // 0.25 s at 24 fps = frame 6
    eval.apply(loaded, 7);
    EXPECT_EQ(loaded.scene.lights[0].position, glm::vec3(1, 2, 3));
    EXPECT_FLOAT_EQ(loaded.scene.camera.fovDeg, 60.0f);
}

TEST(FrameScene, AFrameDependsOnlyOnItsNumber) {
    const Scene scene = parse(R"({"version": 1, "models": [{"builtin": "sphere-grid"}],
        "animation": {"frames": 20, "turntable": {"rotate": "models"},
                      "tracks": [{"path": "models[0].materials.m2_r2.metallic", "interpolation": "smooth",
                                  "keys": [[0, 0], [7, 1], [19, 0.2]]}]}})");
    LoadedScene fresh = load(scene);
    const FrameEvaluator eval(fresh);
    eval.apply(fresh, 12);
    LoadedScene walked = load(scene);
    for (int f : {3, 19, 0, 7}) eval.apply(walked, f);
    eval.apply(walked, 12);
    EXPECT_EQ(walked.models[0].transform, fresh.models[0].transform);
    for (size_t i = 0; i < fresh.models[0].model.materials.size(); ++i)
        EXPECT_EQ(walked.models[0].model.materials[i].metallicFactor,
                  fresh.models[0].model.materials[i].metallicFactor);
    EXPECT_EQ(sceneToJson(walked.scene), sceneToJson(fresh.scene));
}

TEST(FrameScene, GltfClipsPoseNodesAndSetTheLength) {
    const auto file = test::writeAnimatedTriangle("clip.gltf");
    LoadedScene loaded =
        load(parse(R"({"version": 1, "models": [{"path": ")" + file.string() + R"("}],
        "animation": {"fps": 10, "gltf": {"animation": "move"}}})"));
    const FrameEvaluator eval(loaded);
    EXPECT_EQ(eval.frameCount(), 11);  // 1 s at 10 fps, both ends
    eval.apply(loaded, 5);
    EXPECT_NEAR(loaded.models[0].model.instances[0].world[3][0], 1.0f, 1e-6f);
    // The framing covers every frame: the triangle spans x in [0, 3] over the clip.
    EXPECT_NEAR(eval.framing().lo.x, 0.0f, 1e-6f);
    EXPECT_NEAR(eval.framing().hi.x, 3.0f, 1e-6f);

    LoadedScene wrong =
        load(parse(R"({"version": 1, "models": [{"path": ")" + file.string() + R"("}],
        "animation": {"gltf": {"animation": "jump"}}})"));
    try {
        FrameEvaluator bad(wrong);
        FAIL() << "unknown clip accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/animation/gltf"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'move'"), std::string::npos) << e.what();
    }
}

TEST(AnimationBlock, BadTracksAreErrorsWithJsonPointers) {
    const std::string base = R"({"version": 1, "models": [{"builtin": "sphere"}], "animation": )";
    std::string e = errorOf(
        base +
        R"({"frames": 10, "tracks": [{"path": "models[0].materials.m0_r0.roughness", "keys": [[0, 0], [9, 2]]}]}})");
    EXPECT_NE(e.find("/animation/tracks/0/keys/1"), std::string::npos) << e;
    EXPECT_NE(e.find("out of range"), std::string::npos) << e;
    e = errorOf(base +
                R"({"frames": 10, "tracks": [{"path": "camera.fov", "keys": [[0, "wide"]]}]}})");
    EXPECT_NE(e.find("/animation/tracks/0/keys/0/1"), std::string::npos) << e;
    e = errorOf(
        base + R"({"frames": 10, "tracks": [{"path": "lights[3].intensity", "keys": [[0, 1]]}]}})");
    EXPECT_NE(e.find("/animation/tracks/0/path"), std::string::npos) << e;
    e = errorOf(
        base +
        R"({"frames": 10, "tracks": [{"path": "camera.fov", "keys": [[0, 30], [0, 40]]}]}})");
    EXPECT_NE(e.find("two keys at frame"), std::string::npos) << e;
    e = errorOf(
        base +
        R"({"frames": 10, "tracks": [{"path": "camera.fov", "keys": [[0, 30], [5, [1, 2]]]}]}})");
    EXPECT_NE(e.find("/animation/tracks/0/keys/1"), std::string::npos) << e;
    e = errorOf(base + R"({"turntable": "camera"}})");
    EXPECT_NE(e.find("missing 'frames'"), std::string::npos) << e;
    e = errorOf(base + R"({"frames": 10, "turntable": "lights"}})");
    EXPECT_NE(e.find("/animation/turntable"), std::string::npos) << e;
    e = errorOf(base + R"({"frames": 10, "fps": 0, "spin": 1}})");
    EXPECT_NE(e.find("/animation/fps"), std::string::npos) << e;
    EXPECT_NE(e.find("/animation/spin"), std::string::npos) << e;
    e = errorOf(base + R"({"gltf": {"model": 0}}})");
    EXPECT_NE(e.find("builtin"), std::string::npos) << e;
}

TEST(AnimationBlock, DumpReadsBackTheSameFrames) {
    const Scene scene = parse(R"({"version": 1, "models": [{"builtin": "sphere"}],
        "animation": {"frames": 8, "fps": 12, "turntable": {"rotate": "environment", "degrees": 45},
                      "tracks": [{"path": "camera.fov", "interpolation": "ease", "keys": [[0, 30], [7, 50]]}]}})");
    const Scene again = parseScene(sceneToJson(scene), {}, {});
    EXPECT_EQ(sceneToJson(again), sceneToJson(scene));
    LoadedScene a = load(scene), b = load(again);
    const FrameEvaluator ea(a), eb(b);
    EXPECT_EQ(sceneToJson(ea.sceneAt(3)), sceneToJson(eb.sceneAt(3)));
}

}  // namespace
}  // namespace pbr::anim
