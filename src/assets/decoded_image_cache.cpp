// Entries: <key>.pbrimg = magic "PBRIMG", u16 version, u32 key length, key, u32 width, u32 height,
// width·height·4 bytes of RGBA8, u64 XXH64 (seed 0) of everything before it. Little-endian.
// Width and height 0: the marker of an image decoded once (DecodedImageCache::State::Seen).
#include "assets/decoded_image_cache.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/log.h"
#include "core/private_files.h"
#include "core/sha1.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

static_assert(std::endian::native == std::endian::little, "decoded-image entries are little-endian");

constexpr char kImageMagic[6] = {'P', 'B', 'R', 'I', 'M', 'G'};
constexpr std::uint16_t kImageFormatVersion = 1;
constexpr std::uint32_t kMaxImageSide = 1 << 16;

std::vector<unsigned char> imageHeader(const std::string& key, std::uint32_t width, std::uint32_t height) {
    const std::uint32_t keyLength = std::uint32_t(key.size());
    std::vector<unsigned char> h(sizeof kImageMagic + 2 + 4 + key.size() + 8);
    std::size_t at = 0;
    const auto put = [&](const void* p, std::size_t n) {
        std::memcpy(h.data() + at, p, n);
        at += n;
    };
    put(kImageMagic, sizeof kImageMagic);
    put(&kImageFormatVersion, sizeof kImageFormatVersion);
    put(&keyLength, sizeof keyLength);
    put(key.data(), key.size());
    put(&width, sizeof width);
    put(&height, sizeof height);
    return h;
}

std::uint64_t imageChecksum(const std::vector<unsigned char>& header, const std::vector<uint8_t>& rgba) {
    XXH64_state_t state;
    XXH64_reset(&state, 0);
    XXH64_update(&state, header.data(), header.size());
    XXH64_update(&state, rgba.data(), rgba.size());
    return XXH64_digest(&state);
}

// Why the entry cannot be used, or empty when `image` now holds it.
std::string readImageEntry(const fs::path& file, const std::string& key, ImageData& image) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::strerror(errno);
    std::error_code ec;
    const std::uintmax_t length = fs::file_size(file, ec);
    const std::size_t headerBytes = imageHeader(key, 0, 0).size();
    std::vector<unsigned char> header(headerBytes);
    if (ec || length < headerBytes + 8 || !in.read(reinterpret_cast<char*>(header.data()), std::streamsize(headerBytes)))
        return "truncated";
    std::uint32_t width = 0, height = 0;
    std::memcpy(&width, header.data() + headerBytes - 8, 4);
    std::memcpy(&height, header.data() + headerBytes - 4, 4);
    if (header != imageHeader(key, width, height)) return "not an entry of this version and key";
    const bool marker = width == 0 && height == 0;
    if (!marker && (width == 0 || height == 0 || width > kMaxImageSide || height > kMaxImageSide))
        return "implausible size";
    const std::uint64_t texelBytes = std::uint64_t(width) * height * 4;
    if (length != headerBytes + texelBytes + 8) return "truncated or trailing bytes";
    image.width = int(width);
    image.height = int(height);
    image.rgba.resize(texelBytes);
    std::uint64_t stored = 0;
    if (!in.read(reinterpret_cast<char*>(image.rgba.data()), std::streamsize(texelBytes)) ||
        !in.read(reinterpret_cast<char*>(&stored), sizeof stored))
        return "truncated";
    return imageChecksum(header, image.rgba) == stored ? std::string() : "checksum mismatch";
}

}  // namespace

DecodedImageCache::DecodedImageCache(fs::path dir) : dir_(std::move(dir)) {}

std::string DecodedImageCache::keyOf(std::span<const uint8_t> encoded) {
    Sha1 sha;
    sha.append("pbrender-decoded-image 1: RGBA8, 16-bit channels rounded, grey expanded\n");
    sha.append(encoded.data(), encoded.size());
    return sha.hexDigest();
}

fs::path DecodedImageCache::entryPath(const std::string& key) const { return dir_ / (key + ".pbrimg"); }

DecodedImageCache::Lookup DecodedImageCache::lookup(const std::string& key) const {
    const fs::path file = entryPath(key);
    std::error_code ec;
    Lookup found;
    if (!fs::exists(fs::symlink_status(file, ec)) || privateFolderProblem(dir_)) return found;
    std::string problem = privateFileProblem(file).value_or("");
    if (problem.empty()) problem = readImageEntry(file, key, found.image);
    if (problem.empty()) {
        fs::last_write_time(file, fs::file_time_type::clock::now(), ec);  // recently used, for trim
        found.state = found.image.rgba.empty() ? State::Seen : State::Hit;
        return found;
    }
    fs::remove(file, ec);
    log::warn(file.string() + ": unusable decoded-image cache entry (" + problem + "); removed it, the image is decoded");
    return {};
}

void DecodedImageCache::store(const std::string& key, const ImageData& image) const {
    const fs::path file = entryPath(key);
    try {
        std::string error;
        if (!createPrivateFolder(dir_, error)) throw std::runtime_error("cannot create the folder: " + error);
        if (privateFolderProblem(dir_)) return;  // the IBL cache warns about the folder
        const std::vector<unsigned char> header = imageHeader(key, std::uint32_t(image.width), std::uint32_t(image.height));
        const std::uint64_t sum = imageChecksum(header, image.rgba);
        writePrivateFile(file, [&](std::ostream& out) {
            out.write(reinterpret_cast<const char*>(header.data()), std::streamsize(header.size()));
            out.write(reinterpret_cast<const char*>(image.rgba.data()), std::streamsize(image.rgba.size()));
            out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
        });
    } catch (const std::exception& e) {
        log::warn(file.string() + ": cannot write decoded-image cache entry (" + e.what() + "); continuing without caching");
    }
}

}  // namespace pbr
