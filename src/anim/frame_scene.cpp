#include "anim/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "anim/keyframes.h"
#include "core/error.h"
#include "scene/scene_diagnostics.h"
#include "scene/scene_json.h"

namespace pbr::anim {
namespace {

std::string clipList(const Model& model) {
    std::string names;
    for (size_t i = 0; i < model.animations.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) + " '" + model.animations[i].name + "'";
    return model.animations.empty() ? "it has no animations" : "animations: " + names;
}

std::vector<const Animation*> resolveClips(const GltfAnimationRef& ref, const Model& model) {
    std::vector<const Animation*> clips;
    if (ref.name) {
        for (const Animation& a : model.animations)
            if (a.name == *ref.name) clips.push_back(&a);
    } else if (ref.index) {
        if (size_t(*ref.index) < model.animations.size())
            clips.push_back(&model.animations[size_t(*ref.index)]);
    } else {
        for (const Animation& a : model.animations) clips.push_back(&a);
    }
    if (clips.empty() && (ref.name || ref.index || model.animations.empty()))
        throw InputError(ref.where, "no such animation in " + model.source.string() + " (" +
                                        clipList(model) + ")");
    return clips;
}

void include(Bounds& b, const LoadedScene& scene) {
    glm::vec3 lo, hi;
    if (!sceneBounds(scene, lo, hi)) return;
    b.lo = glm::min(b.lo, lo);
    b.hi = glm::max(b.hi, hi);
}

// The texture replacements of a model's overrides (what is uploaded), keyed by material.
std::vector<std::string> textureOverrides(const ModelDesc& desc) {
    std::vector<std::string> out;
    for (const MaterialOverride& m : desc.materials) {
        std::string t;
        for (const auto& [key, slot] : MaterialOverride::textureOverrides(m))
            t += "|" + (*slot ? (*slot)->string() : std::string());
        if (t.find_first_not_of('|') != std::string::npos)
            out.push_back(m.name.value_or("") + "#" + std::to_string(m.index.value_or(-1)) + t);
    }
    return out;
}

// Same models from the same files with the same textures: what a frame may not change.
void checkSameStructure(const Scene& base, const Scene& frame, int frameNumber) {
    auto fail = [&](const std::string& what) {
        throw InputError(
            displayName(base.sourceFile) + ":/animation/tracks",
            "frame " + std::to_string(frameNumber) + ": a track changes " + what +
                ", which an animation cannot change (only numeric values are animated)");
    };
    if (frame.models.size() != base.models.size()) fail("the number of models");
    for (size_t i = 0; i < base.models.size(); ++i) {
        const ModelDesc &a = base.models[i], &b = frame.models[i];
        if (a.path != b.path || a.builtin != b.builtin)
            fail("models[" + std::to_string(i) + "]'s file");
        if (a.visible != b.visible) fail("models[" + std::to_string(i) + "].visible");
        if (textureOverrides(a) != textureOverrides(b))
            fail("a texture override of models[" + std::to_string(i) + "]");
    }
}

}  // namespace

FrameEvaluator::FrameEvaluator(const LoadedScene& rest) : base_(rest.scene) {
    const AnimationDesc& a = base_.animation;
    animated_ = a.present && (a.turntable || !a.tracks.empty() || !a.gltf.empty());
    fps_ = a.fps;
    if (a.turntable && a.turntable->subject == TurntableSubject::Camera &&
        base_.camera.mode == CameraMode::Gltf)
        throw InputError(
            displayName(base_.sourceFile) + ":/animation/turntable",
            "a camera turntable needs a look-at or automatic camera, not a glTF camera "
            "(spin the models instead: \"rotate\": \"models\")");
    float duration = 0.0f;
    for (const PlacedModel& placed : rest.models) {
        models_.push_back(&placed.model);
        rest_.push_back({placed.model.materials,
                         placed.model.instances,
                         placed.model.cameras,
                         placed.model.lights,
                         {}});
    }
    for (const GltfAnimationRef& ref : a.gltf) {
        for (const Animation* clip : resolveClips(ref, rest.models[size_t(ref.model)].model)) {
            rest_[size_t(ref.model)].clips.push_back(clip);
            duration = std::max(duration, clip->duration);
        }
    }
    sequenceFrames_ = a.frames          ? *a.frames
                      : !a.gltf.empty() ? int(std::floor(duration * fps_ + 1e-3f)) + 1
                                        : 1;
    frameCount_ = a.time ? 1 : sequenceFrames_;

    // Framing: the rest pose, and each frame of the clips (cheap: CPU matrices on node bounds;
    // skinned and morphed meshes are deformed on the CPU for their bounds, assets/deform.h).
    framing_ = {glm::vec3(std::numeric_limits<float>::max()),
                glm::vec3(-std::numeric_limits<float>::max())};
    if (rest.framing) framing_ = *rest.framing;
    include(framing_, rest);
    if (!a.gltf.empty()) {
        LoadedScene
            probe;  // models without images or geometry copies: bounds need only primitives' boxes
        probe.scene = base_;
        for (const PlacedModel& placed : rest.models) {
            PlacedModel p;
            p.visible = placed.visible;
            p.transform = placed.transform;
            p.model.meshes.reserve(placed.model.meshes.size());
            for (const Mesh& mesh : placed.model.meshes) {
                Mesh box;
                box.weights = mesh.weights;
                for (const Primitive& prim : mesh.primitives) {
                    Primitive b;
                    b.boundsMin = prim.boundsMin, b.boundsMax = prim.boundsMax;
                    if (prim.deformable()) {  // posed bounds deform the vertices themselves
                        b.vertices = prim.vertices;
                        b.skin = prim.skin;
                        b.targets = prim.targets;
                    }
                    box.primitives.push_back(std::move(b));
                }
                p.model.meshes.push_back(std::move(box));
            }
            p.model.instances = placed.model.instances;
            p.model.nodes = placed.model.nodes;
            p.model.skins = placed.model.skins;
            probe.models.push_back(std::move(p));
        }
        for (int f = 0; f < sequenceFrames_; ++f) {  // a still frames as its sequence does
            for (size_t i = 0; i < probe.models.size(); ++i)
                if (!rest_[i].clips.empty())
                    poseModel(probe.models[i], rest_[i], *models_[i], float(f) / fps_);
            include(framing_, probe);
        }
    }
    if (framing_.lo.x > framing_.hi.x) framing_ = {};
}

float FrameEvaluator::framePosition(int frame) const {
    return base_.animation.time ? *base_.animation.time * fps_ : float(frame);
}

float FrameEvaluator::clipTime(int frame) const {
    return base_.animation.time ? *base_.animation.time : float(frame) / fps_;
}

Scene FrameEvaluator::sceneAt(int frame) const {
    const AnimationDesc& a = base_.animation;
    Scene scene = base_;
    if (!a.tracks.empty()) {
        nlohmann::json doc = *a.document;
        for (const TrackDesc& track : a.tracks)
            applySetOverride(
                doc, track.path + "=" +
                         trackValueJson(track, sampleTrack(track, framePosition(frame))).dump());
        SceneLoadOptions options;
        options.searchPaths = a.searchPaths;
        try {
            scene = parseScene(doc, base_.sourceFile, options);
        } catch (const SceneError& e) {
            std::vector<SceneProblem> problems = e.problems();
            for (SceneProblem& p : problems)
                p.message =
                    "at frame " + std::to_string(frame) + " (animation tracks): " + p.message;
            throw SceneError(problems);
        }
        scene.animation = a;
        checkSameStructure(base_, scene, frame);
    }
    if (a.turntable && sequenceFrames_ > 0) {
        const float angle = a.turntable->degrees * framePosition(frame) / float(sequenceFrames_);
        if (a.turntable->subject == TurntableSubject::Camera) scene.camera.orbitDeg += angle;
        if (a.turntable->subject == TurntableSubject::Environment)
            scene.environment.rotationDeg += angle;
    }
    return scene;
}

void FrameEvaluator::poseModel(PlacedModel& placed, const RestModel& rest, const Model& model,
                               float time) const {
    NodePose pose = restPose(model);
    for (const Animation* clip : rest.clips) applyAnimation(*clip, time, pose);
    placed.model.instances = rest.instances;
    placed.model.cameras = rest.cameras;
    placed.model.lights = rest.lights;
    placeByNodes(placed.model, worldMatrices(model, pose), &pose);
}

void FrameEvaluator::apply(LoadedScene& loaded, int frame) const {
    PBR_CHECK(loaded.models.size() == rest_.size(), "FrameEvaluator applied to another scene");
    loaded.scene = sceneAt(frame);
    loaded.framing = framing_;
    const AnimationDesc& a = base_.animation;
    const bool spin = a.turntable && a.turntable->subject == TurntableSubject::Models;
    const float spinDeg =
        spin ? a.turntable->degrees * framePosition(frame) / float(sequenceFrames_) : 0.0f;
    const glm::vec3 centre = (framing_.lo + framing_.hi) * 0.5f;
    const glm::mat4 spinMatrix =
        glm::translate(glm::mat4(1.0f), centre) *
        glm::rotate(glm::mat4(1.0f), glm::radians(spinDeg), glm::vec3(0, 1, 0)) *
        glm::translate(glm::mat4(1.0f), -centre);
    for (size_t i = 0; i < loaded.models.size(); ++i) {
        PlacedModel& placed = loaded.models[i];
        const ModelDesc& desc = loaded.scene.models[i];
        placed.transform = desc.transform.toMatrix();
        if (spin) placed.transform = spinMatrix * placed.transform;
        placed.model.materials = rest_[i].materials;
        applyMaterialFactors(placed.model, desc.materials, loaded.scene.sourceFile);
        if (!rest_[i].clips.empty()) poseModel(placed, rest_[i], *models_[i], clipTime(frame));
    }
}

}  // namespace pbr::anim
