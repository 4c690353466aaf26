// KHR_materials_transmission and KHR_materials_volume, written once for GLSL and C++ (see
// glsl_compat.h). A rasteriser cannot trace through a surface, so pbrender approximates as the
// Khronos glTF Sample Viewer does (docs/shading.md, "Transmission and volume"): what is behind a
// transmissive surface is a mip-mapped copy of the opaque scene (the backdrop), looked up where
// the refracted view ray leaves the volume, blurred by the refracted lobe's roughness.
#ifndef PBR_TRANSMISSION_H
#define PBR_TRANSMISSION_H

#include "shared/material_layers.h"

PBR_BEGIN

// The roughness of the refracted lobe: the interface's, scaled by how much it refracts — none at
// IOR 1 (a rough interface of IOR 1 bends nothing), all of it from IOR 1.5 up.
PBR_FN float transmissionRoughness(float roughness, float ior) { return roughness * clamp(ior * 2.0f - 2.0f, 0.0f, 1.0f); }

// Beer–Lambert: the fraction of light left after `distance` through a medium that leaves
// attenuationColor of white light after 1 / inverseAttenuationDistance. A zero inverse distance
// (the extension's default, an infinite distance) absorbs nothing.
PBR_FN vec3 volumeTransmittance(vec3 attenuationColor, float inverseAttenuationDistance, float distance) {
    if (inverseAttenuationDistance <= 0.0f || distance <= 0.0f) return vec3(1.0f);
    return pow(attenuationColor, vec3(distance * inverseAttenuationDistance));
}

// The path through a volume `thickness` thick (world units): along the view ray refracted into
// the surface, for the thickness (the exit surface is not traced). Thin-walled (thickness 0): no
// path, the backdrop is seen straight through.
PBR_FN vec3 volumeTransmissionRay(vec3 n, vec3 v, float thickness, float ior) {
    if (thickness <= 0.0f) return vec3(0.0f);
    vec3 refracted = refract(-v, n, 1.0f / max(ior, 1.0f));  // into the denser medium: never total
    return normalize(refracted) * thickness;
}

// Light from a punctual light behind the surface (l toward it, n·l < 0) transmitted toward v, per
// unit irradiance at normal incidence: the BTDF · |n·l|. The refracted lobe is the specular lobe
// mirrored through the surface (centred on l reflected to v's side, as the Sample Viewer does,
// not on Snell's direction), at the transmission roughness, passing (1 − F) and tinted by the
// base colour.
PBR_FN vec3 punctualTransmission(vec3 n, vec3 v, vec3 l, float roughness, float ior, vec3 f0, vec3 f90, vec3 baseColor) {
    vec3 mirrored = l - 2.0f * n * dot(n, l);
    float NoL = dot(n, mirrored);
    float NoV = dot(n, v);
    if (NoL <= 0.0f || NoV <= 0.0f) return vec3(0.0f);
    float r = transmissionRoughness(roughness, ior);
    vec3 h = normalize(mirrored + v);
    vec3 F = F_SchlickSG(f0, f90, max(dot(v, h), 0.0f));
    float D = D_GGX(max(dot(n, h), 0.0f), r * r);
    float G = G_Smith(NoL, NoV, kPunctual(r));
    return (vec3(1.0f) - F) * baseColor * (D * G / (4.0f * max(NoL, kMinDot) * max(NoV, kMinDot)) * NoL);
}

PBR_END

#endif
