#version 450
#extension GL_GOOGLE_include_directive : require
// The BRDF integration table for pbrender's own terms, x = n·v, y = roughness:
// - rg: split-sum (A, B) with ∫ f_spec (n·l) dω = F0·A + f90·B for Karis's Fresnel
//   F = F0 + (f90 − F0)·w(v·h) and the IBL Smith-Schlick G (k = α/2); the clearcoat's albedo is
//   0.04·A + B at its roughness;
// - b: the sheen lobe's directional albedo E_sheen = ∫ D_Charlie V_Neubelt (n·l) dω at sheen
//   roughness y (shared/material_layers.h), by the midpoint rule on a (θ, φ) grid of l.
// Environment-independent: computed once per process.
#include "shared/ggx_sampling.h"
#include "shared/gpu_types.h"
#include "shared/material_layers.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(set = 0, binding = kBindingPrefilterTarget, rgba32f) uniform writeonly image2DArray lut;

layout(push_constant) uniform Params {
    float unused0;
    uint sampleCount;
    float unused1;
    float unused2;
    uint size;
} params;

// The Charlie lobe is a band of grazing half vectors, narrow at low roughness: a grid in l (which
// covers it wherever it is) is steadier than samples drawn for GGX. φ only over [0, π]: the
// integrand is symmetric about the plane of n and v.
const int kSheenThetaSteps = 64;
const int kSheenPhiSteps = 16;

float sheenAlbedo(vec3 v, float sheenRoughness) {
    const float dTheta = 0.5 * kPi / float(kSheenThetaSteps), dPhi = kPi / float(kSheenPhiSteps);
    float sum = 0.0;
    for (int i = 0; i < kSheenThetaSteps; ++i) {
        float theta = (float(i) + 0.5) * dTheta;
        float cosTheta = cos(theta), sinTheta = sin(theta);
        for (int j = 0; j < kSheenPhiSteps; ++j) {
            float phi = (float(j) + 0.5) * dPhi;
            vec3 l = vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
            sum += sheenBrdf(vec3(0.0, 0.0, 1.0), l, v, sheenRoughness) * cosTheta * sinTheta;
        }
    }
    return 2.0 * sum * dTheta * dPhi;
}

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
    imageStore(lut, ivec3(id, 0), vec4(vec2(a, b) / float(params.sampleCount), sheenAlbedo(v, roughness), 0.0));
}
