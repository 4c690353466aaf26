// OpenEXR through its own C++ API (scanline and tiled files, first part), and Radiance HDR
// through stb_image.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfThreading.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <thread>
#include <vector>

#include "core/error.h"
#include "image/codecs.h"
#include "image/exr_header_check.h"

// stb_image allocates through these, so that a decode abandoned by an exception (HdrReader) can
// free what it had allocated.
namespace {
void* stbMalloc(size_t size);
[[maybe_unused]] void* stbRealloc(void* p, size_t size);
void stbFree(void* p);
}  // namespace
#define STBI_MALLOC(size) stbMalloc(size)
#define STBI_REALLOC(p, size) stbRealloc(p, size)
#define STBI_FREE(p) stbFree(p)
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_HDR
#define STBI_NO_STDIO_WRITE
#include <stb/stb_image.h>

namespace fs = std::filesystem;

namespace {

thread_local std::vector<void*>* stbLive = nullptr;  // while a readHdr runs: its live allocations

void* stbMalloc(size_t size) {
    void* p = std::malloc(size);
    if (p && stbLive) stbLive->push_back(p);
    return p;
}

void stbForget(void* p) {
    if (!p || !stbLive) return;
    auto it = std::find(stbLive->begin(), stbLive->end(), p);
    if (it != stbLive->end()) stbLive->erase(it);
}

[[maybe_unused]] void* stbRealloc(void* p, size_t size) {  // the HDR decoder never reallocates
    void* q = std::realloc(p, size);
    if (q) {
        stbForget(p);
        if (stbLive) stbLive->push_back(q);
    }
    return q;
}

void stbFree(void* p) {
    stbForget(p);
    std::free(p);
}

}  // namespace

namespace pbr::codec {
namespace {

// stb_image's Radiance decoder reads a zero byte for every read past the end of the data, and a
// run-length scanline cut short then loops forever on "copy 0 bytes" (fuzz_image: a 119-byte file
// hung). The file is therefore read through callbacks that throw when asked for bytes past its
// end: stb_image only asks for more when it needs more than the file has, so that is truncation.
struct HdrTruncated {};

struct HdrReader {
    FILE* file;
    std::vector<void*> live;  // stb_image's allocations, freed here if the decode is abandoned
    explicit HdrReader(FILE* f) : file(f) { stbLive = &live; }
    ~HdrReader() {
        stbLive = nullptr;
        for (void* p : live) std::free(p);
    }
    static stbi_io_callbacks callbacks() {
        return {[](void* user, char* data, int size) -> int {
                    const size_t n = std::fread(data, 1, size_t(size), static_cast<HdrReader*>(user)->file);
                    if (n == 0) throw HdrTruncated{};
                    return int(n);
                },
                [](void* user, int n) { std::fseek(static_cast<HdrReader*>(user)->file, n, SEEK_CUR); },
                [](void* user) -> int { return std::feof(static_cast<HdrReader*>(user)->file); }};
    }
};

// R, G, B, A (or Y, A) first, then the rest in file order: what readImage's RGBA expansion expects.
std::vector<std::string> channelOrder(const Imf::ChannelList& list) {
    std::vector<std::string> names, first, rest;
    for (auto it = list.begin(); it != list.end(); ++it) names.emplace_back(it.name());
    const bool rgb = list.findChannel("R") || list.findChannel("G") || list.findChannel("B");
    const std::vector<std::string> lead = rgb ? std::vector<std::string>{"R", "G", "B", "A"}
                                              : std::vector<std::string>{"Y", "A"};
    for (const std::string& want : lead)
        if (std::find(names.begin(), names.end(), want) != names.end()) first.push_back(want);
    for (const std::string& n : names)
        if (std::find(first.begin(), first.end(), n) == first.end()) rest.push_back(n);
    first.insert(first.end(), rest.begin(), rest.end());
    return first;
}

// OpenEXR (de)compresses blocks of scanlines on its global thread pool, which is empty unless set.
int exrThreads() {
    static const int threads = [] {
        Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency())));
        return Imf::globalThreadCount();
    }();
    return threads;
}

}  // namespace

