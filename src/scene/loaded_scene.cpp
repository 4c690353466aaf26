#include "scene/loaded_scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "assets/builtin_models.h"
#include "assets/material_variants.h"
#include "assets/model_loader.h"
#include "assets/tangents.h"
#include "core/error.h"
#include "core/log.h"
#include "scene/scene_json.h"

namespace pbr {

namespace {

std::string mib(size_t bytes) {
    return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB";
}

std::string sceneName(const Scene& scene) {
    return scene.sourceFile.empty() ? "scene" : scene.sourceFile.string();
}

size_t modelDeviceBytes(const PlacedModel& placed) {
    if (!placed.visible) return 0;
    size_t bytes = 0;
    for (const ImageData& image : placed.model.images)
        bytes += size_t(image.width) * image.height * 4 * 4 / 3;  // RGBA8 + mip chain
    for (const Mesh& mesh : placed.model.meshes)
        for (const Primitive& prim : mesh.primitives) {
            bytes += prim.vertices.size() * sizeof(Vertex) + prim.indices.size() * sizeof(uint32_t);
            // render/gpu_deform: 64 bytes of influences per skinned vertex, 3 vec4 per morph delta
            if (prim.skin.sets > 0) bytes += prim.vertices.size() * 64;
            bytes += prim.targets.size() * prim.vertices.size() * 48;
        }
    return bytes;
}

}  // namespace

LoadedScene loadScene(const Scene& scene, RenderStats& stats, size_t memoryCeiling) {
    StageTimer timer(stats, "load");
    static std::atomic<uint64_t> nextContentId{1};
    LoadedScene loaded;
    loaded.scene = scene;
    loaded.contentId = nextContentId++;
    size_t deviceBytes = 0;
    for (const ModelDesc& desc : scene.models) {
        PlacedModel placed;
        placed.visible = desc.visible;
        placed.model = desc.builtin.empty() ? loadModel(desc.path, {.allowExternalPaths = scene.allowExternalPaths,
                                                                   .imageCacheDir = scene.imageCacheDir,
                                                                   .sceneIndex = desc.gltfSceneIndex,
                                                                   .sceneName = desc.gltfSceneName})
                                            : makeBuiltinModel(desc.builtin);
        for (const std::string& warning : placed.model.warnings) log::warn(warning);
        if (!desc.variant.empty())
            selectMaterialVariant(placed.model, desc.variant,
                                  sceneName(scene) + ":/models/" + std::to_string(loaded.models.size()) + "/variant");
        applyMaterialOverrides(placed.model, desc.materials, scene.sourceFile);
        if (!desc.parallax)
            for (Material& m : placed.model.materials) m.height.texture = TextureSlot{};
        generateMissingTangents(placed.model);  // for normal and height maps the overrides added
        placed.transform = desc.transform.toMatrix();
        // Checked model by model, so that a scene of a thousand models stops at the one that
        // crosses the ceiling instead of loading them all first.
        deviceBytes += modelDeviceBytes(placed);
        if (deviceBytes > memoryCeiling)
            throw InputError(sceneName(scene) + ":/models/" + std::to_string(loaded.models.size()),
                             "with this model (of " + std::to_string(scene.models.size()) +
                                 ") the scene needs " + mib(deviceBytes) +
                                 " of texture and geometry memory, above the ceiling of " +
                                 mib(memoryCeiling) +
                                 " (docs/scene-format.md, Resource limits): use smaller textures or fewer models");
        loaded.models.push_back(std::move(placed));
    }
    return loaded;
}

void checkSceneMemory(const LoadedScene& scene, size_t ceiling) {
    const size_t bytes = sceneDeviceBytes(scene);
    if (bytes <= ceiling) return;
    throw InputError(sceneName(scene.scene),
                     "the scene needs " + mib(bytes) + " of texture and geometry memory, above the ceiling of " +
                         mib(ceiling) + " (docs/scene-format.md, Resource limits): use smaller textures or fewer models");
}

size_t sceneDeviceBytes(const LoadedScene& scene) {
    size_t bytes = 0;
    for (const PlacedModel& placed : scene.models) bytes += modelDeviceBytes(placed);
    return bytes;
}

bool sceneBounds(const LoadedScene& scene, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = -lo;
    for (const PlacedModel& placed : scene.models) {
        if (!placed.visible) continue;
        const glm::vec3 mlo = placed.model.boundsMin(), mhi = placed.model.boundsMax();
        if (mlo.x > mhi.x) continue;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? mhi.x : mlo.x, (corner & 2) ? mhi.y : mlo.y,
                              (corner & 4) ? mhi.z : mlo.z);
            const glm::vec3 w = glm::vec3(placed.transform * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    return lo.x <= hi.x;
}

}  // namespace pbr
