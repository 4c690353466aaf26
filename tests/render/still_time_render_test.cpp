// A still at animation.time t renders the same pixels, bit for bit, as frame t · fps of the
// sequence: the clip pose, the turntable and the tracks are all evaluated at the same point.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "anim/anim_test_util.h"
#include "anim/frame_scene.h"
#include "render_test_util.h"
#include "scene/scene_json.h"

namespace {

using namespace pbr::test;

pbr::Image renderFrame(const std::string& sceneText, int frame) {
    pbr::RenderStats stats;
    pbr::LoadedScene loaded =
        pbr::loadScene(pbr::parseScene(nlohmann::json::parse(sceneText), {}, {}), stats);
    const pbr::anim::FrameEvaluator frames(loaded);
    frames.apply(loaded, frame);
    return sharedRenderer().render(loaded, stats);
}

TEST(StillTimeRender, StillAtTimeIsBitIdenticalToTheSequenceFrame) {
    const auto gltf = writeAnimatedTriangle("clip.gltf");
    auto scene = [&](const std::string& time) {
        return R"({"version": 1, "models": [{"path": ")" + gltf.string() + R"("}],
            "lights": [{"type": "directional", "direction": [0, -0.5, -1], "intensity": 2}],
            "render": {"width": 48, "height": 48, "msaa": 1},
            "animation": {"fps": 8, "frames": 16, "turntable": {"rotate": "camera", "degrees": 60},
                          "gltf": {"model": 0, "animation": "all"},
                          "tracks": [{"path": "lights[0].intensity", "keys": [[0, 1], [15, 4]]}])" +
               time + "}}";
    };
    const pbr::Image frame6 = renderFrame(scene(""), 6);  // t = 0.75 s
    const pbr::Image still = renderFrame(scene(", \"time\": 0.75"), 0);
    ASSERT_GT(coveredPixels(frame6), 20) << "an empty frame would match an empty frame";
    EXPECT_TRUE(bitIdentical(still, frame6));
    // And the time matters: frame 5 differs.
    EXPECT_FALSE(bitIdentical(renderFrame(scene(""), 5), frame6));
}

}  // namespace
