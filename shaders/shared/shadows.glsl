// Shadow-map lookup (GLSL only: it samples textures). The layers and their projections come
// from src/scene/shadow_views.cpp; docs/shading.md (Shadows) gives the bias and filter choices.
// The including shader declares `shadowMap` (sampler2DArrayShadow) and `shadowViews[]`.
#ifndef PBR_SHADOWS_GLSL
#define PBR_SHADOWS_GLSL

#include "shared/gpu_types.h"

const float kShadowOffsetSlope = 1.5;     // ≥ √2: the grid's corner taps
const float kShadowOffsetConstant = 0.5;  // facets of smooth-shaded meshes

// The cube face (layer offset +X −X +Y −Y +Z −Z) whose frustum holds direction d from the light.
int shadowCubeFace(vec3 d) {
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x > 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y > 0.0 ? 2 : 3;
    return d.z > 0.0 ? 4 : 5;
}

// The layer's depth axis, pointing toward the light: a perspective layer stores depth along its
// view axis (a cube face's ±X/±Y/±Z, a spot's direction), not along the ray to p.
vec3 shadowDepthAxis(GpuLight light, bool cube, int face, vec3 l) {
    if (cube) {
        vec3 axis = vec3(0.0);
        axis[face / 2] = (face % 2 == 0) ? -1.0 : 1.0;  // faces +X −X +Y −Y +Z −Z look away from the light
        return axis;
    }
    return int(light.positionType.w) == kLightSpot ? -light.directionRange.xyz : l;
}

// Fraction of light `light` that reaches p (1 = lit), by percentage-closer filtering of its
// shadow layer: a 4×4 grid of bilinear comparisons spread over `pcfRadius` texels. A tap w
// texels from the centre (the grid's corners plus their bilinear neighbours reach
// w = √2 (pcfRadius + 1)) sees the receiver's own tilted surface w·tan θ nearer the light (θ from
// `ng` to the direction to the light or to the layer's depth axis, whichever is larger: off a
// perspective layer's centre the two differ by up to 45°); moving
// the receiver along the geometric normal `ng` by w·sin θ texels of world size clears it (the
// normal-offset bias: (pcfRadius + 1)(1.5 sin θ + 0.5) texels; the constant half covers the
// facets of tessellated curved surfaces, whose own normals differ from the smooth `ng`, and near
// normal incidence the slope terms vanish). The depth pass adds a slope-scaled bias of 1.5 texels
// to spare.
float shadowVisibility(GpuLight light, vec3 p, vec3 ng, vec3 l, float pcfRadius, float mapSize) {
    int first = int(light.cone.w);
    if (first < 0) return 1.0;
    bool cube = shadowViews[first].params.z != 0.0;
    int layer = cube ? first + shadowCubeFace(p - light.positionType.xyz) : first;
    ShadowView view = shadowViews[layer];
    vec4 clip = view.viewProj * vec4(p, 1.0);
    float texel = int(view.params.x) == kShadowPerspective ? view.params.y * clip.w : view.params.y;
    vec3 axis = shadowDepthAxis(light, cube, cube ? layer - first : 0, l);
    float cosTheta = clamp(min(dot(ng, l), dot(ng, axis)), 0.0, 1.0);
    float sinTheta = sqrt(1.0 - cosTheta * cosTheta);
    vec3 receiver = p + ng * (texel * (1.0 + pcfRadius) * (kShadowOffsetSlope * sinTheta + kShadowOffsetConstant));
    if (cube) {  // the offset may cross into the next face
        layer = first + shadowCubeFace(receiver - light.positionType.xyz);
        view = shadowViews[layer];
    }
    clip = view.viewProj * vec4(receiver, 1.0);
    if (clip.w <= 0.0) return 1.0;
    vec3 ndc = clip.xyz / clip.w;
    if (any(greaterThan(abs(ndc.xy), vec2(1.0))) || ndc.z > 1.0) return 1.0;  // outside the light's view
    vec2 uv = ndc.xy * 0.5 + 0.5;
    float spacing = pcfRadius / (1.5 * mapSize);
    float lit = 0.0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            vec2 offset = (vec2(i, j) - 1.5) * spacing;
            lit += texture(shadowMap, vec4(uv + offset, float(layer), ndc.z));
        }
    return lit / 16.0;
}

#endif
