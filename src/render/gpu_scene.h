// A loaded scene's geometry, textures and materials on the device, plus the draw list.
#pragma once

#include <vector>

#include "gpu/resources.h"
#include "scene/loaded_scene.h"
#include "render/pipelines.h"

namespace pbr {

struct Draw {
    vk::Buffer vertices;
    vk::Buffer indices;
    uint32_t indexCount = 0;
    vk::DescriptorSet material;
    DrawConstants constants;
    bool blend = false;
    bool doubleSided = false;
    bool mirrored = false;  // negative determinant: winding flips
    glm::vec3 center{0.0f};  // world-space centre, for back-to-front sorting of blended draws
};

struct GpuScene {
    std::vector<gpu::Buffer> buffers;
    std::vector<gpu::Image> textures;
    std::vector<vk::raii::Sampler> samplers;
    vk::raii::DescriptorPool pool = nullptr;
    std::vector<vk::raii::DescriptorSet> materialSets;
    std::vector<Draw> draws;  // opaque and masked first, then blended (unsorted)
    size_t triangles = 0;
};

// Shared fallbacks for absent texture slots.
struct DefaultTextures {
    explicit DefaultTextures(gpu::Context& ctx);
    gpu::Image white;  // RGBA8 (1,1,1,1)
    vk::raii::Sampler sampler = nullptr;       // repeat, trilinear
    vk::raii::Sampler clampSampler = nullptr;  // clamp-to-edge, bilinear (lookup tables)
};

GpuScene uploadScene(gpu::Context& ctx, const Pipelines& pipelines, const DefaultTextures& defaults,
                     const LoadedScene& scene);

}  // namespace pbr
