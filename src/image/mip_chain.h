// The mip chain of an 8-bit RGBA texture, built on the CPU. On a software Vulkan driver one
// linear blit per level costs more than the whole chain does here, and levels of several textures
// can be built on all cores while nothing waits on the device.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace pbr {

// Byte offsets of levels 0 .. fullMipCount(width, height) - 1 of a tightly packed RGBA8 chain,
// each level max(1, size >> level) on a side, and the chain's total size as the last entry.
std::vector<size_t> rgba8MipOffsets(int width, int height);

// Fills levels 1.. of `chain` (laid out as rgba8MipOffsets says) from level 0, which the caller
// has written. Each texel is the mean of the 2×2 texels below it (edge texels repeat where a side
// is odd or 1). With `srgb`, colour is averaged in linear light and re-encoded, as a blit of an
// sRGB-format image does; alpha and non-sRGB data are averaged as stored. Rounded to nearest.
void buildRgba8Mips(std::span<uint8_t> chain, int width, int height, bool srgb);

}  // namespace pbr
