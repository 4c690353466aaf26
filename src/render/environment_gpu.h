// The environment on the device: the radiance cube with its mip chain (sampled by the sky and by
// filtered importance sampling), the split-sum prefiltered cube when asked for, and the
// pre-convolved irradiance SH. Built from the disk cache when it holds an entry.
#pragma once

#include <array>
#include <functional>
#include <optional>

#include "gpu/resources.h"
#include "render/ibl_precompute.h"
#include "scene/scene.h"

namespace pbr {

class IblCache;

struct EnvironmentRequest {
    EnvironmentDesc desc;
    bool splitSum = false;
    int prefilterSamples = 0;
};

struct GpuEnvironment {
    EnvironmentRequest request;  // what it was built from
    int faceSize = 0;
    gpu::Image radiance;
    std::optional<gpu::Image> prefiltered;  // split-sum only
    vk::raii::Sampler sampler = nullptr;
    std::array<glm::vec4, 9> sh{};  // E(n)/π = Σ sh[i] Y_i(n), without intensity
    // The split-sum BRDF table, when the cache entry carried one or a fresh entry was stored with
    // it; otherwise the renderer builds it when a render needs it.
    std::optional<gpu::Image> brdfTable;
    bool cacheHit = false;
};

// Face size used for an environment: procedural and uniform kinds use a fixed size; images keep
// roughly their own resolution (panorama width / 4, cube face size), clamped to [16, 1024].
int environmentFaceSize(const EnvironmentDesc& env);

// Builds (or loads from `cache`, if given, and stores into it) everything `request` needs.
// `precompute` is called only when something must be computed on the device (its pipelines cost
// time to build).
GpuEnvironment prepareEnvironment(gpu::Context& ctx, const std::function<IblPrecompute&()>& precompute,
                                  const IblCache* cache, const EnvironmentRequest& request);

// Whether `env` can serve `request` without rebuilding.
bool satisfies(const GpuEnvironment& env, const EnvironmentRequest& request);

}  // namespace pbr
