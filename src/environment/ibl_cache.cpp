// IBL cache entries: <key>.pbribl = header, float32 RGBA payload, XXH64 of both. Layout in
// docs/environments.md ("Cache").
#include "environment/ibl_cache.h"

#include <unistd.h>
#define XXH_INLINE_ALL
#include <xxhash.h>

#include <bit>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "core/log.h"
#include "core/private_files.h"
#include "core/sha1.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

static_assert(std::endian::native == std::endian::little,
              "IBL cache entries are little-endian and copied as is");
static_assert(sizeof(ShIrradiance) == 27 * sizeof(float), "ShIrradiance must be 27 packed floats");

constexpr char kMagic[6] = {'P', 'B', 'R', 'I', 'B', 'L'};
constexpr std::uint16_t kFileVersion = 2;  // the layout below; bump on any change
constexpr int kMaxFaceSize = 1 << 15;
constexpr int kMaxTableSize = 1 << 12;
constexpr std::uint32_t kMaxKeyLength = 256;
constexpr std::uint64_t kChecksumSeed = 0;

std::uint64_t levelFloats(int size, int level) {
    const std::uint64_t s = std::uint64_t(std::max(1, size >> level));
    return 6 * s * s * 4;
}

std::uint64_t cubeFloats(int size, int mipCount) {
    std::uint64_t n = 0;
    for (int m = 0; m < mipCount; ++m) n += levelFloats(size, m);
    return n;
}

bool validCubeShape(int size, int mipCount) {
    if (size == 0) return mipCount == 0;
    return size > 0 && size <= kMaxFaceSize && mipCount >= 1 && mipCount <= fullMipCount(size);
}

std::uint64_t tableFloats(int size) { return std::uint64_t(size) * std::uint64_t(size) * 4; }

bool validTableSize(int size) { return size >= 0 && size <= kMaxTableSize; }

void checkCube(const Cubemap& cube, const char* what) {
    PBR_CHECK(validCubeShape(cube.size, cube.mipCount),
              std::string(what) + ": size " + std::to_string(cube.size) + ", " +
                  std::to_string(cube.mipCount) + " mips");
    PBR_CHECK(cube.levels.size() == std::size_t(cube.mipCount),
              std::string(what) + ": " + std::to_string(cube.levels.size()) + " levels, mipCount " +
                  std::to_string(cube.mipCount));
    for (int m = 0; m < cube.mipCount; ++m)
        PBR_CHECK(cube.levels[m].size() == levelFloats(cube.size, m),
                  std::string(what) + " level " + std::to_string(m) + ": " +
                      std::to_string(cube.levels[m].size()) + " floats, expected " +
                      std::to_string(levelFloats(cube.size, m)));
}

struct ByteWriter {
    std::vector<unsigned char> bytes;
    void put(const void* p, std::size_t n) {
        const auto* c = static_cast<const unsigned char*>(p);
        bytes.insert(bytes.end(), c, c + n);
    }
    template <class T>
    void put(T v) {
        put(&v, sizeof v);
    }
};

// Bounds-checked reads from the front of the file's bytes.
struct ByteReader {
    const unsigned char* data;
    std::size_t size, pos = 0;
    bool get(void* out, std::size_t n) {
        if (size - pos < n) return false;
        std::memcpy(out, data + pos, n);
        pos += n;
        return true;
    }
    template <class T>
    bool get(T& v) {
        return get(&v, sizeof v);
    }
};

// Why an entry cannot be used; the message goes into the warning.
struct BadEntry {
    std::string reason;
};

std::uint64_t levelHash(const std::vector<float>& level) {
    return XXH64(level.data(), level.size() * sizeof(float), kChecksumSeed);
}

// XXH64 of the header bytes followed by the XXH64 of each level (u64 each), so that levels are
// hashed where they lie and neither load nor store needs a copy of the whole entry.
std::uint64_t entryChecksum(const std::vector<unsigned char>& header,
                            const std::vector<std::uint64_t>& levelHashes) {
    std::vector<unsigned char> bytes = header;
    const auto* p = reinterpret_cast<const unsigned char*>(levelHashes.data());
    bytes.insert(bytes.end(), p, p + levelHashes.size() * sizeof(std::uint64_t));
    return XXH64(bytes.data(), bytes.size(), kChecksumSeed);
}

