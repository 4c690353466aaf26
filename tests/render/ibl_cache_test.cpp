// The IBL disk cache seen through the Renderer (docs/environments.md, "Cache"): a fresh Renderer
// with the same cache folder hits and renders bit-identically; a corrupted or truncated entry is
// a miss that rebuilds the same image and leaves a valid entry; different pre-computation
// parameters or environments get different entries and never serve each other.
//
// Each step uses a fresh validating Renderer, because a Renderer keeps its last environment in
// memory (stats.iblCache == "reused") and would not look at the disk again.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

#include "environment/ibl_cache.h"
#include "image/image_io.h"
#include "render/ibl_precompute.h"
#include "render_test_util.h"

namespace {

namespace fs = std::filesystem;
using namespace pbr::test;

// A metal sphere in the studio, split-sum (so the prefiltered cube goes through the cache too).
pbr::Scene cacheScene(int prefilterSamples = 32) {
    pbr::Scene scene = darkSphereScene(48);
    scene.environment.kind = pbr::EnvironmentKind::Studio;
    scene.render.ibl = pbr::IblMode::SplitSum;
    scene.render.prefilterSamples = prefilterSamples;
    scene.render.background = pbr::BackgroundKind::Environment;
    pbr::MaterialOverride& m = material0(scene);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.4f;
    return scene;
}

struct Result {
    pbr::Image image;
    std::string cache;
    double ms = 0.0;
    bool builtBrdfTable = false;  // the render computed the split-sum table (no cached copy)
};

Result renderWith(pbr::Renderer& renderer, const pbr::Scene& scene) {
    pbr::RenderStats stats;
    const pbr::LoadedScene loaded = pbr::loadScene(scene, stats);
    const auto start = std::chrono::steady_clock::now();
    Result r;
    r.image = renderer.render(loaded, stats);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    r.cache = stats.iblCache;
    for (const auto& [stage, ms] : stats.stageMs) r.builtBrdfTable |= stage == "brdf-table";
    return r;
}

Result renderFresh(const fs::path& cacheDir, const pbr::Scene& scene) {
    pbr::Renderer renderer(pbr::GpuOptions{.validate = true}, cacheDir);
    return renderWith(renderer, scene);
}

std::set<fs::path> entries(const fs::path& dir) {
    std::set<fs::path> out;
    if (!fs::is_directory(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".pbribl") out.insert(e.path());
    return out;
}

bool entryLoads(const fs::path& file) {
    return pbr::IblCache(file.parent_path()).load(file.stem().string()).has_value();
}

class IblCacheRender : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::path(::testing::TempDir()) / ("pbrender_ibl_cache_" + std::to_string(getpid()));
        fs::remove_all(dir_);
    }
    void TearDown() override {
        fs::remove_all(dir_);
        fs::remove(dir_.parent_path() / (dir_.filename().string() + "_gradient.exr"));
    }
    fs::path dir_;
};

