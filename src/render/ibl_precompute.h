// Split-sum pre-computation on the device (compute shaders): the GGX-prefiltered specular cube
// and the BRDF integration table. The pipelines are built once per Renderer.
#pragma once

#include <span>
#include <vector>

#include "environment/cubemap.h"
#include "gpu/resources.h"

namespace pbr {

// Roughness of prefiltered mip m of `levels`: m / (levels − 1). pbr.frag inverts exactly this:
// lod = roughness · (levels − 1). Level 0 (a mirror) is the radiance cube's level 0 itself, so
// mirror reflections keep the environment's full detail (a source larger than kPrefilterMaxSize is
// read at the matching box-filtered mip, not point-sampled).
constexpr int kPrefilterLevels = 6;  // at most: small cubes get fewer (prefilterLevelsFor)
constexpr int kPrefilterMaxSize = 512;
// Samples per texel: `base` at level 1, ×4 per coarser level (a quarter of the texels), so every
// level costs about the same and the widest lobes are not the noisiest.
constexpr int kPrefilterMaxSamples = 4096;
int prefilterSamplesForLevel(int base, int level);
constexpr int kBrdfLutSize = 128;
constexpr int kBrdfLutSamples = 1024;

// Size and level count of the prefiltered cube for a radiance cube of `faceSize`².
int prefilterSizeFor(int faceSize);
int prefilterLevelsFor(int faceSize);

class IblPrecompute {
public:
    explicit IblPrecompute(const gpu::Context& ctx);

    // Prefilters `radiance` (a sampled cube with mips, SHADER_READ_ONLY) into a new cube of
    // prefilterSizeFor(face)² with prefilterLevelsFor(face) mips, SHADER_READ_ONLY on return.
    gpu::Image prefilter(gpu::Context& ctx, const gpu::Image& radiance, vk::Sampler sampler, int samples);

    // The table for x = n·v, y = roughness: split-sum (A, B) and the sheen albedo (shaders/brdf_lut.comp);
    // RGBA32F, SHADER_READ_ONLY.
    gpu::Image brdfLut(gpu::Context& ctx);

private:
    vk::raii::DescriptorSetLayout setLayout_ = nullptr;     // source cube + target storage image
    vk::raii::PipelineLayout layout_ = nullptr;
    vk::raii::DescriptorSetLayout lutSetLayout_ = nullptr;  // target storage image only
    vk::raii::PipelineLayout lutLayout_ = nullptr;
    vk::raii::Pipeline prefilterPipeline_ = nullptr;
    vk::raii::Pipeline lutPipeline_ = nullptr;
    vk::raii::DescriptorPool pool_ = nullptr;
};

// Copies every mip of a float RGBA cube image back to the CPU (for the disk cache).
Cubemap readbackCube(gpu::Context& ctx, const gpu::Image& cube);

// The BRDF table's texels (RGBA32F, row by row) back on the CPU, and up again (for the disk cache,
// which keeps a copy in every entry: environment/ibl_cache.h).
std::vector<float> readbackBrdfTable(gpu::Context& ctx, const gpu::Image& table);
gpu::Image uploadBrdfTable(gpu::Context& ctx, int size, std::span<const float> texels);

// Uploads a CPU cube (all its levels) as an RGBA32F sampled cube image.
gpu::Image uploadCube(gpu::Context& ctx, const Cubemap& cube);

}  // namespace pbr
