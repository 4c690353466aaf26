#include "render/environment_gpu.h"

#include <algorithm>

#include "environment/cubemap.h"
#include "environment/ibl_cache.h"
#include "image/image_io.h"
#include "shared/sh9.h"

namespace pbr {
namespace {

vk::raii::Sampler cubeSampler(const gpu::Context& ctx) {
    return ctx.device().createSampler({.magFilter = vk::Filter::eLinear,
                                       .minFilter = vk::Filter::eLinear,
                                       .mipmapMode = vk::SamplerMipmapMode::eLinear,
                                       .addressModeU = vk::SamplerAddressMode::eClampToEdge,
                                       .addressModeV = vk::SamplerAddressMode::eClampToEdge,
                                       .addressModeW = vk::SamplerAddressMode::eClampToEdge,
                                       .maxLod = VK_LOD_CLAMP_NONE});
}

// The shader evaluates E(n)/π = Σ sh[i] Y_i(n): the coefficients arrive pre-convolved.
std::array<glm::vec4, 9> convolvedSh(const ShIrradiance& sh) {
    std::array<glm::vec4, 9> out{};
    for (int i = 0; i < shader::kShCount; ++i) out[i] = glm::vec4(sh.coeffs[i] * shader::shCosineBand(i), 0.0f);
    return out;
}

bool sameSource(const EnvironmentDesc& a, const EnvironmentDesc& b) {
    return a.kind == b.kind && a.file == b.file && a.faces == b.faces && a.color == b.color;
}

}  // namespace

int environmentFaceSize(const EnvironmentDesc& env) {
    switch (env.kind) {
        case EnvironmentKind::Uniform: return 16;
        case EnvironmentKind::Panorama: return std::clamp(imageDimensions(env.file).first / 4, 16, 1024);
        case EnvironmentKind::CubeFaces:
            return std::clamp(env.faces.empty() ? 256 : imageDimensions(env.faces[0]).first, 16, 1024);
        default: return 256;
    }
}

bool satisfies(const GpuEnvironment& env, const EnvironmentRequest& request) {
    if (!sameSource(env.request.desc, request.desc)) return false;
    if (!request.splitSum) return true;
    return env.prefiltered && env.request.prefilterSamples == request.prefilterSamples;
}

GpuEnvironment prepareEnvironment(gpu::Context& ctx, const std::function<IblPrecompute&()>& precompute,
                                  const IblCache* cache, const EnvironmentRequest& request) {
    GpuEnvironment env;
    env.request = request;
    env.sampler = cubeSampler(ctx);
    const int faceSize = environmentFaceSize(request.desc);
    // Every input that changes the result is in the key; bump `algorithm` when the code changes.
    const IblParams params{.faceSize = faceSize,
                           .prefilterSize = request.splitSum ? prefilterSizeFor(faceSize) : 0,
                           .prefilterSamples = request.splitSum ? request.prefilterSamples : 0,
                           .prefilterLevels = request.splitSum ? prefilterLevelsFor(faceSize) : 0,
                           .formatVersion = 1,
                           .algorithm = "box-mips+sh9/ggx-fis-fibonacci-v2-copy0-x4-levels-r2mr+table-" +
                                        std::to_string(kBrdfLutSize) + "x" + std::to_string(kBrdfLutSamples) +
                                        "-sheen-grid-v1"};
    const std::string key = cache ? iblCacheKey(request.desc, params) : std::string();
    if (cache) {
        if (std::optional<IblData> data = cache->load(key)) {
            env.faceSize = data->radiance.size;
            env.sh = convolvedSh(data->sh);
            env.radiance = uploadCube(ctx, data->radiance);
            if (data->prefiltered.size > 0) env.prefiltered = uploadCube(ctx, data->prefiltered);
            if (data->tableSize > 0) env.brdfTable = uploadBrdfTable(ctx, data->tableSize, data->table);
            env.cacheHit = true;
            return env;
        }
    }
    IblData data;
    data.radiance = buildEnvironmentCubemap(request.desc, faceSize);
    data.sh = projectSh9(data.radiance, std::min(data.radiance.mipCount - 1, 3));
    env.faceSize = data.radiance.size;
    env.sh = convolvedSh(data.sh);
    env.radiance = uploadCube(ctx, data.radiance);
    if (request.splitSum) {
        env.prefiltered = precompute().prefilter(ctx, env.radiance, *env.sampler, request.prefilterSamples);
        if (cache) data.prefiltered = readbackCube(ctx, *env.prefiltered);
    }
    if (cache) {
        // Every stored entry carries the table, so that every later hit has it.
        env.brdfTable = precompute().brdfLut(ctx);
        data.tableSize = kBrdfLutSize;
        data.table = readbackBrdfTable(ctx, *env.brdfTable);
        cache->store(key, data);
    }
    return env;
}

}  // namespace pbr
