// One frame of an animated scene: the scene's values at that frame (tracks, turntable) and its
// models posed (glTF clips, spins, material factors), from the loaded rest state alone — so a
// frame's content depends only on the scene and the frame number, never on earlier frames.
#pragma once

#include <vector>

#include "anim/node_pose.h"
#include "scene/loaded_scene.h"

namespace pbr::anim {

class FrameEvaluator {
  public:
    // `rest` is the scene as loaded. Resolves glTF clip references (throws InputError naming
    // the animation entry), the frame count and the framing of the automatic camera.
    explicit FrameEvaluator(const LoadedScene& rest);

    // Frames to render: the sequence's, or 1 for a still at `animation.time`.
    int frameCount() const { return frameCount_; }
    float fps() const { return fps_; }
    bool animated() const { return animated_; }

    // The scene's values at `frame`: tracks applied to the document and validated, then the
    // turntable's camera orbit or environment rotation. Throws SceneError for a bad frame value.
    Scene sceneAt(int frame) const;

    // Makes `loaded` (the rest scene or an earlier frame of it) show `frame`: its Scene values,
    // model transforms, material factors and node poses. Geometry and textures are untouched, so
    // loaded.contentId stays valid. Throws InputError if a track changed the scene's structure.
    void apply(LoadedScene& loaded, int frame) const;

    // Bounds the automatic camera frames: the rest pose and every frame of the glTF clips.
    const Bounds& framing() const { return framing_; }

  private:
    struct RestModel {
        std::vector<Material> materials;
        std::vector<MeshInstance> instances;
        std::vector<Camera> cameras;
        std::vector<PunctualLight> lights;
        std::vector<const Animation*> clips;  // into the model (owned by the LoadedScene)
    };
    void poseModel(PlacedModel& placed, const RestModel& rest, const Model& model,
                   float time) const;

    // Where frame `frame` sits on the sequence's timeline, in (fractional) frames and in seconds:
    // the frame itself, or animation.time for a still.
    float framePosition(int frame) const;
    float clipTime(int frame) const;

    Scene base_;
    std::vector<RestModel> rest_;
    std::vector<Model const*> models_;
    int frameCount_ = 1;
    int sequenceFrames_ = 1;  // the sequence's length (a turntable turns over it), time or not
    float fps_ = 24.0f;
    bool animated_ = false;
    Bounds framing_;
};

}  // namespace pbr::anim
