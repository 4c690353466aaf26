#include "image/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/mip_levels.h"
#include "image/tonemap.h"

namespace pbr {
namespace {

// sRGB decode of every byte, and encode of linear light quantised to 16 bits (finer than an
// 8-bit step everywhere: the steepest slope, 12.92, moves 1/65535 by 0.05 of a step).
struct SrgbTables {
    std::array<float, 256> toLinear;
    std::vector<uint8_t> fromLinear16;
    SrgbTables() : fromLinear16(65536) {
        for (int i = 0; i < 256; ++i) toLinear[size_t(i)] = srgbToLinear(float(i) / 255.0f);
        for (int i = 0; i < 65536; ++i)
            fromLinear16[size_t(i)] = uint8_t(std::lround(linearToSrgb(float(i) / 65535.0f) * 255.0f));
    }
};

const SrgbTables& srgbTables() {
    static const SrgbTables tables;
    return tables;
}

void downsample(const uint8_t* src, int sw, int sh, uint8_t* dst, int dw, int dh, bool srgb) {
    const SrgbTables* t = srgb ? &srgbTables() : nullptr;
    for (int y = 0; y < dh; ++y) {
        const int y0 = std::min(2 * y, sh - 1), y1 = std::min(2 * y + 1, sh - 1);
        const uint8_t* row0 = src + size_t(y0) * size_t(sw) * 4;
        const uint8_t* row1 = src + size_t(y1) * size_t(sw) * 4;
        uint8_t* out = dst + size_t(y) * size_t(dw) * 4;
        for (int x = 0; x < dw; ++x) {
            const size_t x0 = size_t(std::min(2 * x, sw - 1)) * 4, x1 = size_t(std::min(2 * x + 1, sw - 1)) * 4;
            for (size_t c = 0; c < 4; ++c) {
                if (t && c < 3) {
                    const float sum = t->toLinear[row0[x0 + c]] + t->toLinear[row0[x1 + c]] +
                                      t->toLinear[row1[x0 + c]] + t->toLinear[row1[x1 + c]];
                    out[size_t(x) * 4 + c] = t->fromLinear16[size_t(sum * (65535.0f / 4.0f) + 0.5f)];
                } else {
                    const unsigned sum = unsigned(row0[x0 + c]) + row0[x1 + c] + row1[x0 + c] + row1[x1 + c];
                    out[size_t(x) * 4 + c] = uint8_t((sum + 2) / 4);
                }
            }
        }
    }
}

}  // namespace

std::vector<size_t> rgba8MipOffsets(int width, int height) {
    std::vector<size_t> offsets{0};
    for (int m = 0; m < fullMipCount(width, height); ++m)
        offsets.push_back(offsets.back() + size_t(std::max(1, width >> m)) * size_t(std::max(1, height >> m)) * 4);
    return offsets;
}

void buildRgba8Mips(std::span<uint8_t> chain, int width, int height, bool srgb) {
    const std::vector<size_t> offsets = rgba8MipOffsets(width, height);
    PBR_CHECK(width > 0 && height > 0 && chain.size() >= offsets.back(), "buildRgba8Mips: chain too small");
    for (size_t m = 1; m + 1 < offsets.size(); ++m) {
        const int sw = std::max(1, width >> (m - 1)), sh = std::max(1, height >> (m - 1));
        downsample(chain.data() + offsets[m - 1], sw, sh, chain.data() + offsets[m], std::max(1, width >> m),
                   std::max(1, height >> m), srgb);
    }
}

}  // namespace pbr
