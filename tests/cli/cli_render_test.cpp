// End-to-end renders of the built-in default scene through the executable, under validation.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

#include "cli/run_pbrender.h"
#include "image/image_io.h"

namespace fs = std::filesystem;

namespace {

TEST(CliRender, DefaultSceneUnderValidationWritesPngAndExr) {
    const auto dir = freshTempDir("default");
    const fs::path png = dir / "a.png", exr = dir / "a.exr";
    const RunResult r = runPbrender("render --validate --width 96 --height 64 -o '" + png.string() + "' -o '" +
                                    exr.string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(contains(r.err, "validation")) << r.err;
    EXPECT_TRUE(contains(r.err, "96x64")) << "summary line\n" << r.err;
    const pbr::Image linear = pbr::readImage(exr);
    ASSERT_EQ(linear.width, 96);
    ASSERT_EQ(linear.height, 64);
    const auto [lo, hi] = std::minmax_element(linear.pixels.begin(), linear.pixels.end());
    EXPECT_LT(*lo + 0.05f, *hi) << "the image must not be constant";
    EXPECT_TRUE(std::all_of(linear.pixels.begin(), linear.pixels.end(), [](float v) { return std::isfinite(v); }));

    // The centre sphere (red base colour) is redder than it is blue.
    const float* centre = linear.at(48, 32);
    EXPECT_GT(centre[0], centre[2]) << centre[0] << " " << centre[2];

    // The PNG is the documented display transform of the EXR's radiance (default: neutral).
    const pbr::Image display = pbr::toDisplay(linear, 0.0f, pbr::ToneMapper::Neutral);
    const pbr::Image encoded = pbr::readImageRaw(png);
    ASSERT_EQ(encoded.pixels.size(), display.pixels.size());
    float worst = 0.0f;
    for (size_t i = 0; i < display.pixels.size(); ++i) worst = std::max(worst, std::abs(encoded.pixels[i] - display.pixels[i]));
    EXPECT_LE(worst, 2.5f / 255.0f) << "half-float EXR rounding plus 8-bit quantisation";

    auto in = OIIO::ImageInput::open(exr.string());
    ASSERT_TRUE(in);
    EXPECT_TRUE(contains(in->spec().get_string_attribute("pbrender:device"), "llvmpipe"));
    EXPECT_FALSE(in->spec().get_string_attribute("pbrender:version").empty());
}

TEST(CliRender, ExposureAndToneMappingDoNotChangeTheExr) {
    const auto dir = freshTempDir("exposure");
    const std::string common = "render --width 48 --height 32 --msaa 1 ";
    ASSERT_EQ(runPbrender(common + "-o '" + (dir / "a.exr").string() + "' -o '" + (dir / "a.png").string() + "'").exitCode, 0);
    ASSERT_EQ(runPbrender(common + "--exposure 2 --tonemap aces -o '" + (dir / "b.exr").string() + "' -o '" +
                          (dir / "b.png").string() + "'").exitCode, 0);
    const pbr::Image a = pbr::readImage(dir / "a.exr"), b = pbr::readImage(dir / "b.exr");
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_NE(pbr::readImageRaw(dir / "a.png").pixels, pbr::readImageRaw(dir / "b.png").pixels);
}

TEST(CliRender, FloatFlagWritesFullFloatExr) {
    const auto dir = freshTempDir("float");
    ASSERT_EQ(runPbrender("render --width 32 --height 32 --float -o '" + (dir / "f.exr").string() + "'").exitCode, 0);
    auto in = OIIO::ImageInput::open((dir / "f.exr").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
}

TEST(CliRender, StatsFileHasEveryStage) {
    const auto dir = freshTempDir("stats");
    ASSERT_EQ(runPbrender("render --width 32 --height 32 -o '" + (dir / "a.png").string() + "' --stats '" +
                          (dir / "s.json").string() + "'").exitCode, 0);
    const std::string stats = readFile(dir / "s.json");
    for (const char* stage : {"parse", "load", "environment", "pipelines", "upload", "render", "readback", "encode"})
        EXPECT_TRUE(contains(stats, std::string("\"") + stage + "\"")) << stage << "\n" << stats;
}

}  // namespace
