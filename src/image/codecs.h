// Readers and writers for the formats a render uses — PNG (libpng), JPEG (libjpeg-turbo), OpenEXR
// (OpenEXR) and Radiance HDR (stb_image) — called directly, so that rendering never loads
// OpenImageIO and its ~260 shared libraries (image/oiio_plugin.h serves every other format).
// Pixel values match OpenImageIO's reads of the same files (tests/image/codecs_test.cpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "image/image.h"

namespace pbr::codec {

enum class Format { Png, Jpeg, Exr, Hdr, Other };

// By the file's first bytes (not its name); Other when unreadable or another format.
Format sniffFormat(const std::filesystem::path& path);

struct Decoded {
    int width = 0, height = 0, channels = 0;
    bool floatingPoint = false;  // EXR, HDR: linear values; else an integer (display) encoding
    // width * height * channels; integers normalised to [0, 1] (v · 1/255, v · 1/65535) as
    // OpenImageIO does. Empty when only the header was read.
    std::vector<float> pixels;
};

// Each throws InputError naming the file. headerOnly: sizes and layout, no pixels.
Decoded readPng(const std::filesystem::path& path, bool headerOnly = false);
Decoded readJpeg(const std::filesystem::path& path, bool headerOnly = false);
// Channels R, G, B, A (those present; a lone Y is grey) first, then the others in file order.
Decoded readExr(const std::filesystem::path& path, bool headerOnly = false);
Decoded readHdr(const std::filesystem::path& path, bool headerOnly = false);

// The most pixels a decoder allocates for (16384²); image_io.h's kMaxImagePixels is the same.
inline constexpr long long kMaxDecodedPixels = 16384LL * 16384LL;

// A JPEG in memory (a glTF texture) straight to 8-bit RGBA (grey expanded, alpha 255) with
// libjpeg-turbo: 2-3× faster than stb_image, and the decoder OpenImageIO and browsers use. false
// with `error` set when it cannot be decoded.
bool decodeJpegRgba8(std::span<const uint8_t> bytes, int& width, int& height, std::vector<uint8_t>& rgba,
                     std::string& error);

// 8-bit PNG of `channels` (1-4) interleaved bytes, metadata as tEXt chunks, an sRGB chunk.
// zlibLevel 0-9; `target` names the file in errors (path may be a temporary name).
void writePng(const std::filesystem::path& path, const std::filesystem::path& target, const uint8_t* bytes,
              int width, int height, int channels, const ImageMetadata& meta, int zlibLevel);
std::vector<uint8_t> encodePng(const uint8_t* bytes, int width, int height, int channels, int zlibLevel);

struct ExrLayout {
    std::vector<std::string> channelNames;  // one per channel, in the order of the pixels
    bool fullFloat = false;                 // 32-bit float instead of half
};
// ZIP-compressed scanline EXR; metadata as string attributes.
void writeExr(const std::filesystem::path& path, const std::filesystem::path& target, const float* pixels,
              int width, int height, const ExrLayout& layout, const ImageMetadata& meta);

}  // namespace pbr::codec
