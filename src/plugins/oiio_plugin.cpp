// pbrender-oiio.so: the OpenImageIO side of image/oiio_plugin.h, dlopen'ed on first use.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <limits>

#include "image/oiio_plugin.h"

namespace OIIO = OIIO_NAMESPACE;

namespace {

bool readImage(const char* path, bool headerOnly, pbr::codec::Decoded& out, std::string& error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        error = OIIO::geterror();
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    out.width = spec.width;
    out.height = spec.height;
    out.channels = spec.nchannels;
    out.floatingPoint = spec.format.is_floating_point();
    if (headerOnly) return true;
    out.pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, out.pixels.data())) {
        error = in->geterror();
        return false;
    }
    return true;
}

bool compareImages(const float* a, const float* b, int width, int height, int channels, int channelEnd,
                   pbr::oiio::CompareStats& out, std::string& error) {
    const OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
    const OIIO::ImageBuf bufA(spec, const_cast<float*>(a));
    const OIIO::ImageBuf bufB(spec, const_cast<float*>(b));
    OIIO::ROI roi = OIIO::get_roi(spec);
    roi.chend = channelEnd;
    // Thresholds are the caller's business; give OIIO none to fail on.
    constexpr float kNever = std::numeric_limits<float>::max();
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(bufA, bufB, kNever, kNever, roi);
    if (r.error) {
        error = OIIO::geterror();
        return false;
    }
    out = {r.meanerror, r.rms_error, r.maxerror, r.maxx, r.maxy, r.maxc};
    return true;
}

bool resizeImage(const float* src, int srcWidth, int srcHeight, float* dst, int dstWidth, int dstHeight,
                 const char* filter, float filterWidth, std::string& error) {
    using OIIO::ImageBuf, OIIO::ImageSpec, OIIO::TypeDesc;
    // Both buffers wrap the caller's memory: no copies.
    const ImageBuf in(ImageSpec(srcWidth, srcHeight, 4, TypeDesc::FLOAT), const_cast<float*>(src));
    ImageBuf out(ImageSpec(dstWidth, dstHeight, 4, TypeDesc::FLOAT), dst);
    if (OIIO::ImageBufAlgo::resize(out, in, filter, filterWidth)) return true;
    error = out.geterror();
    return false;
}

const char* version() { return OIIO_VERSION_STRING; }

const pbr::oiio::Plugin kPlugin{pbr::oiio::kPluginAbi, &readImage, &compareImages, &resizeImage, &version};

}  // namespace

extern "C" __attribute__((visibility("default"))) const pbr::oiio::Plugin* pbrender_oiio_plugin() {
    return &kPlugin;
}
