// AOV channels and the IBL disk cache, through the executable.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "cli/run_pbrender.h"
#include "image/image_io.h"

namespace fs = std::filesystem;

namespace {

TEST(CliOutputs, AovsBecomeNamedExrChannels) {
    const auto dir = freshTempDir("aov");
    const fs::path exr = dir / "a.exr";
    const RunResult r = runPbrender("render --no-cache --validate --width 48 --height 48 --aov basecolor,normal,depth -o '" +
                                    exr.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto in = OIIO::ImageInput::open(exr.string());
    ASSERT_TRUE(in);
    const auto& names = in->spec().channelnames;
    for (const char* n : {"R", "G", "B", "A", "basecolor.R", "basecolor.G", "basecolor.B", "N.X", "N.Y", "N.Z", "Z"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    // The centre pixel is on a sphere facing the camera: its normal points roughly at it (+Z).
    const int nz = int(std::find(names.begin(), names.end(), "N.Z") - names.begin());
    const int z = int(std::find(names.begin(), names.end(), "Z") - names.begin());
    std::vector<float> pixels(size_t(48) * 48 * names.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, int(names.size()), OIIO::TypeDesc::FLOAT, pixels.data()));
    const float* centre = pixels.data() + (size_t(24) * 48 + 24) * names.size();
    EXPECT_GT(centre[nz], 0.9f);
    EXPECT_GT(centre[z], 1.0f) << "camera distance in scene units";
}

TEST(CliOutputs, UnknownAovIsBadInput) {
    const auto dir = freshTempDir("badaov");
    const RunResult r = runPbrender("render --aov basecolour -o '" + (dir / "a.exr").string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "basecolour")) << r.err;
    EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliOutputs, SecondRenderOfAnEnvironmentHitsTheCache) {
    const auto dir = freshTempDir("cache");
    const std::string args = "render --ibl split-sum --width 32 --height 32 --cache-dir '" + (dir / "cache").string() + "' ";
    const RunResult first = runPbrender(args + "-o '" + (dir / "a.exr").string() + "'");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_TRUE(contains(first.err, "IBL cache miss")) << first.err;
    const RunResult second = runPbrender(args + "-o '" + (dir / "b.exr").string() + "'");
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_TRUE(contains(second.err, "IBL cache hit")) << second.err;
    EXPECT_EQ(pbr::readImage(dir / "a.exr").pixels, pbr::readImage(dir / "b.exr").pixels);
    const RunResult off = runPbrender("render --no-cache --width 16 --height 16 -o '" + (dir / "c.exr").string() + "'");
    EXPECT_TRUE(contains(off.err, "IBL cache off")) << off.err;
}

}  // namespace
