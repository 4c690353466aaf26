#include "image/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"

namespace fs = std::filesystem;
namespace OIIO = OIIO_NAMESPACE;

namespace pbr {
namespace {

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

OIIO::ImageSpec specFor(const Image& image, OIIO::TypeDesc type, const ImageMetadata& meta) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    if (image.channels == 4) spec.alpha_channel = 3;
    for (const auto& [key, value] : meta) spec.attribute(key, value);
    return spec;
}

void writeWithOiio(const fs::path& temp, const fs::path& target, const OIIO::ImageSpec& spec,
                   OIIO::TypeDesc srcType, const void* data) {
    auto out = OIIO::ImageOutput::create(target.string());
    if (!out) throw InputError(target.string(), "no image writer: " + OIIO::geterror());
    if (!out->open(temp.string(), spec) || !out->write_image(srcType, data) || !out->close())
        throw InputError(target.string(), "cannot write image: " + out->geterror());
}

Image readInto(const fs::path& path, bool linearize) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), "image file not found");
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw InputError(path.string(), "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int srcChannels = spec.nchannels;
    std::vector<float> raw(size_t(spec.width) * spec.height * srcChannels);
    if (!in->read_image(0, 0, 0, srcChannels, OIIO::TypeDesc::FLOAT, raw.data()))
        throw InputError(path.string(), "cannot decode image: " + in->geterror());
    const std::string colorspace = spec.get_string_attribute("oiio:ColorSpace");
    const bool isSrgb = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                        spec.format.basetype == OIIO::TypeDesc::UINT16 || colorspace == "sRGB";
    const bool floatFormat = spec.format.is_floating_point();
    in->close();

    if (!linearize) {
        Image image(spec.width, spec.height, srcChannels);
        image.pixels = std::move(raw);
        return image;
    }
    // Expand to RGBA: grey → RGB, missing alpha → 1; sRGB-decode integer (display) encodings.
    Image image(spec.width, spec.height, 4);
    const bool decode = isSrgb && !floatFormat;
    for (size_t i = 0; i < image.pixelCount(); ++i) {
        const float* s = raw.data() + i * srcChannels;
        float* d = image.pixels.data() + i * 4;
        const int colorChannels = srcChannels >= 3 ? 3 : 1;
        for (int c = 0; c < 3; ++c) {
            const float v = s[colorChannels == 3 ? c : 0];
            d[c] = decode ? srgbToLinear(v) : v;
        }
        const bool hasAlpha = srcChannels == 2 || srcChannels >= 4;
        d[3] = hasAlpha ? s[srcChannels == 2 ? 1 : 3] : 1.0f;
    }
    return image;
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
    OIIO::ImageSpec spec =
        specFor(linear, options.fullFloat ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF, meta);
    spec.attribute("compression", "zip");
    spec.attribute("oiio:ColorSpace", "Linear");
    if (!options.channelNames.empty()) {
        PBR_CHECK(int(options.channelNames.size()) == linear.channels, "one name per EXR channel");
        spec.channelnames = options.channelNames;
        spec.alpha_channel = 3;
        spec.z_channel = -1;
        for (int c = 0; c < linear.channels; ++c)
            if (options.channelNames[c] == "Z") spec.z_channel = c;
    }
    writeAtomically(path, [&](const fs::path& temp) {
        writeWithOiio(temp, path, spec, OIIO::TypeDesc::FLOAT, linear.pixels.data());
    });
}

void writePng(const fs::path& path, const Image& linear, const ImageMetadata& meta,
              const DisplayOptions& options) {
    // The renderer's radiance is premultiplied by coverage; PNG stores straight alpha.
    Image straight = linear;
    if (straight.channels == 4)
        for (size_t i = 0; i < straight.pixelCount(); ++i) {
            float* p = straight.pixels.data() + i * 4;
            if (p[3] > 0.0f && p[3] < 1.0f)
                for (int c = 0; c < 3; ++c) p[c] /= p[3];
        }
    const Image display = toDisplay(straight, options.exposureEV, options.toneMapper);
    std::vector<uint8_t> bytes(display.pixels.size());
    std::transform(display.pixels.begin(), display.pixels.end(), bytes.begin(),
                   [](float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); });
    OIIO::ImageSpec spec = specFor(display, OIIO::TypeDesc::UINT8, meta);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:UnassociatedAlpha", 1);  // already straight: OIIO must not divide again
    spec.attribute("png:compressionLevel", std::clamp(options.pngCompression, 0, 9));
    writeAtomically(path, [&](const fs::path& temp) {
        writeWithOiio(temp, path, spec, OIIO::TypeDesc::UINT8, bytes.data());
    });
}

std::pair<int, int> imageDimensions(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw InputError(path.string(), "cannot read image: " + OIIO::geterror());
    return {in->spec().width, in->spec().height};
}

Image readImage(const fs::path& path) { return readInto(path, true); }
Image readImageRaw(const fs::path& path) { return readInto(path, false); }

}  // namespace pbr
