#include "environment/panorama.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "environment/cube_fill.h"
#include "shared/constants.h"

namespace pbr {

using shader::kPi;

glm::vec2 panoramaUv(glm::vec3 d) {
    const float u = 0.5f + std::atan2(d.z, d.x) / (2.0f * kPi);
    const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
    return {u, v};
}

glm::vec3 panoramaDirection(glm::vec2 uv) {
    const float phi = (uv.x - 0.5f) * 2.0f * kPi, theta = uv.y * kPi;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

glm::vec3 samplePanorama(const Image& image, glm::vec2 uv) {
    const int w = image.width, h = image.height;
    const float fx = uv.x * float(w) - 0.5f, fy = uv.y * float(h) - 0.5f;
    const float x0f = std::floor(fx), y0f = std::floor(fy);
    const float tx = fx - x0f, ty = fy - y0f;
    // Wrap in u (longitude is periodic); clamp in v (the poles).
    const int x0 = ((int(x0f) % w) + w) % w, x1 = (x0 + 1) % w;
    const int y0 = std::clamp(int(y0f), 0, h - 1), y1 = std::clamp(int(y0f) + 1, 0, h - 1);
    const auto rgb = [&](int x, int y) {
        const float* p = image.at(x, y);
        return glm::vec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(rgb(x0, y0), rgb(x1, y0), tx), glm::mix(rgb(x0, y1), rgb(x1, y1), tx),
                    ty);
}

void panoramaToCube(const Image& image, Cubemap& cube) {
    PBR_CHECK(image.width >= 2 && image.height >= 1 && image.channels == 4,
              "panorama " + std::to_string(image.width) + "x" + std::to_string(image.height));
    // A cube texel spans 90°/size, a panorama texel 360°/width: supersample when the panorama is
    // finer than the cube so small bright features are averaged rather than aliased.
    const int ss = std::clamp((image.width + 4 * cube.size - 1) / (4 * cube.size), 1, 4);
    fillCubeFromDirections(cube, ss,
                           [&](glm::vec3 d) { return samplePanorama(image, panoramaUv(d)); });
}

}  // namespace pbr
