// Equirectangular (latitude-longitude) panoramas: the direction ↔ image mapping and bilinear
// lookup.
#pragma once

#include <glm/glm.hpp>

#include "environment/cubemap.h"
#include "image/image.h"

namespace pbr {

// u = 0.5 + atan2(d.z, d.x)/2π, v = acos(d.y)/π; image row 0 (v = 0) is +Y. The glTF Sample
// Viewer / three.js convention: the image centre is +X, u = 0.25 is −Z, u = 0.75 is +Z.
glm::vec2 panoramaUv(glm::vec3 dir);
glm::vec3 panoramaDirection(glm::vec2 uv);  // inverse of panoramaUv for unit directions

// Bilinear RGB lookup at uv, wrapping in u and clamping in v (texel centres at (i + ½)/width).
glm::vec3 samplePanorama(const Image& image, glm::vec2 uv);

// Resamples a panorama (RGBA, at least 2×1) into level 0 of `cube` by area: each texel is the
// bilinear panorama averaged over the texel's solid angle, with as many points as the panorama's
// local pixel density needs (many more toward the poles). Texels must already be sanitized.
void panoramaToCube(const Image& image, Cubemap& cube);

}  // namespace pbr
