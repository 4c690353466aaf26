#include "assets/normal_map_texels.h"

#include <algorithm>
#include <cmath>

namespace pbr {

std::vector<uint8_t> renormalizedNormalTexels(const std::vector<uint8_t>& rgba) {
    std::vector<uint8_t> out(rgba);
    const auto decode = [](uint8_t c) { return float(c) / 255.0f * 2.0f - 1.0f; };
    const auto encode = [](float v) { return uint8_t(std::lround(std::clamp(v * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f)); };
    for (size_t i = 0; i + 3 < out.size(); i += 4) {
        float x = decode(out[i]), y = decode(out[i + 1]), z = decode(out[i + 2]);
        const float length = std::sqrt(x * x + y * y + z * z);
        if (length < 0.05f) x = 0.0f, y = 0.0f, z = 1.0f;  // no direction left (e.g. 128,128,128)
        else x /= length, y /= length, z /= length;
        out[i] = encode(x);
        out[i + 1] = encode(y);
        out[i + 2] = encode(z);
    }
    return out;
}

}  // namespace pbr