constexpr std::size_t kMaxHeaderLength = 12 + kMaxKeyLength + 20 + sizeof(ShIrradiance) + 8;

// What the header says, checked against itself and the file length; `bytes` = the header as
// stored (for the checksum).
struct Header {
    std::vector<unsigned char> bytes;
    std::string key;
    std::int32_t shape[5];  // radiance size, mips, prefiltered size, mips, BRDF table size
    ShIrradiance sh;
};

Header readHeader(std::istream& in, std::uint64_t fileLength) {
    std::vector<unsigned char> prefix(std::min<std::uint64_t>(fileLength, kMaxHeaderLength));
    in.read(reinterpret_cast<char*>(prefix.data()), std::streamsize(prefix.size()));
    if (in.gcount() != std::streamsize(prefix.size())) throw BadEntry{"truncated while reading"};
    ByteReader r{prefix.data(), prefix.size()};
    char magic[sizeof kMagic];
    if (!r.get(magic, sizeof magic)) throw BadEntry{"truncated: no header"};
    if (std::memcmp(magic, kMagic, sizeof kMagic) != 0)
        throw BadEntry{"not an IBL cache entry: bad magic"};
    std::uint16_t version = 0;
    if (!r.get(version)) throw BadEntry{"truncated header"};
    if (version != kFileVersion)
        throw BadEntry{"file format version " + std::to_string(version) + ", expected " +
                       std::to_string(kFileVersion)};
    std::uint32_t keyLength = 0;
    if (!r.get(keyLength)) throw BadEntry{"truncated header"};
    if (keyLength > kMaxKeyLength)
        throw BadEntry{"implausible key length " + std::to_string(keyLength)};
    Header h;
    h.key.resize(keyLength);
    std::uint64_t payloadBytes = 0;
    if (!r.get(h.key.data(), keyLength) || !r.get(h.shape, sizeof h.shape) ||
        !r.get(&h.sh, sizeof h.sh) || !r.get(payloadBytes))
        throw BadEntry{"truncated header"};
    const std::int32_t* shape = h.shape;
    if (!validCubeShape(shape[0], shape[1]) || shape[0] == 0 || !validCubeShape(shape[2], shape[3]))
        throw BadEntry{"implausible cube sizes " + std::to_string(shape[0]) + "/" +
                       std::to_string(shape[1]) + ", " + std::to_string(shape[2]) + "/" +
                       std::to_string(shape[3])};
    if (!validTableSize(shape[4])) throw BadEntry{"implausible BRDF table size " + std::to_string(shape[4])};
    const std::uint64_t expectedPayload =
        (cubeFloats(shape[0], shape[1]) + cubeFloats(shape[2], shape[3]) + tableFloats(shape[4])) * sizeof(float);
    if (payloadBytes != expectedPayload)
        throw BadEntry{"payload of " + std::to_string(payloadBytes) + " bytes, the sizes need " +
                       std::to_string(expectedPayload)};
    const std::uint64_t expectedLength = r.pos + payloadBytes + sizeof(std::uint64_t);
    if (fileLength != expectedLength)
        throw BadEntry{(fileLength < expectedLength ? "truncated: " : "trailing bytes: ") +
                       std::to_string(fileLength) + " bytes, expected " +
                       std::to_string(expectedLength)};
    prefix.resize(r.pos);
    h.bytes = std::move(prefix);
    in.seekg(std::streamoff(r.pos));
    return h;
}

// Reads the levels straight into the cube's vectors, appending each level's hash.
void readCube(std::istream& in, int size, int mipCount, Cubemap& cube,
              std::vector<std::uint64_t>& hashes) {
    cube.size = size;
    cube.mipCount = mipCount;
    cube.levels.resize(std::size_t(mipCount));
    for (int m = 0; m < mipCount; ++m) {
        auto& level = cube.levels[std::size_t(m)];
        level.resize(levelFloats(size, m));
        const auto bytes = std::streamsize(level.size() * sizeof(float));
        in.read(reinterpret_cast<char*>(level.data()), bytes);
        if (in.gcount() != bytes) throw BadEntry{"truncated while reading"};
        hashes.push_back(levelHash(level));
    }
}

