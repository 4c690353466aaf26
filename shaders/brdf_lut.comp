#version 450
#extension GL_GOOGLE_include_directive : require
// The split-sum BRDF integration table for pbrender's own terms: x = n·v, y = roughness, value
// (A, B) with ∫ f_spec (n·l) dω = F0·A + B for Karis's Fresnel F = F0 + (1 − F0)·w(v·h) and the
// IBL Smith-Schlick G (k = α/2). Environment-independent: computed once per process.
#include "shared/ggx_sampling.h"
#include "shared/gpu_types.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = kBindingPrefilterTarget, rg32f) uniform writeonly image2DArray lut;

layout(push_constant) uniform Params {
    float unused0;
    uint sampleCount;
    float unused1;
    float unused2;
    uint size;
} params;

void main() {
    uvec2 id = gl_GlobalInvocationID.xy;
    if (id.x >= params.size || id.y >= params.size) return;
    float NoV = (float(id.x) + 0.5) / float(params.size);
    float roughness = (float(id.y) + 0.5) / float(params.size);
    float alpha = roughness * roughness;
    vec3 v = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    float a = 0.0, b = 0.0;
    for (uint i = 0u; i < params.sampleCount; ++i) {
        GgxSample s = ggxSample(i, params.sampleCount, alpha, mat3(1.0), v);
        if (s.NoL <= 0.0 || s.VoH <= 0.0) continue;
        float G = G_Smith(s.NoL, NoV, kIbl(alpha));
        float Gvis = G * s.VoH / (s.NoH * NoV);
        float w = fresnelWeight(s.VoH);
        a += (1.0 - w) * Gvis;
        b += w * Gvis;
    }
    imageStore(lut, ivec3(id, 0), vec4(a, b, 0.0, 0.0) / float(params.sampleCount));
}
