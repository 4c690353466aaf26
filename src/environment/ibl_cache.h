// A disk cache of pre-computed image-based lighting, keyed by the environment's content hash and
// every parameter that changes the result. Entries are checked (magic, version, key, sizes,
// checksum) before use; a bad entry is reported, removed and treated as a miss.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "environment/content_hash.h"
#include "environment/cubemap.h"
#include "scene/scene.h"

namespace pbr {

// Everything the pre-computation produces for one environment.
struct IblData {
    Cubemap radiance;     // the environment cube with its mip chain (sky, importance sampling)
    Cubemap prefiltered;  // split-sum specular: mip m = roughness level (may be empty: size 0)
    ShIrradiance sh;      // radiance SH (sh.h convention)
    // The split-sum BRDF table (render/ibl_precompute.h): tableSize² RGBA texels, row by row;
    // tableSize 0 = none. It does not depend on the environment, but riding along in every
    // entry lets a cache hit skip computing it too (≈ 55 ms on lavapipe, per process).
    int tableSize = 0;
    std::vector<float> table;
};

// Parameters that change the result; all go into the key. Bump formatVersion or change
// `algorithm` whenever the pre-computation changes what it produces for the same inputs.
struct IblParams {
    int faceSize = 0;
    int prefilterSize = 0;
    int prefilterSamples = 0;
    int prefilterLevels = 0;
    int formatVersion = 1;
    std::string algorithm;  // e.g. "ggx-fis-v1"
};

// 40 lowercase hex digits: SHA-1 of environmentContentHash(env) and every IblParams field,
// serialised canonically. Throws what environmentContentHash throws.
std::string iblCacheKey(const EnvironmentDesc& env, const IblParams& params);

// $XDG_CACHE_HOME/pbrender if that is set to an absolute path, else $HOME/.cache/pbrender, else
// <temp dir>/pbrender-cache-<uid>.
std::filesystem::path defaultCacheDir();

class IblCache {
  public:
    // The folder is created on the first store.
    explicit IblCache(std::filesystem::path dir);

    const std::filesystem::path& dir() const { return dir_; }
    // Where the entry for `key` lives (whether or not it exists): dir/<key>.pbribl.
    std::filesystem::path entryPath(const std::string& key) const;

    // nullopt on a miss. An entry that is truncated, corrupt, of another format version or stored
    // under another key gives one log::warn naming the file, is deleted, and is a miss. So is an
    // entry that is a symbolic link, belongs to another user or is writable by others. A folder
    // that is not private (another owner, group- or world-writable) is not used at all: one
    // warning, and every load misses and every store is skipped.
    std::optional<IblData> load(const std::string& key) const;

    // Writes the entry atomically (core/atomic_file.h), creating the folder with mode 0700.
    // Failing to write (read-only folder, full disk) is a log::warn, not an error: the render
    // goes on without caching.
    void store(const std::string& key, const IblData& data) const;

    // Managing the folder (ibl_cache_folder.cpp, `pbrender cache`). Only files named like
    // entries are touched, never anything else in the folder.
    struct Entry {
        std::filesystem::path file;
        std::uintmax_t bytes = 0;
        std::filesystem::file_time_type lastUsed;  // modification time; a hit refreshes it
    };
    std::vector<Entry> entries() const;  // most recently used first
    std::uintmax_t totalBytes() const;
    // Removes every entry (and temporaries abandoned by killed writers); returns the bytes freed.
    std::uintmax_t clear() const;
    // Removes least recently used entries until at most maxBytes remain (0 = no limit), never
    // the entry of `keepKey`; returns the bytes freed.
    std::uintmax_t trim(std::uintmax_t maxBytes, const std::string& keepKey = {}) const;
    // The size cap store() keeps: $PBRENDER_CACHE_MAX_SIZE ("500M", "2G"; "0" = no limit),
    // default 2 GiB. A value that is not a size is a warning and the default.
    static std::uintmax_t sizeLimit();

  private:
    // Whether the folder exists and is private (core/private_files.h); the first time it is not,
    // one warning says why the cache is not used.
    bool isPrivate() const;

    std::filesystem::path dir_;
    mutable bool warnedNotPrivate_ = false;
};

}  // namespace pbr
