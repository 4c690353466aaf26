// The KHR_materials_* layers over the core BRDF of brdf.h, written once for GLSL and C++
// (docs/shading.md, "Material layers"). From the bottom up:
// - the base: the core metallic-roughness BRDF, its dielectric F0 from KHR_materials_ior and
//   KHR_materials_specular (colour, and a weight that scales the dielectric Fresnel to f90);
// - KHR_materials_sheen: a Charlie-distribution lobe over the base, which keeps
//   1 − max(sheenColor)·E_sheen of the base (the extension's albedo scaling);
// - KHR_materials_anisotropy stretches the base's GGX lobe along a tangent direction;
// - KHR_materials_iridescence replaces the base's Fresnel by a thin film's (iridescence.h), mixed
//   by the iridescence factor, and keeps 1 − max(F_film) of the base's diffuse (the extension's
//   rgb_mix);
// - KHR_materials_clearcoat: a GGX lobe of IOR 1.5 over both, which keeps 1 − factor·E_coat.
// E_sheen and E_coat are the layers' directional albedos (tables on the device); the layering is
// then energy conserving by construction: a layer reflects E and passes on at most 1 − E.
#ifndef PBR_MATERIAL_LAYERS_H
#define PBR_MATERIAL_LAYERS_H

#include "shared/brdf.h"

PBR_BEGIN

