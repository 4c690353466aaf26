#include "assets/normal_map_texels.h"

#include <algorithm>
#include <cmath>

namespace pbr {

void renormalizeNormalTexels(std::span<uint8_t> out) {
    const auto decode = [](uint8_t c) { return float(c) / 255.0f * 2.0f - 1.0f; };
    // Rounded to nearest by adding 0.5 (the value is non-negative): std::lround is a library call,
    // which made this loop cost 120 ms for a 2048² map.
    const auto encode = [](float v) { return uint8_t(std::clamp(v * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f + 0.5f); };
    for (size_t i = 0; i + 3 < out.size(); i += 4) {
        float x = decode(out[i]), y = decode(out[i + 1]), z = decode(out[i + 2]);
        const float length = std::sqrt(x * x + y * y + z * z);
        if (length < 0.05f) x = 0.0f, y = 0.0f, z = 1.0f;  // no direction left (e.g. 128,128,128)
        else {
            const float inverse = 1.0f / length;
            x *= inverse, y *= inverse, z *= inverse;
        }
        out[i] = encode(x);
        out[i + 1] = encode(y);
        out[i + 2] = encode(z);
    }
}

std::vector<uint8_t> renormalizedNormalTexels(const std::vector<uint8_t>& rgba) {
    std::vector<uint8_t> out(rgba);
    renormalizeNormalTexels(out);
    return out;
}

}  // namespace pbr
