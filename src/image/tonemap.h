// Display transform for LDR outputs: exposure, a tone-mapping operator, then sRGB encoding.
#pragma once

#include <cstdint>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.h"

namespace pbr {

enum class ToneMapper {
    None,      // clamp to [0, 1]
    Reinhard,  // x / (1 + x) per channel
    Aces,      // Stephen Hill's fit of the ACES RRT + sRGB ODT
    Neutral,   // Khronos PBR Neutral: keeps base colours faithful up to ~0.8; the default
};

std::string_view toString(ToneMapper t);
std::optional<ToneMapper> parseToneMapper(std::string_view name);
std::vector<std::string> toneMapperNames();

// Applies `exposureEV` (scale by 2^EV) and the operator to linear RGB; result in [0, 1].
void toneMapPixel(const float* rgbIn, float* rgbOut, float exposureEV, ToneMapper op);

// The exact piecewise sRGB transfer functions (IEC 61966-2-1).
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

// Display-referred copy of `linear`: exposure + tone mapping + sRGB encoding; alpha unchanged.
Image toDisplay(const Image& linear, float exposureEV, ToneMapper op);

// The same as 8-bit values (rounded to nearest), in one pass over the pixels on all cores and
// without float copies of the image. With `straightAlpha`, colour is divided by alpha first (the
// renderer's radiance is premultiplied by coverage; PNG stores straight alpha).
std::vector<uint8_t> toDisplayBytes(const Image& linear, float exposureEV, ToneMapper op, bool straightAlpha);

}  // namespace pbr
