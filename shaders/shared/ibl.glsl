// Image-based lighting (GLSL only: it samples textures). Specular by GGX importance sampling with
// the thesis's Fibonacci sequence (its Algorithm 3) plus filtered importance sampling, or by the
// split-sum approximation; diffuse from pre-convolved SH9.
#ifndef PBR_IBL_GLSL
#define PBR_IBL_GLSL

#include "shared/brdf.h"
#include "shared/environment.glsl"
#include "shared/ggx_sampling.h"
#include "shared/material_layers.h"
#include "shared/sh9.h"

// `filmFresnel` (KHR_materials_iridescence's F_film at n·v) replaces F by the share `film`.
// `lobeAlbedo` returns the same samples' estimate of Ess = A + B (the lobe with F = 1), which the
// multiple-scattering compensation divides by: a white metal in a white furnace then reflects
// exactly 1 instead of 1 ± this sample set's noise amplified by 1/Ess.
vec3 importanceSampledSpecular(samplerCube cube, vec3 n, vec3 v, vec3 f0, vec3 f90, vec3 filmFresnel, float film,
                               float roughness, uint sampleCount, float faceSize, float mipCount, vec4 env, out float lobeAlbedo) {
    float alpha = max(roughness * roughness, 1e-4);
    float NoV = max(dot(n, v), kMinDot);
    mat3 basis = basisAround(n);
    vec3 sum = vec3(0.0);
    float gvisSum = 0.0;
    for (uint i = 0u; i < sampleCount; ++i) {
        GgxSample s = ggxSample(i, sampleCount, alpha, basis, v);
        if (s.NoL <= 0.0 || s.VoH <= 0.0) continue;
        vec3 radiance = sampleEnvironment(cube, s.l, filteredLod(s.pdf, sampleCount, faceSize, mipCount), env);
        // f·(n·l)/pdf with pdf = D(n·h)/(4 v·h): the D terms cancel.
        float G = G_Smith(s.NoL, NoV, kIbl(alpha));
        float Gvis = G * s.VoH / (s.NoH * NoV);
        sum += radiance * mix(F_SchlickSG(f0, f90, s.VoH), filmFresnel, film) * Gvis;
        gvisSum += Gvis;
    }
    lobeAlbedo = gvisSum / float(sampleCount);
    return sum / float(sampleCount);
}

// Split-sum specular (Karis 2013): the prefiltered radiance for this roughness times the BRDF's
// directional albedo F0·A + f90·B; with the film's share of a constant F_film, F_film·(A + B). The mip of each roughness is prefilterLevelFor's
// (ggx_sampling.h), the inverse of the roughness prefilter.comp gave each mip.
vec3 splitSumSpecular(samplerCube prefiltered, sampler2D lut, vec3 n, vec3 v, vec3 f0, vec3 f90, vec3 filmFresnel,
                      float film, float roughness, float levels, vec4 env) {
    float NoV = max(dot(n, v), kMinDot);
    vec3 r = 2.0 * dot(n, v) * n - v;
    vec3 radiance = sampleEnvironment(prefiltered, r, prefilterLevelFor(roughness, levels), env);
    vec2 ab = texture(lut, vec2(NoV, roughness)).rg;
    return radiance * mix(f0 * ab.x + f90 * ab.y, filmFresnel * (ab.x + ab.y), film);
}

// Irradiance from pre-convolved SH9 coefficients (sh[i] = shCosineBand(i)·L_i): E(n)/π, the
// radiance of a white Lambertian surface. `n` is in the environment's own frame.
vec3 shIrradiance(vec4 sh[9], vec3 n) {
    vec3 e = vec3(0.0);
    for (int i = 0; i < kShCount; ++i) e += sh[i].rgb * shBasis(i, n);
    return max(e, vec3(0.0));
}

#endif
