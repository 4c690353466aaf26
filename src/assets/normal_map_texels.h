// Normal-map texels as unit vectors. Encoders (and JPEG) store tangent-space normals that are not
// unit length — DamagedHelmet's map averages 0.988, 5 % of its texels are below 0.96 — so a
// shortened mip-filtered normal would not measure the spread of normals it averages (Toksvig,
// docs/shading.md) unless mip 0 is renormalised first.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace pbr {

// Re-encodes RGBA8 texels (xyz = n·0.5 + 0.5) as the nearest 8-bit encoding of n/|n|; alpha is
// kept. A (near-)zero vector becomes +Z (the flat normal).
void renormalizeNormalTexels(std::span<uint8_t> rgba);  // in place
std::vector<uint8_t> renormalizedNormalTexels(const std::vector<uint8_t>& rgba);

}  // namespace pbr
