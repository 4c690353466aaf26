// The IBL cache folder as a whole: listing, size, clearing and the size cap (pbrender cache).
#include <algorithm>
#include <chrono>
#include <cstdlib>

#include "core/byte_size.h"
#include "core/log.h"
#include "environment/ibl_cache.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

// The folder holds IBL entries and decoded images (assets/decoded_image_cache.h): both are
// listed, counted against the size cap and cleared together.
constexpr std::string_view kExtensions[] = {".pbribl", ".pbrimg"};
constexpr std::uintmax_t kDefaultLimit = std::uintmax_t(2) << 30;

bool hasEntryExtension(const std::string& name) {
    for (std::string_view ext : kExtensions)
        if (name.size() > ext.size() && name.ends_with(ext)) return true;
    return false;
}

bool isEntryName(const std::string& name) { return name[0] != '.' && hasEntryExtension(name); }

// writeAtomically's ".<key>.tmp<pid>-<n>.pbribl": left behind only when a writer was killed.
bool isAbandonedTemporary(const fs::directory_entry& e) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] != '.' || !hasEntryExtension(name) || name.find(".tmp") == std::string::npos)
        return false;
    std::error_code ec;
    const auto age = fs::file_time_type::clock::now() - e.last_write_time(ec);
    return !ec && age > std::chrono::minutes(10);  // a younger one may still be being written
}

}  // namespace

std::vector<IblCache::Entry> IblCache::entries() const {
    std::vector<Entry> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec)) {
        std::error_code fileEc;
        if (!e.is_regular_file(fileEc) || !isEntryName(e.path().filename().string())) continue;
        Entry entry{e.path(), e.file_size(fileEc), e.last_write_time(fileEc)};
        if (!fileEc) out.push_back(entry);
    }
    std::sort(out.begin(), out.end(),
              [](const Entry& a, const Entry& b) { return a.lastUsed > b.lastUsed; });
    return out;
}

std::uintmax_t IblCache::totalBytes() const {
    std::uintmax_t total = 0;
    for (const Entry& e : entries()) total += e.bytes;
    return total;
}

std::uintmax_t IblCache::clear() const {
    std::uintmax_t freed = 0;
    std::error_code ec;
    for (const Entry& e : entries())
        if (fs::remove(e.file, ec)) freed += e.bytes;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_, ec)) {
        std::error_code fileEc;
        const std::uintmax_t bytes = e.file_size(fileEc);
        if (!fileEc && isAbandonedTemporary(e) && fs::remove(e.path(), fileEc)) freed += bytes;
    }
    return freed;
}

std::uintmax_t IblCache::trim(std::uintmax_t maxBytes, const std::string& keepKey) const {
    if (maxBytes == 0) return 0;
    std::vector<Entry> all = entries();
    std::uintmax_t total = 0;
    for (const Entry& e : all) total += e.bytes;
    const fs::path keep = keepKey.empty() ? fs::path() : entryPath(keepKey);
    std::uintmax_t freed = 0;
    std::error_code ec;
    for (auto it = all.rbegin(); it != all.rend() && total > maxBytes; ++it) {  // oldest first
        if (it->file == keep || !fs::remove(it->file, ec)) continue;
        total -= it->bytes;
        freed += it->bytes;
    }
    return freed;
}

std::uintmax_t IblCache::sizeLimit() {
    const char* env = std::getenv("PBRENDER_CACHE_MAX_SIZE");
    if (!env || !*env) return kDefaultLimit;
    if (const auto bytes = parseByteSize(env)) return *bytes;
    log::warn(std::string("PBRENDER_CACHE_MAX_SIZE='") + env +
              "' is not a size (e.g. 500M, 2G, 0 = no limit); using " + formatBytes(kDefaultLimit));
    return kDefaultLimit;
}

}  // namespace pbr
