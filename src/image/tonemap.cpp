#include "image/tonemap.h"

#include "core/parallel_for.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pbr {
namespace {

struct Named {
    ToneMapper op;
    std::string_view name;
};
constexpr std::array kNames = {Named{ToneMapper::None, "none"}, Named{ToneMapper::Reinhard, "reinhard"},
                               Named{ToneMapper::Aces, "aces"}, Named{ToneMapper::Neutral, "neutral"}};

float saturate(float x) { return std::clamp(x, 0.0f, 1.0f); }

// Stephen Hill's ACES fit (RRT + ODT), as in the glTF Sample Viewer: sRGB → ACES AP1-ish input
// matrix, rational curve, output matrix back to linear sRGB.
void acesHill(const float* in, float* out) {
    static constexpr float kIn[3][3] = {{0.59719f, 0.35458f, 0.04823f},
                                        {0.07600f, 0.90834f, 0.01566f},
                                        {0.02840f, 0.13383f, 0.83777f}};
    static constexpr float kOut[3][3] = {{1.60475f, -0.53108f, -0.07367f},
                                         {-0.10208f, 1.10813f, -0.00605f},
                                         {-0.00327f, -0.07276f, 1.07602f}};
    float v[3], w[3];
    for (int r = 0; r < 3; ++r) v[r] = kIn[r][0] * in[0] + kIn[r][1] * in[1] + kIn[r][2] * in[2];
    for (float& c : v) {
        const float a = c * (c + 0.0245786f) - 0.000090537f;
        const float b = c * (0.983729f * c + 0.4329510f) + 0.238081f;
        c = a / b;
    }
    for (int r = 0; r < 3; ++r) w[r] = kOut[r][0] * v[0] + kOut[r][1] * v[1] + kOut[r][2] * v[2];
    for (int i = 0; i < 3; ++i) out[i] = saturate(w[i]);
}

// Khronos PBR Neutral tone mapper (Khronos 3D Commerce, 2024 reference implementation).
void khronosNeutral(const float* in, float* out) {
    constexpr float kStartCompression = 0.8f - 0.04f;
    constexpr float kDesaturation = 0.15f;
    float c[3] = {in[0], in[1], in[2]};
    const float x = std::min({c[0], c[1], c[2]});
    const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    for (float& v : c) v -= offset;
    const float peak = std::max({c[0], c[1], c[2]});
    if (peak < kStartCompression) {
        for (int i = 0; i < 3; ++i) out[i] = saturate(c[i]);
        return;
    }
    constexpr float d = 1.0f - kStartCompression;
    const float newPeak = 1.0f - d * d / (peak + d - kStartCompression);
    for (float& v : c) v *= newPeak / peak;
    const float g = 1.0f - 1.0f / (kDesaturation * (peak - newPeak) + 1.0f);
    for (int i = 0; i < 3; ++i) out[i] = saturate(c[i] * (1.0f - g) + newPeak * g);
}

}  // namespace

std::string_view toString(ToneMapper t) {
    for (const Named& n : kNames)
        if (n.op == t) return n.name;
    return "?";
}

std::optional<ToneMapper> parseToneMapper(std::string_view name) {
    for (const Named& n : kNames)
        if (n.name == name) return n.op;
    return std::nullopt;
}

std::vector<std::string> toneMapperNames() {
    std::vector<std::string> names;
    for (const Named& n : kNames) names.emplace_back(n.name);
    return names;
}

void toneMapPixel(const float* rgbIn, float* rgbOut, float exposureEV, ToneMapper op) {
    const float scale = std::exp2(exposureEV);
    float c[3];
    for (int i = 0; i < 3; ++i) {
        const float v = rgbIn[i] * scale;
        c[i] = std::isfinite(v) ? std::max(v, 0.0f) : (v > 0 ? 65504.0f : 0.0f);
    }
    switch (op) {
        case ToneMapper::None:
            for (int i = 0; i < 3; ++i) rgbOut[i] = saturate(c[i]);
            break;
        case ToneMapper::Reinhard:
            for (int i = 0; i < 3; ++i) rgbOut[i] = c[i] / (1.0f + c[i]);
            break;
        case ToneMapper::Aces: acesHill(c, rgbOut); break;
        case ToneMapper::Neutral: khronosNeutral(c, rgbOut); break;
    }
}

float linearToSrgb(float v) {
    v = saturate(v);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::vector<uint8_t> toDisplayBytes(const Image& linear, float exposureEV, ToneMapper op, bool straightAlpha) {
    const int channels = linear.channels;
    std::vector<uint8_t> bytes(linear.pixels.size());
    const auto quantize = [](float v) { return uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    constexpr int kRowsPerTask = 32;
    parallelFor(size_t((linear.height + kRowsPerTask - 1) / kRowsPerTask), [&](size_t task) {
        const size_t first = task * kRowsPerTask * size_t(linear.width);
        const size_t last = std::min(linear.pixelCount(), first + kRowsPerTask * size_t(linear.width));
        for (size_t i = first; i < last; ++i) {
            const float* src = linear.pixels.data() + i * size_t(channels);
            uint8_t* dst = bytes.data() + i * size_t(channels);
            if (channels < 3) {
                for (int c = 0; c < channels; ++c) dst[c] = quantize(linearToSrgb(src[c]));
                continue;
            }
            float rgb[3] = {src[0], src[1], src[2]};
            if (straightAlpha && channels == 4 && src[3] > 0.0f && src[3] < 1.0f)
                for (float& v : rgb) v /= src[3];
            float mapped[3];
            toneMapPixel(rgb, mapped, exposureEV, op);
            for (int c = 0; c < 3; ++c) dst[c] = quantize(linearToSrgb(mapped[c]));
            for (int c = 3; c < channels; ++c) dst[c] = quantize(src[c]);
        }
    });
    return bytes;
}

Image toDisplay(const Image& linear, float exposureEV, ToneMapper op) {
    Image out(linear.width, linear.height, linear.channels);
    for (size_t i = 0; i < linear.pixelCount(); ++i) {
        const float* src = linear.pixels.data() + i * linear.channels;
        float* dst = out.pixels.data() + i * linear.channels;
        if (linear.channels >= 3) {
            toneMapPixel(src, dst, exposureEV, op);
            for (int c = 0; c < 3; ++c) dst[c] = linearToSrgb(dst[c]);
            for (int c = 3; c < linear.channels; ++c) dst[c] = saturate(src[c]);
        } else {
            for (int c = 0; c < linear.channels; ++c) dst[c] = linearToSrgb(src[c]);
        }
    }
    return out;
}

}  // namespace pbr
