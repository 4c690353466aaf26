// The length of a full mip chain: the one formula behind textures, cube maps and the split-sum
// prefiltered cube.
#pragma once

#include <algorithm>
#include <bit>

namespace pbr {

// floor(log2(max(width, height))) + 1: levels down to 1×1 (sizes below 1 count as 1).
constexpr int fullMipCount(int width, int height = 1) {
    return int(std::bit_width(unsigned(std::max({width, height, 1}))));
}

}  // namespace pbr
