// Supersampling (render.supersample): the frame is rendered at s × s samples per pixel in tiles,
// each with a margin the reconstruction filter reaches into, and filtered down tile by tile, so
// device and host memory stay bounded by the tile size at any image size. No device here.
#pragma once

#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace pbr {

// The filter's OIIO name and full width in output pixels. Blackman-Harris at 1.5 px is Cycles'
// default pixel filter (the reference renderer of docs/shading.md); Mitchell-Netravali at OIIO's
// 4 px; box at 1 px (the plain average of the pixel's samples).
struct PixelFilterShape {
    std::string_view name;
    float width;
};
PixelFilterShape pixelFilterShape(PixelFilter filter);

// One tile: the output pixels [x, x + width) × [y, y + height) it delivers. It is rendered with
// `margin` more output pixels on every side (the filter's reach), past the frame's edge too.
struct SupersampleTile {
    int x = 0, y = 0, width = 0, height = 0;
};
inline constexpr int kSupersampleTileSize = 256;  // output pixels per tile side
inline constexpr int kSupersampleMargin = 2;      // ≥ half the widest filter (Mitchell, 4 px)

// Tiles covering a width × height frame, row by row; all but the last row and column are
// tileSize square.
std::vector<SupersampleTile> supersampleTiles(int width, int height, int tileSize = kSupersampleTileSize);

// The projection that maps output pixels [x0, x0 + w) × [y0, y0 + h) of a width × height frame
// (Vulkan clip space, y down) onto the whole viewport: the frame's camera, cropped.
glm::mat4 cropProjection(const glm::mat4& projection, int x0, int y0, int w, int h, int width, int height);

}  // namespace pbr
