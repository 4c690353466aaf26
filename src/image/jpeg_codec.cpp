// JPEG through libjpeg-turbo with its default decoding (islow IDCT, fancy upsampling), as
// OpenImageIO decodes it. Errors longjmp: setjmp callers keep only trivially destructible locals.
#include <cstddef>
#include <cstdio>
// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>

#include "core/error.h"
#include "image/codecs.h"

namespace fs = std::filesystem;

namespace pbr::codec {
namespace {

struct JpegError {
    jpeg_error_mgr base;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
};

void onJpegError(j_common_ptr cinfo) {
    auto* err = reinterpret_cast<JpegError*>(cinfo->err);
    (*cinfo->err->format_message)(cinfo, err->message);
    std::longjmp(err->jump, 1);
}

bool startJpeg(jpeg_decompress_struct& cinfo, JpegError& err, FILE* f) {
    if (setjmp(err.jump)) return false;
    jpeg_create_decompress(&cinfo);
    jpeg_stdio_src(&cinfo, f);
    jpeg_read_header(&cinfo, TRUE);
    // Grey stays grey, everything else (YCbCr, RGB, CMYK is refused below) becomes RGB.
    if (cinfo.jpeg_color_space != JCS_GRAYSCALE) cinfo.out_color_space = JCS_RGB;
    return true;
}

bool startJpegInMemory(jpeg_decompress_struct& cinfo, JpegError& err, std::span<const uint8_t> bytes) {
    if (setjmp(err.jump)) return false;
    jpeg_create_decompress(&cinfo);
    jpeg_mem_src(&cinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&cinfo, TRUE);
    cinfo.out_color_space = JCS_EXT_RGBA;  // libjpeg-turbo expands grey and YCbCr, alpha 255
    return true;
}

bool decodeJpeg(jpeg_decompress_struct& cinfo, JpegError& err, unsigned char* pixels, size_t rowBytes) {
    if (setjmp(err.jump)) return false;
    jpeg_start_decompress(&cinfo);
    while (cinfo.output_scanline < cinfo.output_height) {
        JSAMPROW row = pixels + rowBytes * cinfo.output_scanline;
        jpeg_read_scanlines(&cinfo, &row, 1);
    }
    jpeg_finish_decompress(&cinfo);
    return true;
}

// A decompressor whose errors longjmp to the setjmp of the function using it.
struct Decompressor {
    jpeg_decompress_struct cinfo{};
    JpegError err{};
    Decompressor() {
        cinfo.err = jpeg_std_error(&err.base);
        err.base.error_exit = onJpegError;
    }
    ~Decompressor() { jpeg_destroy_decompress(&cinfo); }
    Decompressor(const Decompressor&) = delete;
    Decompressor& operator=(const Decompressor&) = delete;
};

}  // namespace

bool decodeJpegRgba8(std::span<const uint8_t> bytes, int& width, int& height, std::vector<uint8_t>& rgba,
                     std::string& error) {
    Decompressor d;
    if (!startJpegInMemory(d.cinfo, d.err, bytes)) {
        error = d.err.message;
        return false;
    }
    if (d.cinfo.jpeg_color_space == JCS_CMYK || d.cinfo.jpeg_color_space == JCS_YCCK) {
        error = "CMYK JPEGs are not supported: convert it to RGB";
        return false;
    }
    width = int(d.cinfo.image_width), height = int(d.cinfo.image_height);
    const double pixels = double(width) * double(height);
    if (pixels > double(kMaxDecodedPixels)) {
        error = "JPEG of " + std::to_string(width) + "x" + std::to_string(height) + " pixels: the limit is 16384x16384";
        return false;
    }
    rgba.resize(size_t(width) * size_t(height) * 4);
    if (!decodeJpeg(d.cinfo, d.err, rgba.data(), size_t(width) * 4)) {
        error = d.err.message;
        return false;
    }
    return true;
}

Decoded readJpeg(const fs::path& path, bool headerOnly) {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
    Decompressor d;
    jpeg_decompress_struct& cinfo = d.cinfo;
    JpegError& err = d.err;
    if (!startJpeg(cinfo, err, f.get()))
        throw InputError(path.string(), std::string("cannot read JPEG: ") + err.message);
    if (cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK)
        throw InputError(path.string(), "CMYK JPEGs are not supported: convert it to RGB");
    Decoded out;
    out.width = int(cinfo.image_width), out.height = int(cinfo.image_height);
    out.channels = cinfo.out_color_space == JCS_GRAYSCALE ? 1 : 3;
    if (headerOnly) return out;
    const size_t rowBytes = size_t(out.width) * size_t(out.channels);
    std::vector<unsigned char> bytes(rowBytes * size_t(out.height));
    if (!decodeJpeg(cinfo, err, bytes.data(), rowBytes))
        throw InputError(path.string(), std::string("cannot decode JPEG: ") + err.message);
    out.pixels.resize(bytes.size());
    for (size_t i = 0; i < bytes.size(); ++i) out.pixels[i] = float(bytes[i]) * (1.0f / 255.0f);
    return out;
}

}  // namespace pbr::codec
