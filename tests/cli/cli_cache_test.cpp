// `pbrender cache` and the paths `pbrender info` reports, through the executable.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "cli/run_pbrender.h"

namespace fs = std::filesystem;

namespace {

// A file named like a cache entry, of `bytes` bytes, last used `hoursAgo` hours ago.
fs::path fakeEntry(const fs::path& dir, char digit, size_t bytes, int hoursAgo) {
    fs::create_directories(dir);
    const fs::path file = dir / (std::string(40, digit) + ".pbribl");
    std::ofstream(file, std::ios::binary) << std::string(bytes, 'x');
    fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::hours(hoursAgo));
    return file;
}

TEST(CliCache, ListSizeAndJsonCountTheEntries) {
    const auto dir = freshTempDir("cachelist");
    const fs::path cache = dir / "c";
    fakeEntry(cache, 'a', 3000, 2);
    fakeEntry(cache, 'b', 1000, 1);
    std::ofstream(cache / "notes.txt") << "not an entry";
    const RunResult list = runPbrender("cache list --cache-dir " + shellQuoted(cache));
    ASSERT_EQ(list.exitCode, 0) << list.err;
    EXPECT_LT(list.out.find(std::string(40, 'b')), list.out.find(std::string(40, 'a')))
        << "most recent first\n"
        << list.out;
    EXPECT_TRUE(contains(list.out, "3.9 KiB in 2 entries, " + cache.string())) << list.out;
    EXPECT_FALSE(contains(list.out, "notes.txt"));
    const RunResult size = runPbrender("cache --cache-dir " + shellQuoted(cache) + " size --json");
    ASSERT_EQ(size.exitCode, 0) << size.err;
    const auto j = nlohmann::json::parse(size.out);
    EXPECT_EQ(j["bytes"], 4000);
    EXPECT_EQ(j["entries"], 2);
}

TEST(CliCache, ClearRemovesEntriesOnly) {
    const auto dir = freshTempDir("cacheclear");
    const fs::path cache = dir / "c";
    fakeEntry(cache, 'a', 100, 0);
    std::ofstream(cache / "notes.txt") << "keep me";
    const RunResult r = runPbrender("cache clear --cache-dir " + shellQuoted(cache));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "removed 1 IBL cache entry (100 B)")) << r.err;
    EXPECT_FALSE(fs::exists(cache / (std::string(40, 'a') + ".pbribl")));
    EXPECT_TRUE(fs::exists(cache / "notes.txt"));
}

TEST(CliCache, TrimRemovesLeastRecentlyUsedFirst) {
    const auto dir = freshTempDir("cachetrim");
    const fs::path cache = dir / "c";
    const fs::path oldest = fakeEntry(cache, 'a', 1000, 3), middle = fakeEntry(cache, 'b', 1000, 2),
                   newest = fakeEntry(cache, 'c', 1000, 1);
    ASSERT_EQ(runPbrender("cache trim --max-size 2500 --cache-dir " + shellQuoted(cache)).exitCode, 0);
    EXPECT_FALSE(fs::exists(oldest));
    EXPECT_TRUE(fs::exists(middle));
    EXPECT_TRUE(fs::exists(newest));
    const RunResult bad = runPbrender("cache trim --max-size lots --cache-dir " + shellQuoted(cache));
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(contains(bad.err, "--max-size lots")) << bad.err;
}

TEST(CliCache, RendersKeepTheSizeCapAndHitsCountAsUse) {
    const auto dir = freshTempDir("cachecap");
    const fs::path cache = dir / "c";
    const fs::path stale = fakeEntry(cache, 'a', 5000, 48);
    const std::string render =
        "render --ibl split-sum --width 16 --height 16 --msaa 1 --cache-dir " + shellQuoted(cache) +
        " -o ";
    // A 1-byte cap: storing the new entry removes the stale one, never the new one.
    const RunResult first =
        runPbrender(render + shellQuoted(dir / "a.exr"), "PBRENDER_CACHE_MAX_SIZE=1");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_FALSE(fs::exists(stale));
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(cache)) entries.push_back(e.path());
    ASSERT_EQ(entries.size(), 1u);
    // A hit refreshes the entry's last use.
    const auto longAgo = fs::file_time_type::clock::now() - std::chrono::hours(100);
    fs::last_write_time(entries[0], longAgo);
    const RunResult second = runPbrender(render + shellQuoted(dir / "b.exr"));
    ASSERT_TRUE(contains(second.err, "IBL cache hit")) << second.err;
    EXPECT_GT(fs::last_write_time(entries[0]), longAgo + std::chrono::hours(99));
}

TEST(CliInfo, PrintsAssetRootSearchPathAndCacheWithItsSize) {
    const auto dir = freshTempDir("infopaths");
    fakeEntry(dir / "xdg" / "pbrender", 'a', 2048, 0);
    const std::string env =
        "XDG_CACHE_HOME=" + shellQuoted(dir / "xdg") + " PBRENDER_SEARCH_PATH=/one:/two ";
    const RunResult r = runPbrender("info", env + "PBRENDER_ASSET_ROOT=/no/such/root");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(
        contains(r.out, "asset root      /no/such/root (from PBRENDER_ASSET_ROOT; missing)"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "search path     /one:/two")) << r.out;
    EXPECT_TRUE(contains(
        r.out, "IBL cache       " + (dir / "xdg" / "pbrender").string() + ", 2.0 KiB in 1 entries"))
        << r.out;
    const RunResult builtIn = runPbrender("info", env + "PBRENDER_ASSET_ROOT=");
    EXPECT_TRUE(contains(builtIn.out, "(built in; set PBRENDER_ASSET_ROOT to change it"))
        << builtIn.out;
    const RunResult json = runPbrender("info --json", env);
    const auto j = nlohmann::json::parse(json.out);
    EXPECT_EQ(j["paths"]["cacheBytes"], 2048);
    EXPECT_EQ(j["paths"]["searchPath"], nlohmann::json::array({"/one", "/two"}));
}

TEST(CliInfo, NotFoundNamesTheAssetRootVariable) {
    const auto dir = freshTempDir("notfound");
    std::ofstream(dir / "s.json") << R"({"version": 1, "models": [{"path": "models/none.gltf"}]})";
    const RunResult r = runPbrender("render " + shellQuoted(dir / "s.json") + " --dump-scene",
                                    "PBRENDER_ASSET_ROOT=/no/root");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "/no/root/models/none.gltf (asset root)")) << r.err;
    EXPECT_TRUE(contains(r.err, "the asset root is $PBRENDER_ASSET_ROOT, set now")) << r.err;
}

}  // namespace