// KHR_materials_ior: normal-incidence reflectance of a dielectric, ((ior − 1)/(ior + 1))²: 0.04 at
// the core's 1.5, 1 at the extension's special value 0 (a mirror).
PBR_FN float iorF0(float ior) {
    float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

// KHR_materials_specular: the dielectric's F0 colour, min(F0(ior)·specularColor, 1).
PBR_FN vec3 dielectricF0(float ior, vec3 specularColor) { return min(vec3(iorF0(ior)) * specularColor, vec3(1.0f)); }

// F0 and f90 of the mixed metal/dielectric base. The specular weight scales the dielectric's
// whole Fresnel curve (the extension's fresnel_mix: weight·F), metals keep F0 = base colour, f90 = 1.
PBR_FN vec3 layeredF0(vec3 baseColor, float metallic, vec3 dielectricF0Color, float specularWeight) {
    return mix(dielectricF0Color * specularWeight, baseColor, metallic);
}
PBR_FN vec3 layeredF90(float metallic, float specularWeight) {
    return vec3(specularWeight + (1.0f - specularWeight) * metallic);  // exactly 1 at weight 1
}

PBR_FN vec3 F_SchlickSG(vec3 f0, vec3 f90, float VoH) { return f0 + (f90 - f0) * fresnelWeight(VoH); }

// diffuseBrdfCoupled with a specular weight: the Fresnel factors become (1 − weight·w) and the
// normalisation their cosine-weighted mean, so the diffuse albedo is still exactly
// (1 − F(n·v))(1 − metallic)·baseColor with this material's F. Weight 1 is diffuseBrdfCoupled.
PBR_FN vec3 diffuseBrdfWeighted(vec3 baseColor, vec3 f0, float metallic, float specularWeight, float NoL, float NoV) {
    float norm = 1.0f - specularWeight * (1.0f - kDiffuseFresnelNorm);
    float w = (1.0f - specularWeight * fresnelWeight(NoL)) * (1.0f - specularWeight * fresnelWeight(NoV)) / norm;
    return (vec3(1.0f) - f0) * (1.0f - metallic) * baseColor * (w / kPi);
}

// KHR_materials_clearcoat: the coat is a dielectric of IOR 1.5.
PBR_CONST float kClearcoatF0 = 0.04f;

// The coat's specular BRDF (1/sr) around its own normal nc; punctual-light k as the base's.
PBR_FN float clearcoatBrdf(vec3 nc, vec3 l, vec3 v, float roughness) {
    float NoL = dot(nc, l);
    float NoV = dot(nc, v);
    if (NoL <= 0.0f || NoV <= 0.0f) return 0.0f;
    vec3 h = normalize(l + v);
    float F = kClearcoatF0 + (1.0f - kClearcoatF0) * fresnelWeight(max(dot(v, h), 0.0f));
    float D = D_GGX(max(dot(nc, h), 0.0f), roughness * roughness);
    float G = G_Smith(NoL, NoV, kPunctual(roughness));
    return F * D * G / (4.0f * max(NoL, kMinDot) * max(NoV, kMinDot));
}

// KHR_materials_sheen. The roughness is clamped where the distribution's exponent 1/α would make
// it a sliver no table can resolve (Filament clamps likewise).
PBR_CONST float kMinSheenRoughness = 0.07f;
PBR_FN float sheenAlpha(float sheenRoughness) {
    float r = max(sheenRoughness, kMinSheenRoughness);
    return r * r;
}

// The "Charlie" distribution (Estevez & Kulla 2017): D(h) = (2 + 1/α) sin^(1/α)θ_h / 2π.
PBR_FN float D_Charlie(float NoH, float alpha) {
    float invAlpha = 1.0f / alpha;
    float sin2 = max(1.0f - NoH * NoH, 0.0f);
    return (2.0f + invAlpha) * pow(sin2, invAlpha * 0.5f) / (2.0f * kPi);
}

// Neubelt & Pettineo's visibility for sheen (1/(4(n·l + n·v − (n·l)(n·v))), as Filament), which the
// extension allows in place of the Charlie shadowing fit.
PBR_FN float V_Neubelt(float NoL, float NoV) { return 1.0f / max(4.0f * (NoL + NoV - NoL * NoV), 1e-4f); }

// The sheen lobe per unit sheen colour (1/sr).
PBR_FN float sheenBrdf(vec3 n, vec3 l, vec3 v, float sheenRoughness) {
    float NoL = dot(n, l);
    float NoV = dot(n, v);
    if (NoL <= 0.0f || NoV <= 0.0f) return 0.0f;
    vec3 h = normalize(l + v);
    return D_Charlie(max(dot(n, h), 0.0f), sheenAlpha(sheenRoughness)) * V_Neubelt(NoL, NoV);
}

// KHR_materials_anisotropy: GGX with roughness αt along the anisotropy direction t and αb across
// it (Burley 2012): D = 1 / (π αt αb ((t·h/αt)² + (b·h/αb)² + (n·h)²)²); αt = αb gives D_GGX.
PBR_FN float D_GGXAnisotropic(float NoH, float ToH, float BoH, float at, float ab) {
    float a2 = at * ab;
    vec3 f = vec3(ab * ToH, at * BoH, a2 * NoH);
    float w2 = a2 / max(dot(f, f), 1e-12f);
    return a2 * w2 * w2 / kPi;
}

// The extension's roughness along the direction: mix(α, 1, anisotropy²); across it α.
PBR_FN float anisotropicAlphaT(float alpha, float anisotropy) { return mix(alpha, 1.0f, anisotropy * anisotropy); }

PBR_FN float maxComponent(vec3 c) { return max(c.x, max(c.y, c.z)); }

// What the sheen passes on to the base: 1 − max(sheenColor)·E. For a light, the extension takes
// the smaller of the view's and the light's (both directions cross the sheen).
PBR_FN float sheenScaling(vec3 sheenColor, float albedo) { return 1.0f - maxComponent(sheenColor) * albedo; }

// What a coat of albedo E passes on: 1 − factor·E.
PBR_FN float clearcoatScaling(float factor, float albedo) { return 1.0f - factor * albedo; }

// Multiple-scattering energy compensation (Kulla & Conty 2017; Fdez-Agüera 2019, as Filament):
// single-scattering GGX reflects only Ess of a white furnace (the lobe with F = 1), the rest is
// light that would bounce between microfacets. Scaling a lobe by 1 + F0·(1/Ess − 1) returns it,
// tinted by F0: a white metal reflects 1 at every roughness. The base's and the coat's lobes.
PBR_FN vec3 energyCompensation(vec3 f0, float ess) {
    return vec3(1.0f) + f0 * (1.0f / max(ess, 1e-4f) - 1.0f);
}

// The base's diffuse under an iridescent film (the extension's rgb_mix): Lambert keeping
// 1 − max(F_film) of the light, so that no channel of film + diffuse exceeds what arrives.
PBR_FN vec3 filmDiffuseBrdf(vec3 baseColor, float metallic, vec3 filmFresnel) {
    return (1.0f - maxComponent(filmFresnel)) * (1.0f - metallic) * baseColor / kPi;
}

// Everything the layers need at one surface point, besides the directions.
struct LayeredSurface {
    vec3 baseColor;
    float metallic;
    float roughness;
    vec3 f0;               // layeredF0
    vec3 f90;              // layeredF90
    float specularWeight;  // KHR_materials_specular factor × texture alpha (1 without it)
    vec3 specularCompensation;  // multiple-scattering factor of the base's specular lobe
    vec3 n;                // shading normal of the base and the sheen
    vec3 sheenColor;
    float sheenRoughness;
    float sheenAlbedoV;    // E_sheen(n·v, sheen roughness)
    float clearcoat;       // factor × texture
    float clearcoatRoughness;
    vec3 clearcoatNormal;
    float clearcoatAlbedoV;       // E_coat(n_c·v, clearcoat roughness), single scattering
    float clearcoatCompensation;  // multiple-scattering factor of the coat's lobe (1: none)
    float iridescence;        // KHR_materials_iridescence factor × texture (0: the core's Fresnel)
    vec3 iridescenceFresnel;  // F_film(n·v) of iridescence.h
    float anisotropy;      // KHR_materials_anisotropy strength (0: isotropic, the core's D)
    vec3 anisotropicT;     // the anisotropy direction, unit, ⟂ n
    vec3 anisotropicB;     // n × t
};

// What the coat passes on to everything under it: 1 − factor·E_coat·compensation (its albedo with
// the multiple scattering its lobe gets back), so coat + base never reflect more than arrives.
PBR_FN float clearcoatPasses(LayeredSurface s) {
    return clearcoatScaling(s.clearcoat, s.clearcoatAlbedoV * s.clearcoatCompensation);
}

// What the layers reflect toward v of light arriving from l, per unit irradiance at normal
// incidence: each lobe's f·(n·l) with its own normal's cosine, split as the debug views split it.
// `sheenAlbedoL` = E_sheen(n·l).
struct LayerReflectance {
    vec3 diffuse;   // the base's diffuse lobe
    vec3 specular;  // the base's specular lobe
    vec3 sheen;
    vec3 coat;
};

PBR_FN LayerReflectance layeredReflectance(LayeredSurface s, vec3 l, vec3 v, float sheenAlbedoL) {
    LayerReflectance r;
    r.diffuse = vec3(0.0f);
    r.specular = vec3(0.0f);
    r.sheen = vec3(0.0f);
    r.coat = vec3(0.0f);
    float NoL = dot(s.n, l);
    float NoV = max(dot(s.n, v), kMinDot);
    float coatPasses = clearcoatPasses(s);
    if (NoL > 0.0f) {
        vec3 h = normalize(l + v);
        vec3 F = F_SchlickSG(s.f0, s.f90, max(dot(v, h), 0.0f));
        vec3 diffuse =
            diffuseBrdfWeighted(s.baseColor, s.f0, s.metallic, s.specularWeight, NoL, NoV);
        if (s.iridescence > 0.0f) {
            F = mix(F, s.iridescenceFresnel, s.iridescence);
            diffuse = mix(diffuse, filmDiffuseBrdf(s.baseColor, s.metallic, s.iridescenceFresnel),
                          s.iridescence);
        }
        float alpha = s.roughness * s.roughness;
        float D = s.anisotropy > 0.0f ? D_GGXAnisotropic(max(dot(s.n, h), 0.0f), dot(s.anisotropicT, h), dot(s.anisotropicB, h),
                                                         anisotropicAlphaT(alpha, s.anisotropy), max(alpha, 1e-3f))
                                      : D_GGX(max(dot(s.n, h), 0.0f), alpha);
        float G = G_Smith(NoL, NoV, kPunctual(s.roughness));
        float under = coatPasses;
        if (maxComponent(s.sheenColor) > 0.0f) {
            under *= min(sheenScaling(s.sheenColor, s.sheenAlbedoV), sheenScaling(s.sheenColor, sheenAlbedoL));
            r.sheen = s.sheenColor * (sheenBrdf(s.n, l, v, s.sheenRoughness) * NoL * coatPasses);
        }
        r.diffuse = diffuse * (NoL * under);
        r.specular = specularBrdf(F, D, G, NoL, NoV) * s.specularCompensation * (NoL * under);
    }
    if (s.clearcoat > 0.0f)
        r.coat = vec3(s.clearcoat * s.clearcoatCompensation *
                      clearcoatBrdf(s.clearcoatNormal, l, v, s.clearcoatRoughness) *
                      max(dot(s.clearcoatNormal, l), 0.0f));
    return r;
}

PBR_END

#endif
