#include "assets/gltf_image.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <limits>
#include <utility>
#include <optional>
#include <span>
#include <thread>

#include "image/codecs.h"

namespace pbr::gltf {
namespace {

std::string imageName(const tinygltf::Image& image, size_t index) {
    if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) return image.uri;
    return element("images", index, image.name);
}

// Expands tinygltf's decoded pixels (1-4 channels, 8 or 16 bits) to RGBA8; RGBA8 is moved.
bool toRgba8(tinygltf::Image& decoded, ImageData& out) {
    const int ch = decoded.component, bytes = decoded.bits / 8;
    if (decoded.width <= 0 || decoded.height <= 0 || ch < 1 || ch > 4 || (bytes != 1 && bytes != 2))
        return false;
    const size_t pixels = size_t(decoded.width) * size_t(decoded.height);
    if (decoded.image.size() < pixels * size_t(ch * bytes)) return false;
    out.width = decoded.width;
    out.height = decoded.height;
    if (ch == 4 && bytes == 1) {  // the usual case: stb_image already expanded to RGBA8
        decoded.image.resize(pixels * 4);
        out.rgba = std::move(decoded.image);
        return true;
    }
    out.rgba.resize(pixels * 4);
    const uint8_t* src = decoded.image.data();
    auto channel = [&](size_t i, int c) -> uint8_t {
        if (bytes == 1) return src[i * size_t(ch) + size_t(c)];
        uint16_t v;
        std::memcpy(&v, src + (i * size_t(ch) + size_t(c)) * 2, 2);
        return uint8_t((uint32_t(v) * 255u + 32767u) / 65535u);
    };
    for (size_t i = 0; i < pixels; ++i) {
        uint8_t* d = out.rgba.data() + i * 4;
        const bool grey = ch < 3;
        for (int c = 0; c < 3; ++c) d[c] = channel(i, grey ? 0 : c);
        d[3] = ch == 2 ? channel(i, 1) : ch == 4 ? channel(i, 3) : 255;
    }
    return true;
}

// The encoded bytes of an image: kept from its URI, or its bufferView checked against the buffer.
std::pair<const uint8_t*, size_t> encodedBytes(const Context& ctx, const tinygltf::Image& image, std::string& error) {
    if (image.bufferView < 0) return {image.image.data(), image.image.size()};
    const tinygltf::Model& doc = ctx.doc;
    if (!inRange(image.bufferView, doc.bufferViews.size())) {
        error = "bufferView " + std::to_string(image.bufferView) + " out of range";
        return {nullptr, 0};
    }
    const tinygltf::BufferView& view = doc.bufferViews[size_t(image.bufferView)];
    if (!inRange(view.buffer, doc.buffers.size())) {
        error = "bufferView " + std::to_string(image.bufferView) + ": buffer out of range";
        return {nullptr, 0};
    }
    const std::vector<unsigned char>& data = doc.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
        error = "bufferView " + std::to_string(image.bufferView) + " exceeds its buffer";
        return {nullptr, 0};
    }
    return {data.data() + view.byteOffset, view.byteLength};
}

// Decodes one image's bytes to RGBA8: JPEG with libjpeg-turbo (image/codecs.h), everything else
// with tinygltf's stb_image. `error` is set when it cannot be decoded.
void decodeOne(size_t index, std::span<const uint8_t> bytes, ImageData& out, std::string& error) {
    if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) {
        if (!codec::decodeJpegRgba8(bytes, out.width, out.height, out.rgba, error)) error = "cannot decode JPEG: " + error;
        return;
    }
    tinygltf::Image decoded;
    std::string err, warn;
    // A null user pointer makes tinygltf's stb_image decoder expand to 4 channels.
    if (!tinygltf::LoadImageData(&decoded, int(index), &err, &warn, 0, 0, bytes.data(), int(bytes.size()), nullptr) ||
        !toRgba8(decoded, out))
        error = "cannot decode image" + (err.empty() ? std::string() : ": " + err);
}

}  // namespace

bool keepEncodedImage(tinygltf::Image* image, int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    // tinygltf does not bounds-check an image's bufferView; those bytes are read, checked, later.
    if (image->bufferView < 0) image->image.assign(bytes, bytes + std::max(size, 0));
    return true;
}

std::vector<ImageData> decodeImages(const Context& ctx, const std::vector<int>& which) {
    std::vector<ImageData> out(which.size());
    std::vector<std::string> errors(which.size());
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t k = next++; k < which.size(); k = next++) {
            const size_t index = size_t(which[k]);
            const tinygltf::Image& encoded = ctx.doc.images[index];
            out[k].name = imageName(encoded, index);
            const auto [bytes, size] = encodedBytes(ctx, encoded, errors[k]);
            if (!errors[k].empty()) continue;
            if (size == 0 || size > size_t(std::numeric_limits<int>::max())) {
                errors[k] = "could not be read (missing file or empty data)";
                continue;
            }
            std::string key;
            DecodedImageCache::Lookup cached;
            if (ctx.imageCache) {
                key = DecodedImageCache::keyOf({bytes, size});
                cached = ctx.imageCache->lookup(key);
                if (cached.state == DecodedImageCache::State::Hit) {
                    out[k].width = cached.image.width, out[k].height = cached.image.height;
                    out[k].rgba = std::move(cached.image.rgba);
                    continue;
                }
            }
            decodeOne(index, {bytes, size}, out[k], errors[k]);
            if (ctx.imageCache && errors[k].empty() && out[k].rgba.size() >= kMinCachedImageBytes) {
                if (cached.state == DecodedImageCache::State::Seen)
                    ctx.imageCache->store(key, out[k]);
                else
                    ctx.imageCache->markSeen(key);
            }
        }
    };
    const size_t threads =
        std::min<size_t>(which.size(), std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (size_t k = 0; k < which.size(); ++k)
        if (!errors[k].empty()) {
            std::string msg = errors[k];
            while (!msg.empty() && msg.back() == '\n') msg.pop_back();
            fail(ctx, element("images", size_t(which[k])) + " (" + out[k].name + ")", msg);
        }
    return out;
}

}  // namespace pbr::gltf