TEST_F(IblCacheRender, HitCorruptionAndDistinctEntries) {
    const pbr::Scene scene = cacheScene();

    // 1. Empty folder: a miss that stores one entry.
    const Result first = renderFresh(dir_, scene);
    EXPECT_EQ(first.cache, "miss");
    const std::set<fs::path> afterFirst = entries(dir_);
    ASSERT_EQ(afterFirst.size(), 1u);
    const fs::path entry = *afterFirst.begin();
    EXPECT_EQ(entry.stem().string().size(), 40u) << entry;
    EXPECT_TRUE(entryLoads(entry));
    // The same image as without any cache.
    EXPECT_TRUE(bitIdentical(first.image, render(scene))) << "a cached-then-rendered image differs from an uncached one";

    // 2. A fresh Renderer: a hit, bit-identical, and the BRDF table came with the entry.
    const Result second = renderFresh(dir_, scene);
    EXPECT_EQ(second.cache, "hit");
    EXPECT_TRUE(bitIdentical(first.image, second.image));
    EXPECT_FALSE(second.builtBrdfTable) << "the hit computed the BRDF table instead of using the entry's copy";
    EXPECT_EQ(pbr::IblCache(dir_).load(entry.stem().string())->tableSize, pbr::kBrdfLutSize);
    EXPECT_EQ(entries(dir_), afterFirst);

    // 3. One flipped byte in the middle of the payload: a miss, rebuilt identically, and the
    //    entry stored again is valid.
    const auto size = fs::file_size(entry);
    {
        std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(std::streamoff(size / 2));
        char c = 0;
        f.read(&c, 1);
        c = char(c ^ 0x5a);
        f.seekp(std::streamoff(size / 2));
        f.write(&c, 1);
    }
    const Result corrupt = renderFresh(dir_, scene);
    EXPECT_EQ(corrupt.cache, "miss") << "a corrupted entry was used";
    EXPECT_TRUE(bitIdentical(first.image, corrupt.image));
    EXPECT_EQ(entries(dir_), afterFirst);
    EXPECT_EQ(fs::file_size(entry), size);
    EXPECT_TRUE(entryLoads(entry)) << "the rebuilt entry is not valid";

    // 4. Truncated by 100 bytes: a miss, rebuilt identically. Then, on the same Renderer, other
    //    parameters and environments: each a miss with its own entry.
    fs::resize_file(entry, size - 100);
    pbr::Renderer renderer(pbr::GpuOptions{.validate = true}, dir_);
    const Result truncated = renderWith(renderer, scene);
    EXPECT_EQ(truncated.cache, "miss") << "a truncated entry was used";
    EXPECT_TRUE(bitIdentical(first.image, truncated.image));
    EXPECT_EQ(fs::file_size(entry), size);

    const pbr::Scene moreSamples = cacheScene(64);
    const Result samples64 = renderWith(renderer, moreSamples);
    EXPECT_EQ(samples64.cache, "miss") << "prefilterSamples 64 was served the entry of 32";
    EXPECT_EQ(entries(dir_).size(), 2u);

    pbr::Scene importance = scene;  // same environment without a prefiltered cube: its own key
    importance.render.ibl = pbr::IblMode::Importance;
    pbr::Renderer renderer2(pbr::GpuOptions{.validate = true}, dir_);  // renderer would reuse in memory
    const Result imp = renderWith(renderer2, importance);
    EXPECT_EQ(imp.cache, "miss") << "importance mode was served a split-sum entry";
    EXPECT_EQ(entries(dir_).size(), 3u);

    // Another environment with another face size: a 256 × 128 gradient panorama (64² faces, the
    // studio has 256²). (Not EnvironmentKind::Uniform: split-sum with its 16² cube hits the
    // prefilter mip-count bug described in ibl_furnace_test.cpp.)
    const fs::path panorama = dir_.parent_path() / (dir_.filename().string() + "_gradient.exr");
    {
        pbr::Image image(256, 128);
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 256; ++x) {
                float* p = image.at(x, y);
                p[0] = x / 255.0f, p[1] = 1.0f - y / 127.0f, p[2] = 0.5f, p[3] = 1.0f;
            }
        pbr::writeExr(panorama, image, {}, pbr::ExrOptions{.fullFloat = true});
    }
    pbr::Scene small = scene;
    small.environment.kind = pbr::EnvironmentKind::Panorama;
    small.environment.file = panorama;
    const Result smallEnv = renderWith(renderer2, small);
    EXPECT_EQ(smallEnv.cache, "miss");
    EXPECT_EQ(entries(dir_).size(), 4u);
    EXPECT_FALSE(bitIdentical(first.image, smallEnv.image));

    // 5. A fresh Renderer again: every parameter set hits its own entry and renders what it did.
    pbr::Renderer last(pbr::GpuOptions{.validate = true}, dir_);
    const Result again = renderWith(last, scene);
    EXPECT_EQ(again.cache, "hit");
    EXPECT_TRUE(bitIdentical(first.image, again.image));
    const Result again64 = renderWith(last, moreSamples);
    EXPECT_EQ(again64.cache, "hit");
    EXPECT_TRUE(bitIdentical(samples64.image, again64.image));
    const Result againSmall = renderWith(last, small);
    EXPECT_EQ(againSmall.cache, "hit");
    EXPECT_TRUE(bitIdentical(smallEnv.image, againSmall.image));
    EXPECT_EQ(entries(dir_).size(), 4u);

    std::printf("[ibl cache] studio split-sum 48²: miss %.0f ms, hit %.0f ms, corrupt→miss %.0f ms, "
                "truncated→miss %.0f ms, hit again %.0f ms; entry %.1f MB\n",
                first.ms, second.ms, corrupt.ms, truncated.ms, again.ms, double(size) / 1e6);
}

// Renderer::prepare (the batch runner calls it while the models load) builds the environment
// ahead: the frame after it renders the same image, reports how the environment was built (not
// "reused"), and the frame after that reports "reused".
TEST_F(IblCacheRender, PreparedEnvironmentIsReportedByTheFirstFrame) {
    const pbr::Scene scene = cacheScene();
    const Result plain = renderFresh(dir_, scene);  // a miss, which stores the entry
    pbr::Renderer renderer(pbr::GpuOptions{.validate = true}, dir_);
    pbr::RenderStats prepared;
    renderer.prepare(scene, prepared);
    EXPECT_EQ(prepared.iblCache, "hit");
    const Result first = renderWith(renderer, scene);
    EXPECT_EQ(first.cache, "hit");
    EXPECT_TRUE(bitIdentical(plain.image, first.image));
    EXPECT_EQ(renderWith(renderer, scene).cache, "reused");
}

}  // namespace
