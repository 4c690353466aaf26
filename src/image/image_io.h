// Reading and writing image files: PNG, JPEG, EXR and HDR directly (image/codecs.h), every other
// format OpenImageIO reads through its module (image/oiio_plugin.h). Output kind is chosen by extension.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "image/image.h"
#include "image/tonemap.h"

namespace pbr {

enum class OutputKind { Exr, Png };

// The kind for a path's extension (.exr, .png, case-insensitive); nullopt if unsupported.
std::optional<OutputKind> outputKindFor(const std::filesystem::path& path);

struct ExrOptions {
    bool fullFloat = false;  // 32-bit float channels instead of half
    // Names of all channels (e.g. R G B A basecolor.R ... Z); empty = R G B A.
    std::vector<std::string> channelNames;
};

struct DisplayOptions {
    float exposureEV = 0.0f;
    ToneMapper toneMapper = ToneMapper::Neutral;
    // zlib level 0-9 (with the Paeth row filter). 2: a 2048² render encodes in 265 ms instead of
    // libpng's default (6, adaptive filters) 975 ms, for 19 % larger files (bench/README.md).
    int pngCompression = 2;
};

// Linear, scene-referred radiance; RGBA half unless options.fullFloat. Atomic.
void writeExr(const std::filesystem::path& path, const Image& linear, const ImageMetadata& meta,
              const ExrOptions& options = {});

// 8-bit sRGB after exposure and tone mapping, with straight (unassociated) alpha as PNG
// defines it: colour is un-premultiplied before tone mapping. Atomic.
void writePng(const std::filesystem::path& path, const Image& linear, const ImageMetadata& meta,
              const DisplayOptions& options = {});

// The most pixels an image file may hold (16384²): larger claims are refused before decoding.
inline constexpr long long kMaxImagePixels = 16384LL * 16384LL;

// Reads PNG, JPEG, EXR, HDR or any format OpenImageIO knows into linear float RGBA (PNG/JPG/8-bit data is sRGB-decoded;
// missing alpha becomes 1). Throws InputError naming the file, also for more than kMaxImagePixels.
Image readImage(const std::filesystem::path& path);

// Width and height from the file header, without decoding pixels. Throws InputError.
std::pair<int, int> imageDimensions(const std::filesystem::path& path);

// What the file stores, from its header: size, channel count, floating-point samples or not.
struct ImageFileInfo {
    int width = 0, height = 0, channels = 0;
    bool floatingPoint = false;
};
ImageFileInfo imageFileInfo(const std::filesystem::path& path);

// OpenImageIO's version from its module (loading it), or why it is unavailable.
std::string openImageIoVersion();
struct CodecVersions {
    std::string png, jpeg, exr;
};
CodecVersions imageCodecVersions();

// Like readImage but keeps the channel count and encoding (for data textures and tests).
Image readImageRaw(const std::filesystem::path& path);

}  // namespace pbr
