// A loaded scene on the device. Split by how often each part changes:
// - GpuModel: one model's vertex/index buffers, textures and samplers — uploaded once and shared
//   by every scene and frame that uses the same model (same file, same texture overrides);
// - GpuScene: the scene's material descriptor sets and material-uniform buffer, built once per
//   LoadedScene::contentId;
// - refreshScene: per frame, rewrites the material uniforms, the pose buffer (joint matrices and
//   morph weights, render/gpu_deform.h) and the draw list (world matrices) from the LoadedScene's
//   current values. No texture or geometry is touched.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gpu/resources.h"
#include "occlusion/ambient_occlusion_bake.h"
#include "scene/loaded_scene.h"
#include "render/material_uniforms.h"
#include "render/gpu_deform.h"
#include "render/pipelines.h"

namespace pbr {

struct Draw {
    vk::Buffer vertices;
    vk::Buffer indices;
    uint32_t indexCount = 0;
    vk::DescriptorSet material;
    DrawConstants constants;  // this draw's own instance; instanceConstants has all once merged
    // One instanced draw of `instanceCount` instances whose DrawConstants are elements
    // firstInstance… of `instances` (vertex binding 1): instances of one primitive that share
    // every other field, as EXT_mesh_gpu_instancing makes them, draw once.
    vk::Buffer instances;
    uint32_t firstInstance = 0;
    uint32_t instanceCount = 1;
    std::span<const DrawConstants> instanceConstants;  // those elements, as written (mapped memory)
    bool blend = false;
    int materialFeatures = 0;  // shader::kMaterialFeature* bits its material uses (Pipelines::forward)
    // KHR_materials_transmission: drawn after the backdrop is taken (forward_pass.h), casts no shadow.
    bool transmissive() const { return (materialFeatures & shader::kMaterialFeatureTransmission) != 0; }
    bool masked = false;  // alpha mask: the shadow pass must test the base colour's alpha
    bool doubleSided = false;
    bool mirrored = false;  // negative determinant: winding flips
    // A skinned triangle draw some of whose joint matrices mirror: not culled by the pipeline;
    // pbr_deformed.vert orients each triangle by its blended joint matrix and pbr.frag culls.
    bool facingPerVertex = false;
    glm::vec3 center{0.0f};  // world-space centre, for back-to-front sorting of blended draws
    Topology topology = Topology::Triangles;  // lines and points: their own pipelines, no shadows
    bool deformed = false;   // skinned or morphed: pbr_deformed.vert with `deform` at set 2
    DeformBinding deform;
};

struct GpuModel {
    std::vector<std::vector<std::pair<gpu::Buffer, gpu::Buffer>>> meshes;  // [mesh][primitive]: vertices, indices
    std::vector<std::vector<DeformBuffers>> deform;  // [mesh][primitive]: skin influences, morph deltas
    std::map<std::pair<int, TexelEncoding>, gpu::Image> textures;  // (image, how its texels are decoded)
    std::map<int, vk::raii::Sampler> samplers;                             // by glTF sampler index
    size_t textureUploads = 0;
};

// What makes two scenes' models the same on the device: file (or builtin) and texture overrides.
std::string gpuModelKey(const ModelDesc& desc);

struct GpuScene {
    struct MaterialKey {
        size_t model;
        int material;
        bool tangents;
        bool lit;  // Primitive::lit
        auto operator<=>(const MaterialKey&) const = default;
    };
    std::vector<std::shared_ptr<GpuModel>> models;  // one per LoadedScene::models entry
    std::vector<MaterialKey> materials;             // one descriptor set and uniform slice each
    std::map<MaterialKey, size_t> materialIndex;
    gpu::Buffer materialUniforms;
    vk::DeviceSize materialStride = 0;
    vk::raii::DescriptorPool pool = nullptr;
    std::vector<vk::raii::DescriptorSet> materialSets;
    GpuDeform deform;         // pose buffer and set-2 descriptor sets of deformed draws
    std::vector<Draw> draws;  // opaque and masked first, then blended (unsorted); set by refreshScene
    gpu::Buffer instances;    // DrawConstants per drawn instance, in draw order; rewritten by refreshScene
    size_t triangles = 0;
    size_t textures = 0;        // distinct textures the scene samples
    size_t textureUploads = 0;  // textures uploaded for this scene (0 when all were shared)
};

// Shared fallbacks for absent texture slots.
struct DefaultTextures {
    explicit DefaultTextures(gpu::Context& ctx);
    gpu::Image white;  // RGBA8 (1,1,1,1)
    vk::raii::Sampler sampler = nullptr;       // repeat, trilinear
    vk::raii::Sampler clampSampler = nullptr;  // clamp-to-edge, bilinear (lookup tables)
};

// Builds the scene's device state, taking models from `modelCache` (by gpuModelKey) where present
// and adding the ones it uploads. Then refreshScene. With `releaseTexels`, each image's CPU texels
// are freed as soon as its last texture is staged (ImageData::rgba), and those of images already
// on the device at the end: the scene must then never need a texture it has not had uploaded.
GpuScene uploadScene(gpu::Context& ctx, const Pipelines& pipelines, const DefaultTextures& defaults,
                     const LoadedScene& scene,
                     std::map<std::string, std::shared_ptr<GpuModel>>& modelCache,
                     bool releaseTexels = false, const BakedOcclusion* occlusion = nullptr);

// Per frame: material uniforms from the models' current materials, draws from their transforms.
// With `occlusion`, each draw's DrawConstants::normalMatrix[3][1] is 1 + the index of its first
// baked ambient-occlusion value (0: none).
void refreshScene(GpuScene& gpuScene, const LoadedScene& scene, const BakedOcclusion* occlusion = nullptr);

}  // namespace pbr
