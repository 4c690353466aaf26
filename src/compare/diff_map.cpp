#include "compare/diff_map.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/codecs.h"


namespace pbr::compare {
namespace {

// Control points of a perceptually ordered black → purple → red → orange → pale-yellow ramp,
// chosen to resemble matplotlib's magma (sRGB, 0-255), interpolated linearly in sRGB.
constexpr std::array<std::array<float, 3>, 9> kRamp = {{{0, 0, 4},
                                                        {28, 16, 68},
                                                        {79, 18, 123},
                                                        {129, 37, 129},
                                                        {181, 54, 122},
                                                        {229, 80, 100},
                                                        {251, 135, 97},
                                                        {254, 194, 135},
                                                        {252, 253, 191}}};

std::string base64(const std::vector<uint8_t>& bytes) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const size_t n = std::min<size_t>(3, bytes.size() - i);
        uint32_t v = uint32_t(bytes[i]) << 16;
        if (n > 1) v |= uint32_t(bytes[i + 1]) << 8;
        if (n > 2) v |= bytes[i + 2];
        for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

std::vector<uint8_t> quantize(const Image& display) {
    std::vector<uint8_t> bytes(display.pixels.size());
    std::transform(display.pixels.begin(), display.pixels.end(), bytes.begin(), [](float v) {
        return uint8_t(std::isfinite(v) ? std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f) : 0);
    });
    return bytes;
}

}  // namespace

std::array<float, 3> magma(float t) {
    t = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 1.0f;
    const float pos = t * float(kRamp.size() - 1);
    const size_t i = std::min(size_t(pos), kRamp.size() - 2);
    const float f = pos - float(i);
    std::array<float, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = ((1.0f - f) * kRamp[i][k] + f * kRamp[i + 1][k]) / 255.0f;
    return c;
}

Image heatMap(const FlipMap& map, const std::vector<uint8_t>& mask) {
    Image out(map.width, map.height, 4);
    for (size_t i = 0; i < map.values.size(); ++i) {
        float* d = out.pixels.data() + i * 4;
        const bool masked = !mask.empty() && !mask[i];
        const std::array<float, 3> c =
            masked ? std::array<float, 3>{0.5f, 0.5f, 0.5f} : magma(map.values[i]);
        std::copy(c.begin(), c.end(), d);
        d[3] = 1.0f;
    }
    return out;
}

std::vector<uint8_t> encodePng(const Image& display) {
    const std::vector<uint8_t> bytes = quantize(display);
    return codec::encodePng(bytes.data(), display.width, display.height, display.channels, 6);
}

void writeDisplayPng(const std::filesystem::path& path, const Image& display) {
    const std::vector<uint8_t> png = encodePng(display);
    writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream f(temp, std::ios::binary);
        f.write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
        f.close();
        if (!f) throw InputError(path.string(), "cannot write PNG");
    });
}

std::string pngDataUri(const Image& display) {
    return "data:image/png;base64," + base64(encodePng(display));
}

}  // namespace pbr::compare