IblData readEntry(const fs::path& file, const std::string& key) {
    std::error_code ec;
    const std::uint64_t fileLength = fs::file_size(file, ec);
    std::ifstream in(file, std::ios::binary);
    if (ec || !in) throw std::runtime_error(ec ? ec.message() : std::string(std::strerror(errno)));
    const Header h = readHeader(in, fileLength);
    IblData data;
    data.sh = h.sh;
    std::vector<std::uint64_t> hashes;
    readCube(in, h.shape[0], h.shape[1], data.radiance, hashes);
    readCube(in, h.shape[2], h.shape[3], data.prefiltered, hashes);
    if (h.shape[4] > 0) {
        data.tableSize = h.shape[4];
        data.table.resize(tableFloats(data.tableSize));
        const auto bytes = std::streamsize(data.table.size() * sizeof(float));
        in.read(reinterpret_cast<char*>(data.table.data()), bytes);
        if (in.gcount() != bytes) throw BadEntry{"truncated while reading"};
        hashes.push_back(levelHash(data.table));
    }
    std::uint64_t stored = 0;
    in.read(reinterpret_cast<char*>(&stored), sizeof stored);
    if (in.gcount() != sizeof stored) throw BadEntry{"truncated while reading"};
    if (stored != entryChecksum(h.bytes, hashes)) throw BadEntry{"checksum mismatch"};
    if (h.key != key) throw BadEntry{"stored under another key (" + h.key + ")"};
    return data;
}

std::vector<unsigned char> serialiseHeader(const std::string& key, const IblData& data) {
    ByteWriter w;
    w.put(kMagic, sizeof kMagic);
    w.put(kFileVersion);
    w.put(std::uint32_t(key.size()));
    w.put(key.data(), key.size());
    const std::int32_t shape[5] = {data.radiance.size, data.radiance.mipCount, data.prefiltered.size,
                                   data.prefiltered.mipCount, data.tableSize};
    w.put(shape, sizeof shape);
    w.put(&data.sh, sizeof data.sh);
    const std::uint64_t payloadBytes =
        (cubeFloats(data.radiance.size, data.radiance.mipCount) +
         cubeFloats(data.prefiltered.size, data.prefiltered.mipCount) + tableFloats(data.tableSize)) *
        sizeof(float);
    w.put(payloadBytes);
    return std::move(w.bytes);
}

bool safeKey(const std::string& key) {
    if (key.empty() || key.size() > kMaxKeyLength || key[0] == '.') return false;
    for (const char c : key) {
        const bool ok = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
                        (c >= 'A' && c <= 'Z') || c == '-' || c == '_' || c == '.';
        if (!ok) return false;
    }
    return true;
}

}  // namespace

std::string iblCacheKey(const EnvironmentDesc& env, const IblParams& params) {
    // One "name=value" line per field; the algorithm is length-prefixed so no value can forge
    // another line.
    std::string text = "pbrender-ibl-key 1\n";
    text += "content=" + environmentContentHash(env) + "\n";
    text += "faceSize=" + std::to_string(params.faceSize) + "\n";
    text += "prefilterSize=" + std::to_string(params.prefilterSize) + "\n";
    text += "prefilterSamples=" + std::to_string(params.prefilterSamples) + "\n";
    text += "prefilterLevels=" + std::to_string(params.prefilterLevels) + "\n";
    text += "formatVersion=" + std::to_string(params.formatVersion) + "\n";
    text += "algorithm=" + std::to_string(params.algorithm.size()) + ":" + params.algorithm + "\n";
    return sha1Hex(text);
}

fs::path defaultCacheDir() {
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg && fs::path(xdg).is_absolute()) return fs::path(xdg) / "pbrender";
    const char* home = std::getenv("HOME");
    if (home && *home) return fs::path(home) / ".cache" / "pbrender";
    std::error_code ec;
    fs::path temp = fs::temp_directory_path(ec);
    if (ec) temp = "/tmp";
    return temp / ("pbrender-cache-" + std::to_string(::getuid()));
}

