// A scene with its models loaded and placed: the CPU-side input of a frame. Built without a
// device, so loading and framing are testable on their own.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "assets/model.h"
#include "core/render_stats.h"
#include "scene/scene.h"

namespace pbr {

struct PlacedModel {
    Model model;
    glm::mat4 transform{1.0f};  // scene transform applied on top of the glTF node hierarchy
    bool visible = true;        // invisible models draw nothing but keep their lights and cameras
};

struct Bounds {
    glm::vec3 lo{0.0f}, hi{0.0f};
};

struct LoadedScene {
    Scene scene;
    std::vector<PlacedModel> models;  // one per Scene::models entry, same order
    // What the automatic camera frames when set (an animation frames all its frames at once, so
    // the camera does not breathe); otherwise the visible models' current bounds.
    std::optional<Bounds> framing;
    // Identifies the loaded models' geometry and textures: a renderer keeps their upload while the
    // id stays the same. Per-frame changes (poses, material factors) keep it; loadScene makes a new one.
    uint64_t contentId = 0;
};

// Ceiling on the texture and geometry memory one scene may need on the device (textures with
// their mip chains, vertex and index buffers). lavapipe's single heap is 2 GiB; past this a scene
// gets a clear error instead of an allocation failure or an out-of-memory kill.
constexpr size_t kSceneMemoryCeiling = size_t(1536) << 20;  // 1.5 GiB

// Device bytes the visible models' textures (with mips) and geometry will take.
size_t sceneDeviceBytes(const LoadedScene& scene);

// Throws InputError naming the scene file when sceneDeviceBytes(scene) > ceiling.
void checkSceneMemory(const LoadedScene& scene, size_t ceiling);

// Loads every model (glTF file or builtin) and applies material overrides. Throws InputError for
// bad files and, naming the model (/models/N), as soon as the models loaded so far need more
// than `memoryCeiling` bytes on the device.
LoadedScene loadScene(const Scene& scene, RenderStats& stats, size_t memoryCeiling = kSceneMemoryCeiling);

// World-space bounds of the visible models; false if there is no geometry.
bool sceneBounds(const LoadedScene& scene, glm::vec3& lo, glm::vec3& hi);

}  // namespace pbr
