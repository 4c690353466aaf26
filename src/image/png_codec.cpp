// PNG through libpng. libpng reports errors by longjmp: every function that calls setjmp keeps
// only trivially destructible locals, and C++ objects live in the callers.
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.h"
#include "image/codecs.h"

namespace fs = std::filesystem;

namespace pbr::codec {
namespace {

struct PngState {
    png_structp png = nullptr;
    png_infop info = nullptr;
    char message[256] = "";
    png_alloc_size_t refused = 0;  // the largest allocation refused (kMaxPngAllocation)
};

// libpng allocates a chunk's claimed length before reading it: a 250-byte file whose text chunk
// claims 1 GiB made it allocate and clear 1 GiB. None of its own buffers needs more than its 8 MB
// chunk ceiling plus a few rows (the pixels are in our buffer), so larger requests are refused.
constexpr png_alloc_size_t kMaxPngAllocation = 32u << 20;

png_voidp pngMalloc(png_structp png, png_alloc_size_t size) {
    if (size > kMaxPngAllocation) {
        auto* state = static_cast<PngState*>(png_get_mem_ptr(png));
        state->refused = std::max(state->refused, size);
        return nullptr;
    }
    return std::malloc(size);
}

void pngFree(png_structp, png_voidp p) { std::free(p); }

// The reason a read failed, as libpng said it; after a refused allocation libpng's last words
// are about whatever it read next, so the claim is named instead.
std::string readFailure(const PngState& s) {
    if (s.refused)
        return "a chunk claims " + std::to_string(s.refused) +
               " bytes, more than a PNG chunk may hold (" +
               std::to_string(kMaxPngAllocation >> 20) + " MiB); the file is damaged";
    return s.message;
}

void onPngError(png_structp png, png_const_charp text) {
    auto* state = static_cast<PngState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", text ? text : "libpng error");
    std::longjmp(png_jmpbuf(png), 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // e.g. "iCCP: known incorrect sRGB profile"

struct FileCloser {
    void operator()(FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<FILE, FileCloser>;

File openFile(const fs::path& path, const char* mode, const fs::path& target) {
    File f(std::fopen(path.c_str(), mode));
    if (!f) throw InputError(target.string(), std::string("cannot open: ") + std::strerror(errno));
    return f;
}

// Reads the header and sets up expansion to 8 or 16 bits per channel, no palette, tRNS as alpha.
bool readPngHeader(PngState& s, FILE* f, png_uint_32& w, png_uint_32& h, int& channels, int& depth) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    png_init_io(s.png, f);
    png_read_info(s.png, s.info);
    const int colorType = png_get_color_type(s.png, s.info);
    if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
    if (colorType == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(s.png, s.info) < 8)
        png_set_expand_gray_1_2_4_to_8(s.png);
    if (png_get_valid(s.png, s.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(s.png);
    if (png_get_bit_depth(s.png, s.info) == 16) png_set_swap(s.png);  // native little-endian shorts
    png_set_interlace_handling(s.png);
    png_read_update_info(s.png, s.info);
    w = png_get_image_width(s.png, s.info);
    h = png_get_image_height(s.png, s.info);
    channels = png_get_channels(s.png, s.info);
    depth = png_get_bit_depth(s.png, s.info);
    return true;
}

bool readPngRows(PngState& s, png_bytepp rows) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    png_read_image(s.png, rows);
    png_read_end(s.png, nullptr);
    return true;
}

struct PngWrite {
    const uint8_t* bytes;
    int width, height, channels, level;
    const ImageMetadata* meta;
};

bool writePngStream(PngState& s, const PngWrite& job, png_bytepp rows, png_textp texts, int textCount) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    static constexpr int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                          PNG_COLOR_TYPE_RGB_ALPHA};
    png_set_IHDR(s.png, s.info, png_uint_32(job.width), png_uint_32(job.height), 8, kColorTypes[job.channels - 1],
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(s.png, job.level);
    // One filter instead of libpng's adaptive choice among five: a third faster at level 2 and
    // as small (the Paeth predictor suits rendered images' smooth gradients).
    png_set_filter(s.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
    png_set_sRGB_gAMA_and_cHRM(s.png, s.info, PNG_sRGB_INTENT_PERCEPTUAL);
    if (textCount > 0) png_set_text(s.png, s.info, texts, textCount);
    png_write_info(s.png, s.info);
    png_write_image(s.png, rows);
    png_write_end(s.png, nullptr);
    return true;
}

void writePngTo(PngState& s, const PngWrite& job, const fs::path& target) {
    std::vector<png_bytep> rows(size_t(job.height));
    const size_t stride = size_t(job.width) * size_t(job.channels);
    for (int y = 0; y < job.height; ++y) rows[size_t(y)] = const_cast<png_bytep>(job.bytes + stride * size_t(y));
    std::vector<png_text> texts;
    if (job.meta)
        for (const auto& [key, value] : *job.meta) {
            png_text t{};
            t.compression = PNG_TEXT_COMPRESSION_NONE;
            t.key = const_cast<char*>(key.c_str());  // libpng copies; keys longer than 79 are an error
            t.text = const_cast<char*>(value.c_str());
            if (key.size() <= 79) texts.push_back(t);
        }
    if (!writePngStream(s, job, rows.data(), texts.data(), int(texts.size())))
        throw InputError(target.string(), std::string("cannot write PNG: ") + s.message);
}

// libpng's write structures for one image, destroyed with it.
struct PngWriteState : PngState {
    PngWriteState() {
        png = png_create_write_struct(PNG_LIBPNG_VER_STRING, static_cast<PngState*>(this), onPngError, onPngWarning);
        info = png ? png_create_info_struct(png) : nullptr;
        if (!info) {
            png_destroy_write_struct(&png, nullptr);
            throw RenderError("libpng: out of memory");
        }
    }
    ~PngWriteState() { png_destroy_write_struct(&png, &info); }
    PngWriteState(const PngWriteState&) = delete;
    PngWriteState& operator=(const PngWriteState&) = delete;
};

void checkWriteArgs(int width, int height, int channels, const fs::path& target) {
    PBR_CHECK(width > 0 && height > 0 && channels >= 1 && channels <= 4,
              target.string() + ": PNG of " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                  std::to_string(channels));
}

}  // namespace

Decoded readPng(const fs::path& path, bool headerOnly) {
    File f = openFile(path, "rb", path);
    PngState s;
    s.png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, &s, onPngError, onPngWarning, &s,
                                     pngMalloc, pngFree);
    s.info = s.png ? png_create_info_struct(s.png) : nullptr;
    PBR_CHECK(s.info != nullptr, "libpng: out of memory");
    struct Destroy {
        PngState& s;
        ~Destroy() { png_destroy_read_struct(&s.png, &s.info, nullptr); }
    } destroy{s};
    png_uint_32 w = 0, h = 0;
    int channels = 0, depth = 0;
    if (!readPngHeader(s, f.get(), w, h, channels, depth))
        throw InputError(path.string(), "cannot read PNG: " + readFailure(s));
    Decoded out;
    out.width = int(w), out.height = int(h), out.channels = channels;
    if (headerOnly) return out;
    const size_t rowBytes = size_t(w) * size_t(channels) * size_t(depth / 8);
    std::vector<uint8_t> raw(rowBytes * h);
    std::vector<png_bytep> rows(h);
    for (png_uint_32 y = 0; y < h; ++y) rows[y] = raw.data() + rowBytes * y;
    if (!readPngRows(s, rows.data()))
        throw InputError(path.string(), "cannot decode PNG: " + readFailure(s));
    const size_t n = size_t(w) * h * size_t(channels);
    out.pixels.resize(n);
    if (depth == 16) {
        for (size_t i = 0; i < n; ++i) {
            uint16_t v;
            std::memcpy(&v, raw.data() + 2 * i, 2);
            out.pixels[i] = float(v) * (1.0f / 65535.0f);
        }
    } else {
        for (size_t i = 0; i < n; ++i) out.pixels[i] = float(raw[i]) * (1.0f / 255.0f);
    }
    return out;
}

void writePng(const fs::path& path, const fs::path& target, const uint8_t* bytes, int width, int height,
              int channels, const ImageMetadata& meta, int zlibLevel) {
    checkWriteArgs(width, height, channels, target);
    File f = openFile(path, "wb", target);
    PngWriteState s;
    png_init_io(s.png, f.get());
    writePngTo(s, {bytes, width, height, channels, zlibLevel, &meta}, target);
    if (std::fflush(f.get()) != 0 || std::ferror(f.get()))
        throw InputError(target.string(), std::string("cannot write PNG: ") + std::strerror(errno));
}

std::vector<uint8_t> encodePng(const uint8_t* bytes, int width, int height, int channels, int zlibLevel) {
    checkWriteArgs(width, height, channels, "PNG in memory");
    std::vector<uint8_t> out;
    PngWriteState s;
    png_set_write_fn(
        s.png, &out,
        [](png_structp png, png_bytep data, png_size_t size) {
            auto* v = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
            v->insert(v->end(), data, data + size);
        },
        [](png_structp) {});
    writePngTo(s, {bytes, width, height, channels, zlibLevel, nullptr}, "PNG in memory");
    return out;
}

}  // namespace pbr::codec
