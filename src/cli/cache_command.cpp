// `pbrender cache [list|size|clear|trim]`: the pre-computed IBL cache, pbrender's only cache.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "core/byte_size.h"
#include "core/error.h"
#include "core/json_text.h"
#include "core/log.h"
#include "environment/ibl_cache.h"

namespace fs = std::filesystem;

namespace pbr::cli {
namespace {

struct CacheArgs {
    std::string dir;
    bool json = false;
    std::string maxSize;
};

fs::path cacheDir(const CacheArgs& a) {
    return a.dir.empty() ? defaultCacheDir() : fs::path(a.dir);
}

std::string limitText() {
    const std::uintmax_t limit = IblCache::sizeLimit();
    return limit == 0 ? "no size limit"
                      : "limit " + formatBytes(limit) + ", PBRENDER_CACHE_MAX_SIZE";
}

std::string localTime(fs::file_time_type t) {
    const auto system = std::chrono::file_clock::to_sys(t);
    const std::time_t seconds = std::chrono::system_clock::to_time_t(system);
    std::tm tm{};
    localtime_r(&seconds, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
    return buf;
}

int list(const CacheArgs& a, bool entriesToo) {
    const IblCache cache(cacheDir(a));
    const std::vector<IblCache::Entry> entries = cache.entries();
    std::uintmax_t total = 0;
    for (const auto& e : entries) total += e.bytes;
    if (a.json) {
        nlohmann::json doc = {{"dir", cache.dir().string()},
                              {"bytes", total},
                              {"entries", entries.size()},
                              {"limitBytes", IblCache::sizeLimit()}};
        if (entriesToo) {
            doc["list"] = nlohmann::json::array();
            for (const auto& e : entries)
                doc["list"].push_back({{"file", e.file.filename().string()},
                                       {"bytes", e.bytes},
                                       {"lastUsed", localTime(e.lastUsed)}});
        }
        std::printf("%s\n", dumpJson(doc, 2).c_str());
        return kExitOk;
    }
    if (entriesToo)
        for (const auto& e : entries)
            std::printf("%10s  %s  %s\n", formatBytes(e.bytes).c_str(),
                        localTime(e.lastUsed).c_str(), e.file.filename().string().c_str());
    std::printf("%s in %zu entr%s, %s (%s)\n", formatBytes(total).c_str(), entries.size(),
                entries.size() == 1 ? "y" : "ies", cache.dir().string().c_str(),
                limitText().c_str());
    return kExitOk;
}

int clear(const CacheArgs& a) {
    const IblCache cache(cacheDir(a));
    const size_t count = cache.entries().size();
    const std::uintmax_t freed = cache.clear();
    log::info("removed " + std::to_string(count) + " IBL cache entr" + (count == 1 ? "y" : "ies") +
              " (" + formatBytes(freed) + ") from " + cache.dir().string());
    return kExitOk;
}

int trim(const CacheArgs& a) {
    const std::optional<std::uintmax_t> limit = parseByteSize(a.maxSize);
    if (!limit)
        throw InputError("--max-size " + a.maxSize, "expected a size such as 500M, 2G or 1048576");
    const IblCache cache(cacheDir(a));
    const std::uintmax_t freed = cache.trim(*limit);
    log::info("freed " + formatBytes(freed) + "; " + formatBytes(cache.totalBytes()) + " left in " +
              cache.dir().string());
    return kExitOk;
}

}  // namespace

Command registerCacheCommand(CLI::App& parent) {
    auto args = std::make_shared<CacheArgs>();
    CLI::App* cache = parent.add_subcommand("cache",
                                            "Show, clear or trim the pre-computed IBL cache "
                                            "(pbrender's only cache); no action: list it");
    cache->fallthrough();  // --cache-dir may also follow the action
    cache->add_option(
        "--cache-dir", args->dir,
        "Cache folder (default: $XDG_CACHE_HOME/pbrender or ~/.cache/pbrender, as for render)");
    cache->footer(
        "Entries are files DIR/<key>.pbribl. Renders keep the cache under $PBRENDER_CACHE_MAX_SIZE "
        "(default 2G; 0 = no limit) by removing the least recently used entries.");
    CLI::App* listCmd =
        cache->add_subcommand("list", "One line per entry (size, last use, file), then the total");
    CLI::App* sizeCmd = cache->add_subcommand("size", "Total size and number of entries");
    cache->add_subcommand("clear", "Remove every entry");
    CLI::App* trimCmd =
        cache->add_subcommand("trim", "Remove least recently used entries down to --max-size");
    for (CLI::App* sub : {listCmd, sizeCmd})
        sub->add_flag("--json", args->json, "Print as JSON on stdout");
    trimCmd->add_option("--max-size", args->maxSize, "Size to keep at most, e.g. 500M, 2G")
        ->required();
    cache->require_subcommand(0, 1);
    return {cache, [args, cache] {
                if (cache->got_subcommand("size")) return list(*args, false);
                if (cache->got_subcommand("clear")) return clear(*args);
                if (cache->got_subcommand("trim")) return trim(*args);
                return list(*args, true);
            }};
}

}  // namespace pbr::cli
