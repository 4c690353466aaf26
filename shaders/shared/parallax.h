// Parallax occlusion mapping (docs/shading.md, "Parallax occlusion mapping"): a ray march through a
// height field in tangent space, and the self-shadowing of the relief toward a light. Compiles as
// GLSL and C++ (glsl_compat.h). The including code defines `float parallaxHeight(vec2 uv)`: the
// height map at raw UV `uv` in [0, 1], 1 (white) = the surface itself, 0 = heightScale below it.
//
// Tangent space: x along the tangent (+U), y along the bitangent (−V, glTF's "up" in texture
// space), z along the normal. Depth d in [0, 1] is measured down from the surface: d = 1 − height.
#ifndef PBR_PARALLAX_H
#define PBR_PARALLAX_H

#include "shared/glsl_compat.h"

PBR_BEGIN

PBR_CONST int kParallaxMinSteps = 8;      // layers seen head-on
PBR_CONST int kParallaxMaxSteps = 32;     // layers at grazing angles (the ray crosses more texels)
PBR_CONST float kParallaxMinCos = 0.05f;  // directions closer to the surface are clamped (≈ 87°)
// Self-shadowing: a point is fully shadowed once the relief rises this fraction of the relief
// depth above the ray toward the light (weighted by nearness, so far occluders shade less).
PBR_CONST float kParallaxShadowSoftness = 0.125f;

// Layers of the linear search for a direction whose cosine to the normal is `cosAngle`.
PBR_FN int parallaxStepCount(float cosAngle) {
    float t = clamp(cosAngle, 0.0f, 1.0f);
    return int(mix(float(kParallaxMaxSteps), float(kParallaxMinSteps), t) + 0.5f);
}

// How raw UV moves per unit of depth along the ray from the viewer (tangent-space direction
// `viewTs` toward the viewer): down into the relief, away from the viewer's side.
PBR_FN vec2 parallaxUvPerDepth(vec3 viewTs, float heightScale) {
    float z = max(viewTs.z, kParallaxMinCos);
    return vec2(-viewTs.x, viewTs.y) * (heightScale / z);
}

// Where the view ray entering the surface at `uv` first meets the height field: xy the UV offset
// to add to every texture's UV, z the depth of the hit in [0, 1]. Linear search in
// parallaxStepCount layers, then the secant between the last layer above the surface and the
// first below it (exact where the height field is linear between them). heightScale 0: no offset.
PBR_FN vec3 parallaxMarch(vec2 uv, vec3 viewTs, float heightScale) {
    if (heightScale <= 0.0f) return vec3(0.0f);
    vec2 perDepth = parallaxUvPerDepth(viewTs, heightScale);
    int steps = parallaxStepCount(viewTs.z);
    float stepDepth = 1.0f / float(steps);
    float previousLayer = 0.0f;
    float previousSurface = 1.0f - parallaxHeight(uv);
    if (previousSurface <= 0.0f) return vec3(0.0f);  // the top of the relief: no offset
    for (int i = 1; i <= steps; ++i) {
        float layer = i == steps ? 1.0f : float(i) * stepDepth;
        float surface = 1.0f - parallaxHeight(uv + perDepth * layer);
        if (layer >= surface) {
            float above = previousSurface - previousLayer;  // > 0: the ray was above the surface
            float below = layer - surface;                  // >= 0: now it is at or below it
            float depth = mix(previousLayer, layer, above / (above + below));
            return vec3(perDepth * depth, depth);
        }
        previousLayer = layer;
        previousSurface = surface;
    }
    return vec3(perDepth, 1.0f);  // not reached: at depth 1 every surface is at or above the ray
}

// Fraction of light from tangent-space direction `lightTs` that reaches the relief at raw UV
// `uv` and depth `depth` (parallaxMarch's hit): the ray toward the light is marched up to the top
// of the relief; where the height field rises above it by Δ at a fraction f of the way, the
// occlusion is Δ·(1 − f), and the visibility 1 − occlusion / kParallaxShadowSoftness (soft:
// near occluders cast darker shadows than far ones, Tatarchuk 2006).
PBR_FN float parallaxShadow(vec2 uv, float depth, vec3 lightTs, float heightScale) {
    if (heightScale <= 0.0f || depth <= 0.0f || lightTs.z <= 0.0f) return 1.0f;
    float z = max(lightTs.z, kParallaxMinCos);
    vec2 perRise = vec2(lightTs.x, -lightTs.y) * (heightScale / z);
    int steps = parallaxStepCount(lightTs.z);
    float occlusion = 0.0f;
    for (int i = 1; i < steps; ++i) {
        float f = float(i) / float(steps);
        float rayDepth = depth * (1.0f - f);
        float surface = 1.0f - parallaxHeight(uv + perRise * (depth * f));
        occlusion = max(occlusion, (rayDepth - surface) * (1.0f - f));
    }
    return 1.0f - clamp(occlusion / kParallaxShadowSoftness, 0.0f, 1.0f);
}

PBR_END

#endif
