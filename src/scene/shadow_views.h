// Where each light's shadow map looks from: the light-space projections of a frame's shadow
// layers (docs/shading.md, Shadows). Plain math on the frame's lights and the scene's bounds, no
// device, so the fitting is tested on its own.
//
// - directional: one orthographic layer fitted to the bounding sphere of the scene;
// - spot up to kMaxSingleLayerSpotDeg: one perspective layer covering the cone;
// - point (and wider spots): six 90°+ perspective layers, one per cube face (+X −X +Y −Y +Z −Z),
//   widened by the PCF footprint so that filtering near a face's edge stays on that face.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "shared/gpu_types.h"

namespace pbr {

inline constexpr float kMaxSingleLayerSpotDeg = 60.0f;

struct ShadowPlan {
    std::vector<shader::ShadowView> views;  // one per layer
    int unshadowedLights = 0;  // lights that asked for a shadow but found no layers left
};

// Layers a light needs: 0 (no shadow), 1 or 6.
int shadowLayersOf(const shader::GpuLight& light);

// Gives every light whose cone.w is >= 0 (it casts a shadow) its first layer in cone.w, in order,
// while at most `maxLayers` are used; the others get -1. `lo`/`hi` bound the shadow casters and
// receivers in world space; `mapSize` and `pcfRadius` (texels) set the cube faces' widening.
ShadowPlan planShadowViews(std::vector<shader::GpuLight>& lights, glm::vec3 lo, glm::vec3 hi, int mapSize,
                           float pcfRadius, int maxLayers = shader::kMaxShadowLayers);

// Switches every light's shadow off (render.shadows false).
void disableShadows(std::vector<shader::GpuLight>& lights);

}  // namespace pbr
