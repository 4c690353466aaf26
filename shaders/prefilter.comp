#version 450
#extension GL_GOOGLE_include_directive : require
// Split-sum pre-filtering (Karis 2013): one mip of the specular cube for one roughness, by GGX
// importance sampling with n = v = r, weighted by n·l, reading the source mip that matches each
// sample's solid angle (filtered importance sampling, Colbert & Křivánek 2007).
#include "shared/cube_directions.h"
#include "shared/ggx_sampling.h"
#include "shared/gpu_types.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = kBindingPrefilterSource) uniform samplerCube source;
layout(set = 0, binding = kBindingPrefilterTarget, rgba32f) uniform writeonly image2DArray target;

layout(push_constant) uniform Params {
    float roughness;
    uint sampleCount;
    float sourceFaceSize;
    float sourceMipCount;
    uint targetSize;
} params;

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= params.targetSize || id.y >= params.targetSize) return;
    vec3 n = cubeDirection(int(id.z), (vec2(id.xy) + 0.5) / float(params.targetSize));
    if (params.roughness == 0.0) {
        // The mirror level (when smaller than the source): the source mip of this level's
        // resolution, so that it is box-filtered rather than point-sampled (aliased).
        float lod = log2(params.sourceFaceSize / float(params.targetSize));
        imageStore(target, ivec3(id), vec4(textureLod(source, n, lod).rgb, 1.0));
        return;
    }
    float alpha = params.roughness * params.roughness;
    mat3 basis = basisAround(n);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < params.sampleCount; ++i) {
        GgxSample s = ggxSample(i, params.sampleCount, alpha, basis, n);
        if (s.NoL <= 0.0) continue;
        // Rough levels' lobes span several of their texels, so the per-sample footprint suffices.
        float lod = filteredLod(s.pdf, params.sampleCount, params.sourceFaceSize, params.sourceMipCount);
        sum += textureLod(source, s.l, lod).rgb * s.NoL;
        weight += s.NoL;
    }
    imageStore(target, ivec3(id), vec4(sum / max(weight, 1e-6), 1.0));
}
