#include "image/image_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/codecs.h"
#include "image/oiio_plugin.h"

namespace fs = std::filesystem;

static_assert(pbr::kMaxImagePixels == pbr::codec::kMaxDecodedPixels, "one pixel limit for every reader");

namespace pbr {
namespace {

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

// PNG, JPEG, EXR and HDR directly; anything else through OpenImageIO (loaded only then).
codec::Decoded decodeAs(const fs::path& path, bool headerOnly) {
    switch (codec::sniffFormat(path)) {
        case codec::Format::Png: return codec::readPng(path, headerOnly);
        case codec::Format::Jpeg: return codec::readJpeg(path, headerOnly);
        case codec::Format::Exr: return codec::readExr(path, headerOnly);
        case codec::Format::Hdr: return codec::readHdr(path, headerOnly);
        case codec::Format::Other: break;
    }
    codec::Decoded out;
    std::string error;
    if (!oiio::plugin().read(path.c_str(), headerOnly, out, error))
        throw InputError(path.string(), "cannot read image: " + error);
    return out;
}

// The header is read first, so that a file claiming more pixels than kMaxImagePixels (a 69-byte
// PNG can claim 65535²) is refused before anything is allocated.
codec::Decoded decode(const fs::path& path, bool headerOnly) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path.string(), "image file not found");
    if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), "image file is not a regular file");
    codec::Decoded header = decodeAs(path, true);
    const double pixels = double(header.width) * double(header.height);
    if (header.width <= 0 || header.height <= 0 || pixels > double(kMaxImagePixels))
        throw InputError(path.string(), "image of " + std::to_string(header.width) + "x" +
                                            std::to_string(header.height) + " pixels: the limit is " +
                                            std::to_string(kMaxImagePixels) + " pixels (16384x16384)");
    if (headerOnly) return header;
    try {
        return decodeAs(path, false);
    } catch (const std::bad_alloc&) {
        throw InputError(path.string(), "out of memory decoding an image of " + std::to_string(header.width) + "x" +
                                            std::to_string(header.height) + " pixels");
    }
}

Image readInto(const fs::path& path, bool linearize) {
    codec::Decoded raw = decode(path, false);
    const int srcChannels = raw.channels;
    if (!linearize) {
        Image image(raw.width, raw.height, srcChannels);
        image.pixels = std::move(raw.pixels);
        return image;
    }
    // Expand to RGBA: grey → RGB, missing alpha → 1; sRGB-decode integer (display) encodings.
    Image image(raw.width, raw.height, 4);
    const bool decodeSrgb = !raw.floatingPoint;
    const int colorChannels = srcChannels >= 3 ? 3 : 1;
    const bool hasAlpha = srcChannels == 2 || srcChannels >= 4;
    for (size_t i = 0; i < image.pixelCount(); ++i) {
        const float* s = raw.pixels.data() + i * srcChannels;
        float* d = image.pixels.data() + i * 4;
        for (int c = 0; c < 3; ++c) {
            const float v = s[colorChannels == 3 ? c : 0];
            d[c] = decodeSrgb ? srgbToLinear(v) : v;
        }
        d[3] = hasAlpha ? s[srcChannels == 2 ? 1 : 3] : 1.0f;
    }
    return image;
}

std::vector<std::string> defaultChannelNames(int channels) {
    static const char* const kNames[] = {"R", "G", "B", "A"};
    std::vector<std::string> names;
    for (int c = 0; c < channels; ++c) names.push_back(c < 4 ? kNames[c] : "channel" + std::to_string(c));
    return names;
}

}  // namespace

std::optional<OutputKind> outputKindFor(const fs::path& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".exr") return OutputKind::Exr;
    if (ext == ".png") return OutputKind::Png;
    return std::nullopt;
}

void writeExr(const fs::path& path, const Image& linear, const ImageMetadata& meta,
              const ExrOptions& options) {
    codec::ExrLayout layout{.channelNames = options.channelNames, .fullFloat = options.fullFloat};
    if (layout.channelNames.empty()) layout.channelNames = defaultChannelNames(linear.channels);
    PBR_CHECK(int(layout.channelNames.size()) == linear.channels, "one name per EXR channel");
    ImageMetadata attributes = meta;
    attributes["oiio:ColorSpace"] = "Linear";
    writeAtomically(path, [&](const fs::path& temp) {
        codec::writeExr(temp, path, linear.pixels.data(), linear.width, linear.height, layout, attributes);
    });
}

void writePng(const fs::path& path, const Image& linear, const ImageMetadata& meta,
              const DisplayOptions& options) {
    const std::vector<uint8_t> bytes = toDisplayBytes(linear, options.exposureEV, options.toneMapper, true);
    writeAtomically(path, [&](const fs::path& temp) {
        codec::writePng(temp, path, bytes.data(), linear.width, linear.height, linear.channels, meta,
                        std::clamp(options.pngCompression, 0, 9));
    });
}

ImageFileInfo imageFileInfo(const fs::path& path) {
    const codec::Decoded header = decode(path, true);
    return {header.width, header.height, header.channels, header.floatingPoint};
}

std::pair<int, int> imageDimensions(const fs::path& path) {
    const ImageFileInfo info = imageFileInfo(path);
    return {info.width, info.height};
}

std::string openImageIoVersion() {
    try {
        return oiio::plugin().version();
    } catch (const RenderError&) {
        return "unavailable (pbrender-oiio.so not found)";
    }
}

Image readImage(const fs::path& path) { return readInto(path, true); }
Image readImageRaw(const fs::path& path) { return readInto(path, false); }

}  // namespace pbr
