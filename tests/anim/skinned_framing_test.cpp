// The automatic camera's framing of an animated skinned model covers every frame's deformed
// mesh: FrameEvaluator computes it on a stripped copy of the models (its probe), which must keep
// what posing a skin needs (vertices, influences, skins).
#include <gtest/gtest.h>

#include "anim/frame_scene.h"
#include "assets/asset_root.h"

namespace pbr::anim {
namespace {

TEST(SkinnedFraming, CoversEveryPosedFrame) {
    REQUIRE_ASSETS();
    Scene scene;
    ModelDesc model;
    model.path = test::assetRoot() / "models" / "SimpleSkin" / "glTF" / "SimpleSkin.gltf";
    scene.models.push_back(model);
    scene.animation.present = true;
    scene.animation.gltf.push_back(GltfAnimationRef{});
    RenderStats stats;
    LoadedScene loaded = loadScene(scene, stats);
    const glm::vec3 restLo = loaded.models[0].model.boundsMin(),
                    restHi = loaded.models[0].model.boundsMax();
    const FrameEvaluator frames(loaded);
    const Bounds framing = frames.framing();
    glm::vec3 lo = restLo, hi = restHi;
    for (int f = 0; f < frames.frameCount(); ++f) {
        frames.apply(loaded, f);
        lo = glm::min(lo, loaded.models[0].model.boundsMin());
        hi = glm::max(hi, loaded.models[0].model.boundsMax());
    }
    // SimpleSkin bends its upper half sideways: the frames reach well beyond the rest pose.
    EXPECT_GT(glm::length(lo - restLo) + glm::length(hi - restHi), 0.2f);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(framing.lo[c], lo[c], 1e-4f) << "axis " << c;
        EXPECT_NEAR(framing.hi[c], hi[c], 1e-4f) << "axis " << c;
    }
}

}  // namespace
}  // namespace pbr::anim