IblCache::IblCache(fs::path dir) : dir_(std::move(dir)) {}

fs::path IblCache::entryPath(const std::string& key) const {
    PBR_CHECK(safeKey(key), "IBL cache key '" + key + "' is not a plain file name");
    return dir_ / (key + ".pbribl");
}

bool IblCache::isPrivate() const {
    const std::optional<std::string> problem = privateFolderProblem(dir_);
    if (problem && !warnedNotPrivate_) {
        warnedNotPrivate_ = true;
        log::warn(dir_.string() + ": IBL cache folder not used: " + *problem +
                  " (anyone who can write it could forge entries); the IBL is computed without "
                  "caching. Use a folder of your own (--cache-dir, XDG_CACHE_HOME) with mode 0700");
    }
    return !problem;
}

std::optional<IblData> IblCache::load(const std::string& key) const {
    const fs::path file = entryPath(key);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec)) || !isPrivate()) return std::nullopt;
    if (const std::optional<std::string> problem = privateFileProblem(file)) {
        fs::remove(file, ec);  // the folder is ours, so the odd entry may go
        log::warn(file.string() + ": IBL cache entry not used: " + *problem +
                  "; removed it, the IBL will be recomputed");
        return std::nullopt;
    }
    try {
        IblData data = readEntry(file, key);
        fs::last_write_time(file, fs::file_time_type::clock::now(),
                            ec);  // for trim(): recently used
        return data;
    } catch (const BadEntry& bad) {
        std::string message = file.string() + ": unusable IBL cache entry (" + bad.reason + "); ";
        if (fs::remove(file, ec))
            message += "removed it, the IBL will be recomputed";
        else
            message += "could not remove it (" + ec.message() + "), the IBL will be recomputed";
        log::warn(message);
    } catch (const std::exception& e) {
        log::warn(file.string() + ": cannot read IBL cache entry (" + e.what() +
                  "); the IBL will be recomputed");
    }
    return std::nullopt;
}

void IblCache::store(const std::string& key, const IblData& data) const {
    const fs::path file = entryPath(key);
    checkCube(data.radiance, "IBL radiance cube");
    PBR_CHECK(data.radiance.size > 0, "IBL radiance cube is empty");
    checkCube(data.prefiltered, "IBL prefiltered cube");
    PBR_CHECK(validTableSize(data.tableSize) && data.table.size() == tableFloats(data.tableSize),
              "BRDF table: size " + std::to_string(data.tableSize) + ", " + std::to_string(data.table.size()) +
                  " floats");
    const std::vector<unsigned char> header = serialiseHeader(key, data);
    std::vector<std::uint64_t> hashes;
    for (const Cubemap* cube : {&data.radiance, &data.prefiltered})
        for (const auto& level : cube->levels) hashes.push_back(levelHash(level));
    if (data.tableSize > 0) hashes.push_back(levelHash(data.table));
    const std::uint64_t sum = entryChecksum(header, hashes);
    try {
        std::string error;
        if (!createPrivateFolder(dir_, error))
            throw std::runtime_error("cannot create the folder: " + error);
        if (!isPrivate()) return;
        writePrivateFile(file, [&](std::ostream& out) {
            out.write(reinterpret_cast<const char*>(header.data()), std::streamsize(header.size()));
            for (const Cubemap* cube : {&data.radiance, &data.prefiltered})
                for (const auto& level : cube->levels)
                    out.write(reinterpret_cast<const char*>(level.data()),
                              std::streamsize(level.size() * sizeof(float)));
            out.write(reinterpret_cast<const char*>(data.table.data()),
                      std::streamsize(data.table.size() * sizeof(float)));
            out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
        });
    } catch (const std::exception& e) {
        log::warn(file.string() + ": cannot write IBL cache entry (" + e.what() +
                  "); continuing without caching");
        return;
    }
    trim(sizeLimit(), key);
}

}  // namespace pbr