Decoded readExr(const fs::path& path, bool headerOnly) {
    checkExrAttributeSizes(path);  // before OpenEXR allocates what the header claims
    try {
        Imf::InputFile file(path.c_str(), exrThreads());
        const Imath::Box2i dw = file.header().dataWindow();
        const std::vector<std::string> names = channelOrder(file.header().channels());
        Decoded out;
        out.width = dw.max.x - dw.min.x + 1;
        out.height = dw.max.y - dw.min.y + 1;
        out.channels = int(names.size());
        out.floatingPoint = true;
        if (headerOnly) return out;
        out.pixels.resize(size_t(out.width) * size_t(out.height) * size_t(out.channels));
        const size_t xStride = sizeof(float) * size_t(out.channels), yStride = xStride * size_t(out.width);
        // Slice::Make places the data window's first pixel at our buffer's start; computing the
        // address of pixel (0, 0) ourselves would point outside the buffer (undefined behaviour)
        // when the window does not start at the origin.
        Imf::FrameBuffer fb;
        for (size_t c = 0; c < names.size(); ++c)
            fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, out.pixels.data() + c, dw, xStride, yStride));
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);
        return out;
    } catch (const std::exception& e) {
        throw InputError(path.string(), std::string("cannot read EXR: ") + e.what());
    }
}

void writeExr(const fs::path& path, const fs::path& target, const float* pixels, int width, int height,
              const ExrLayout& layout, const ImageMetadata& meta) {
    const int channels = int(layout.channelNames.size());
    PBR_CHECK(width > 0 && height > 0 && channels > 0, target.string() + ": empty EXR");
    try {
        Imf::Header header(width, height);
        header.compression() = Imf::ZIP_COMPRESSION;
        for (const auto& [key, value] : meta) header.insert(key, Imf::StringAttribute(value));
        const Imf::PixelType stored = layout.fullFloat ? Imf::FLOAT : Imf::HALF;
        for (const std::string& name : layout.channelNames) header.channels().insert(name, Imf::Channel(stored));
        Imf::OutputFile file(path.c_str(), header, exrThreads());
        // OpenEXR does not convert float frame buffers to half channels when writing: halves are made here.
        std::vector<Imath::half> halves;
        if (!layout.fullFloat) halves.assign(pixels, pixels + size_t(width) * size_t(height) * size_t(channels));
        const char* base = layout.fullFloat ? reinterpret_cast<const char*>(pixels)
                                            : reinterpret_cast<const char*>(halves.data());
        const size_t sampleBytes = layout.fullFloat ? sizeof(float) : sizeof(Imath::half);
        const size_t xStride = sampleBytes * size_t(channels), yStride = xStride * size_t(width);
        Imf::FrameBuffer fb;
        for (int c = 0; c < channels; ++c)
            fb.insert(layout.channelNames[size_t(c)],
                      Imf::Slice(stored, const_cast<char*>(base + size_t(c) * sampleBytes), xStride, yStride));
        file.setFrameBuffer(fb);
        file.writePixels(height);
    } catch (const std::exception& e) {
        throw InputError(target.string(), std::string("cannot write EXR: ") + e.what());
    }
}

Decoded readHdr(const fs::path& path, bool headerOnly) {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) throw InputError(path.string(), std::string("cannot open: ") + std::strerror(errno));
    Decoded out;
    out.channels = 3;
    out.floatingPoint = true;
    int comp = 0;
    HdrReader reader(f.get());
    const stbi_io_callbacks io = HdrReader::callbacks();
    try {
        if (headerOnly) {
            if (!stbi_info_from_callbacks(&io, &reader, &out.width, &out.height, &comp))
                throw InputError(path.string(), std::string("cannot read HDR: ") + stbi_failure_reason());
            return out;
        }
        float* data = stbi_loadf_from_callbacks(&io, &reader, &out.width, &out.height, &comp, 3);
        if (!data) throw InputError(path.string(), std::string("cannot decode HDR: ") + stbi_failure_reason());
        out.pixels.assign(data, data + size_t(out.width) * size_t(out.height) * 3);
        stbi_image_free(data);
    } catch (const HdrTruncated&) {
        throw InputError(path.string(), "cannot read HDR: the file ends early (truncated)");
    }
    return out;
}

Format sniffFormat(const fs::path& path) {
    unsigned char magic[10] = {};
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f || std::fread(magic, 1, sizeof magic, f.get()) < 4) return Format::Other;
    if (std::memcmp(magic, "\x89PNG", 4) == 0) return Format::Png;
    if (magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return Format::Jpeg;
    if (std::memcmp(magic, "\x76\x2f\x31\x01", 4) == 0) return Format::Exr;
    if (std::memcmp(magic, "#?RADIANCE", 10) == 0 || std::memcmp(magic, "#?RGBE", 6) == 0) return Format::Hdr;
    return Format::Other;
}

}  // namespace pbr::codec
