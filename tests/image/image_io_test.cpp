#include "image/image_io.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace {

fs::path imageTempPath(const std::string& name) {
    return fs::temp_directory_path() / ("pbr_image_" + std::to_string(::getpid()) + "_" + name);
}

pbr::Image ramp() {
    pbr::Image img(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) {
            float* p = img.at(x, y);
            p[0] = x * 0.5f;  // up to 3.5: HDR values must survive in EXR
            p[1] = y * 0.25f;
            p[2] = 0.125f;
            p[3] = 1.0f;
        }
    return img;
}

TEST(ImageIo, ExrStoresLinearValuesAndMetadata) {
    const fs::path path = imageTempPath("a.exr");
    pbr::writeExr(path, ramp(), {{"pbrender:version", "test"}}, {.fullFloat = true});
    const pbr::Image back = pbr::readImage(path);
    ASSERT_EQ(back.width, 8);
    ASSERT_EQ(back.height, 4);
    EXPECT_FLOAT_EQ(back.at(7, 0)[0], 3.5f);
    EXPECT_FLOAT_EQ(back.at(0, 3)[1], 0.75f);
    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("pbrender:version"), "test");
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    fs::remove(path);
}

TEST(ImageIo, ExrDefaultsToHalf) {
    const fs::path path = imageTempPath("h.exr");
    pbr::writeExr(path, ramp(), {});
    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
    EXPECT_EQ(in->spec().nchannels, 4);
    EXPECT_NEAR(pbr::readImage(path).at(3, 0)[0], 1.5f, 1e-3);
    fs::remove(path);
}

TEST(ImageIo, PngIsToneMappedSrgb) {
    const fs::path path = imageTempPath("a.png");
    pbr::Image img(1, 1);
    img.pixels = {0.2f, 2.0f, 0.0f, 1.0f};
    pbr::writePng(path, img, {}, {.exposureEV = 0.0f, .toneMapper = pbr::ToneMapper::None});
    const pbr::Image raw = pbr::readImageRaw(path);  // still sRGB-encoded, 0..1
    EXPECT_FLOAT_EQ(raw.pixels[0], 124.0f / 255.0f);  // sRGB(0.2) = 0.48453 → 123.56 → 124
    EXPECT_FLOAT_EQ(raw.pixels[1], 1.0f);
    EXPECT_FLOAT_EQ(raw.pixels[2], 0.0f);
    // readImage decodes sRGB back to linear.
    EXPECT_NEAR(pbr::readImage(path).pixels[0], 0.2f, 0.002f);
    fs::remove(path);
}

TEST(ImageIo, OutputKindByExtension) {
    EXPECT_EQ(pbr::outputKindFor("a.EXR"), pbr::OutputKind::Exr);
    EXPECT_EQ(pbr::outputKindFor("dir/b.png"), pbr::OutputKind::Png);
    EXPECT_FALSE(pbr::outputKindFor("c.jpg"));
    EXPECT_FALSE(pbr::outputKindFor("noext"));
}

TEST(ImageIo, UnreadableFileNamesIt) {
    try {
        pbr::readImage("/nonexistent/x.exr");
        FAIL();
    } catch (const pbr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/x.exr"), std::string::npos);
    }
}

}  // namespace
