// The BRDF of pbrender, written once for GLSL and C++ (see glsl_compat.h). Conventions:
// - glTF's α = roughness² (perceptual roughness squared); D and G take α.
// - One radiometric convention: f = f_diffuse + f_specular, both BRDFs in 1/sr, so outgoing
//   radiance from a punctual light is f · E · (n·l) with E the light's irradiance at normal
//   incidence. (The thesis applies a π factor to the specular term only; we do not.)
#ifndef PBR_BRDF_H
#define PBR_BRDF_H

#include "shared/constants.h"
#include "shared/glsl_compat.h"

PBR_BEGIN

PBR_CONST float kMinDot = 1e-4f;  // guards (n·l)(n·v) divisions at grazing angles

// The weight of Schlick's (1 − x)⁵ in Karis's spherical-Gaussian form ("Real Shading in Unreal
// Engine 4", 2013): F = F0 + (1 − F0)·fresnelWeight(v·h). Within 3.8e-3 of (1 − x)⁵; 1.7e-4 at x = 1.
PBR_FN float fresnelWeight(float x) { return exp2((-5.55473f * x - 6.98316f) * x); }

PBR_FN vec3 F_SchlickSG(vec3 f0, float VoH) {
    return f0 + (vec3(1.0f) - f0) * fresnelWeight(VoH);
}

// GGX / Trowbridge-Reitz normal distribution (Walter et al. 2007). Integrates to 1 against n·h.
PBR_FN float D_GGX(float NoH, float alpha) {
    float a2 = max(alpha * alpha, 1e-7f);  // α = 0 would be a Dirac delta
    float d = NoH * NoH * (a2 - 1.0f) + 1.0f;
    return a2 / (kPi * d * d);
}

// Schlick-GGX single-direction masking term G1 with remapping k.
// The guard keeps G1(0) = 0 when k = 0 (IBL k = α/2 at roughness 0), instead of 0/0.
PBR_FN float G1_SchlickGGX(float NoX, float k) { return NoX / max(NoX * (1.0f - k) + k, 1e-7f); }

// k for image-based light: α/2 (Karis 2013).
PBR_FN float kIbl(float alpha) { return alpha * 0.5f; }
// k for punctual lights: (roughness + 1)² / 8 (Karis's "hotness" remapping).
PBR_FN float kPunctual(float roughness) { return (roughness + 1.0f) * (roughness + 1.0f) / 8.0f; }

// Smith separable G = G1(l) G1(v).
PBR_FN float G_Smith(float NoL, float NoV, float k) {
    return G1_SchlickGGX(NoL, k) * G1_SchlickGGX(NoV, k);
}

// Base reflectance: 4% for dielectrics, base colour for metals.
PBR_FN vec3 baseF0(vec3 baseColor, float metallic) { return mix(vec3(0.04f), baseColor, metallic); }

// Cook-Torrance specular F·D·G / (4 (n·l)(n·v)), guarded at grazing angles.
PBR_FN vec3 specularBrdf(vec3 F, float D, float G, float NoL, float NoV) {
    return F * (D * G / (4.0f * max(NoL, kMinDot) * max(NoV, kMinDot)));
}

// The thesis's Lambert diffuse weighted by (1 − F(v·h))(1 − metallic). NOT energy conserving
// together with the specular lobe: a smooth white dielectric seen at n·v = 0.2 reflects 1.09
// (tests/shading/brdf_energy_test.cpp). Kept for comparison; evalBrdf uses diffuseBrdfCoupled.
PBR_FN vec3 diffuseBrdf(vec3 baseColor, vec3 F, float metallic) {
    return (vec3(1.0f) - F) * (1.0f - metallic) * baseColor / kPi;
}

// 1 − K with K = 2∫₀¹ fresnelWeight(μ) μ dμ = 0.0488637 (midpoint rule, 2e6 steps; exact Schlick
// would give 1/21): the cosine-weighted hemispherical average of 1 − fresnelWeight.
PBR_CONST float kDiffuseFresnelNorm = 0.9511363f;

// Lambert diffuse coupled to the specular layer: light that crosses the Fresnel interface on the
// way in and out, (1 − F(n·l))(1 − F(n·v)), renormalised so that the hemispherical albedo is exactly
// (1 − F(n·v))(1 − metallic)·baseColor — the same kD the split-sum/SH diffuse uses. Symmetric in
// l and v (reciprocal), and diffuse + specular reflect at most 1. (1 − F) = (1 − F0)(1 − weight)
// so no division by 1 − F0 is needed for metals.
PBR_FN vec3 diffuseBrdfCoupled(vec3 baseColor, vec3 f0, float metallic, float NoL, float NoV) {
    float w = (1.0f - fresnelWeight(NoL)) * (1.0f - fresnelWeight(NoV)) / kDiffuseFresnelNorm;
    return (vec3(1.0f) - f0) * (1.0f - metallic) * baseColor * (w / kPi);
}

// The full BRDF value for unit vectors n, l, v (punctual-light k). Returns 0 below the horizon.
PBR_FN vec3 evalBrdf(vec3 n, vec3 l, vec3 v, vec3 baseColor, float metallic, float roughness) {
    float NoL = dot(n, l);
    float NoV = dot(n, v);
    if (NoL <= 0.0f || NoV <= 0.0f) return vec3(0.0f);
    vec3 h = normalize(l + v);
    float NoH = max(dot(n, h), 0.0f);
    float VoH = max(dot(v, h), 0.0f);
    float alpha = roughness * roughness;
    vec3 f0 = baseF0(baseColor, metallic);
    vec3 F = F_SchlickSG(f0, VoH);
    float D = D_GGX(NoH, alpha);
    float G = G_Smith(NoL, NoV, kPunctual(roughness));
    return diffuseBrdfCoupled(baseColor, f0, metallic, NoL, NoV) + specularBrdf(F, D, G, NoL, NoV);
}

PBR_END

#endif
