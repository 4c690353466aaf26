#include "render/supersample.h"

#include <algorithm>

namespace pbr {

PixelFilterShape pixelFilterShape(PixelFilter filter) {
    switch (filter) {
        case PixelFilter::BlackmanHarris: return {"blackman-harris", 1.5f};
        case PixelFilter::Mitchell: return {"mitchell", 4.0f};
        case PixelFilter::Box: return {"box", 1.0f};
    }
    return {"blackman-harris", 1.5f};
}

std::vector<SupersampleTile> supersampleTiles(int width, int height, int tileSize) {
    std::vector<SupersampleTile> tiles;
    for (int y = 0; y < height; y += tileSize)
        for (int x = 0; x < width; x += tileSize)
            tiles.push_back({x, y, std::min(tileSize, width - x), std::min(tileSize, height - y)});
    return tiles;
}

glm::mat4 cropProjection(const glm::mat4& projection, int x0, int y0, int w, int h, int width, int height) {
    // Clip x of the frame maps to NDC 2·px/width − 1; the crop rescales about its centre c:
    // x' = s·(x − c·w_clip), as a matrix applied after the projection.
    const float sx = float(width) / float(w), sy = float(height) / float(h);
    const float cx = (2.0f * x0 + w) / float(width) - 1.0f, cy = (2.0f * y0 + h) / float(height) - 1.0f;
    glm::mat4 crop(1.0f);
    crop[0][0] = sx;
    crop[1][1] = sy;
    crop[3][0] = -sx * cx;
    crop[3][1] = -sy * cy;
    return crop * projection;
}

}  // namespace pbr
