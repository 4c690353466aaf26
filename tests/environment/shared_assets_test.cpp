// Every shared environment (the asset root's environments/) builds, and the timing of a typical
// build. Skipped with a message when the assets are absent.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "env_test_util.h"
#include "environment/cube_faces.h"
#include "environment/cubemap.h"
#include "environment/panorama.h"
#include "image/image_io.h"

namespace pbr {
namespace {

namespace fs = std::filesystem;

void expectFiniteNonNegative(const Cubemap& cube, const std::string& what) {
    for (size_t m = 0; m < cube.levels.size(); ++m) {
        for (float v : cube.levels[m]) {
            ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << what << " level " << m;
        }
    }
}

TEST(SharedEnvironments, EveryHdrPanoramaBuildsFinite64) {
    const fs::path root = test::environmentsRoot();
    PBR_REQUIRE_ENVIRONMENTS(root);
    int count = 0;
    for (const auto& entry : fs::directory_iterator(root)) {
        if (entry.path().extension() != ".hdr") continue;
        EnvironmentDesc env;
        env.kind = EnvironmentKind::Panorama;
        env.file = entry.path();
        const Cubemap cube = buildEnvironmentCubemap(env, 64);
        EXPECT_EQ(cube.mipCount, 7);
        expectFiniteNonNegative(cube, entry.path().filename().string());
        const ShIrradiance sh = projectSh9(cube, 2);
        EXPECT_GT(sh.coeffs[0].x + sh.coeffs[0].y + sh.coeffs[0].z, 0.0f) << entry.path();
        ++count;
    }
    EXPECT_GE(count, 17) << "the asset README lists 17 panoramas";
}

TEST(SharedEnvironments, SixFaceFoldersLoad) {
    const fs::path root = test::environmentsRoot();
    PBR_REQUIRE_ENVIRONMENTS(root);
    for (const char* folder : {"Bridge2", "Park2", "SwedishRoyalCastle", "pisaHDR", "pisa",
                               "papermill_cube/environment"}) {
        EnvironmentDesc env;
        env.kind = EnvironmentKind::CubeFaces;
        env.faces = findCubeFaceFiles(root / folder);
        const Cubemap cube = buildEnvironmentCubemap(env, 64);
        expectFiniteNonNegative(cube, folder);
        // LDR faces are sRGB-decoded to [0, 1]; something must be lit.
        const ShIrradiance sh = projectSh9(cube, 0);
        EXPECT_GT(sh.coeffs[0].x, 0.01f) << folder;
    }
}

// Building a 256² cube from a 1k panorama (resampling + mips; the file read is timed apart) should
// take well under 100 ms at -O2. The bound asserted is loose so a loaded machine does not fail it;
// the numbers are printed.
TEST(SharedEnvironments, Builds256FromA1kPanoramaQuickly) {
    const fs::path root = test::environmentsRoot();
    PBR_REQUIRE_ENVIRONMENTS(root);
    const fs::path file = root / "royal_esplanade_1k.hdr";
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::duration d) {
        return std::chrono::duration<double, std::milli>(d).count();
    };
    const auto t0 = Clock::now();
    const Image image = readImage(file);
    const double readMs = ms(Clock::now() - t0);
    double best = 1e9;
    Cubemap cube;
    for (int i = 0; i < 5; ++i) {
        const auto a = Clock::now();
        cube = makeCubemap(256);
        panoramaToCube(image, cube);
        generateMips(cube);
        best = std::min(best, ms(Clock::now() - a));
    }
    const auto b = Clock::now();
    const ShIrradiance sh = projectSh9(cube, 3);
    const double shMs = ms(Clock::now() - b);
    std::printf(
        "%dx%d panorama: read %.1f ms; 256² cube + mips, best of 5: %.1f ms; SH9 of the 32² level: "
        "%.2f ms\n",
        image.width, image.height, readMs, best, shMs);
#ifndef __SANITIZE_ADDRESS__  // the bound is for optimised builds: -O1 + ASan took 3.4 s here
    EXPECT_LT(best, 1000.0);
#endif
    EXPECT_GT(sh.coeffs[0].x, 0.0f);
}

}  // namespace
}  // namespace pbr
