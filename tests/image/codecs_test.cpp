// pbrender reads and writes PNG, JPEG, EXR and HDR with the small libraries made for them
// (image/codecs.h). OpenImageIO is the independent oracle here: files it writes must read back
// with its values, and files pbrender writes must read back in OpenImageIO as written.
#include "image/codecs.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <zlib.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "image/image_io.h"
#include "assets/asset_root.h"

namespace fs = std::filesystem;
using pbr::codec::Decoded;

namespace {

fs::path tempPath(const std::string& name) {
    return fs::temp_directory_path() / ("pbr_codecs_" + std::to_string(::getpid()) + "_" + name);
}

// A pattern that touches every value of 8-bit and many of 16-bit channels.
std::vector<float> pattern(int w, int h, int channels) {
    std::vector<float> px(size_t(w) * size_t(h) * size_t(channels));
    for (size_t i = 0; i < px.size(); ++i) px[i] = float((i * 37) % 256) / 255.0f;
    return px;
}

void writeWithOiio(const fs::path& path, int w, int h, int channels, OIIO::TypeDesc stored,
                   const std::vector<float>& px) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, channels, stored);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // the values are straight alpha, as glTF's
    ASSERT_TRUE(out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
}

// Straight (unassociated) alpha, as glTF textures and pbrender's readers keep it; OpenImageIO's
// default would premultiply colours by alpha.
Decoded readWithOiio(const fs::path& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    Decoded d;
    if (!in) return d;
    d.width = in->spec().width, d.height = in->spec().height, d.channels = in->spec().nchannels;
    d.pixels.resize(size_t(d.width) * size_t(d.height) * size_t(d.channels));
    EXPECT_TRUE(in->read_image(0, 0, 0, d.channels, OIIO::TypeDesc::FLOAT, d.pixels.data()));
    return d;
}

// readImage(path) must throw InputError naming the file and saying `what`; removes the file.
void expectRefusedNamingTheFile(const fs::path& path, const std::string& what) {
    try {
        pbr::readImage(path);
        FAIL() << "expected InputError";
    } catch (const pbr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    fs::remove(path);
}

void expectSame(const Decoded& ours, const Decoded& oiio, float tolerance) {
    ASSERT_EQ(ours.width, oiio.width);
    ASSERT_EQ(ours.height, oiio.height);
    ASSERT_EQ(ours.channels, oiio.channels);
    ASSERT_EQ(ours.pixels.size(), oiio.pixels.size());
    float worst = 0;
    for (size_t i = 0; i < ours.pixels.size(); ++i) worst = std::max(worst, std::abs(ours.pixels[i] - oiio.pixels[i]));
    EXPECT_LE(worst, tolerance);
}

struct IntegerCase {
    const char* name;
    int channels;
    OIIO::TypeDesc stored;
};

class IntegerPng : public ::testing::TestWithParam<IntegerCase> {};

TEST_P(IntegerPng, ReadsAsOpenImageIoDoes) {
    const IntegerCase c = GetParam();
    const fs::path path = tempPath(std::string(c.name) + ".png");
    writeWithOiio(path, 23, 11, c.channels, c.stored, pattern(23, 11, c.channels));
    expectSame(pbr::codec::readPng(path), readWithOiio(path), 0.0f);
    fs::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Layouts, IntegerPng,
                         ::testing::Values(IntegerCase{"grey8", 1, OIIO::TypeDesc::UINT8},
                                           IntegerCase{"greyalpha8", 2, OIIO::TypeDesc::UINT8},
                                           IntegerCase{"rgb8", 3, OIIO::TypeDesc::UINT8},
                                           IntegerCase{"rgba8", 4, OIIO::TypeDesc::UINT8},
                                           IntegerCase{"grey16", 1, OIIO::TypeDesc::UINT16},
                                           IntegerCase{"rgba16", 4, OIIO::TypeDesc::UINT16}),
                         [](const auto& p) { return std::string(p.param.name); });

// A data window far from the origin (an EXR crop of a huge frame) is read into a buffer of the
// window's size, pixel for pixel as OpenImageIO reads it.
TEST(Codecs, ExrWithADataWindowFarFromTheOriginReadsAsOpenImageIoDoes) {
    const fs::path path = tempPath("window.exr");
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(7, 5, 4, OIIO::TypeDesc::FLOAT);
    spec.x = 1000000, spec.y = 2000000;
    spec.full_x = 0, spec.full_y = 0, spec.full_width = 8, spec.full_height = 8;
    const std::vector<float> px = pattern(7, 5, 4);
    ASSERT_TRUE(out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
    const Decoded ours = pbr::codec::readExr(path);
    EXPECT_EQ(ours.width, 7);
    EXPECT_EQ(ours.height, 5);
    expectSame(ours, readWithOiio(path), 0.0f);
    EXPECT_EQ(ours.pixels, px);
}

TEST(Codecs, JpegReadsAsOpenImageIoDoes) {
    const fs::path path = tempPath("rgb.jpg");
    writeWithOiio(path, 32, 16, 3, OIIO::TypeDesc::UINT8, pattern(32, 16, 3));
    // Both decode with libjpeg-turbo's default (islow) IDCT: identical bytes.
    expectSame(pbr::codec::readJpeg(path), readWithOiio(path), 0.0f);
    fs::remove(path);
}

// glTF textures: JPEG bytes in memory straight to RGBA8, grey expanded, alpha 255.
TEST(Codecs, JpegInMemoryDecodesToRgba8AsOpenImageIoReadsIt) {
    for (int channels : {1, 3}) {
        const fs::path path = tempPath("mem.jpg");
        writeWithOiio(path, 24, 8, channels, OIIO::TypeDesc::UINT8, pattern(24, 8, channels));
        std::ifstream in(path, std::ios::binary);
        const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        int w = 0, h = 0;
        std::vector<uint8_t> rgba;
        std::string error;
        ASSERT_TRUE(pbr::codec::decodeJpegRgba8(bytes, w, h, rgba, error)) << error;
        const Decoded oiio = readWithOiio(path);
        ASSERT_EQ(w, 24);
        ASSERT_EQ(h, 8);
        int worst = 0;
        for (size_t i = 0; i < size_t(w * h); ++i) {
            for (size_t c = 0; c < 3; ++c) {
                const float v = oiio.pixels[i * size_t(channels) + (channels == 1 ? 0 : c)];
                worst = std::max(worst, std::abs(int(rgba[i * 4 + c]) - int(std::lround(v * 255.0f))));
            }
            EXPECT_EQ(rgba[i * 4 + 3], 255);
        }
        EXPECT_EQ(worst, 0) << channels << " channels";
        fs::remove(path);
    }
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;
    std::string error;
    const std::vector<uint8_t> truncated = {0xFF, 0xD8, 0xFF, 0xE0, 0x00};
    EXPECT_FALSE(pbr::codec::decodeJpegRgba8(truncated, w, h, rgba, error));
    EXPECT_FALSE(error.empty());
}

TEST(Codecs, HalfAndFloatExrReadAsOpenImageIoDoes) {
    for (OIIO::TypeDesc stored : {OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT}) {
        const fs::path path = tempPath("rgba.exr");
        std::vector<float> px = pattern(17, 9, 4);
        for (float& v : px) v = v * 40.0f - 3.0f;  // HDR and negative values survive
        writeWithOiio(path, 17, 9, 4, stored, px);
        expectSame(pbr::codec::readExr(path), readWithOiio(path), 0.0f);
        fs::remove(path);
    }
}

TEST(Codecs, HdrPanoramaReadsAsOpenImageIoDoes) {
    const fs::path root = pbr::test::assetRoot();
    if (root.empty()) GTEST_SKIP() << "shared assets absent (set PBRENDER_ASSET_ROOT)";
    const fs::path path = root / "environments" / "royal_esplanade_1k.hdr";
    Decoded oiio = readWithOiio(path);
    // OpenImageIO and stb_image expand RGBE identically up to float rounding.
    float peak = 0;
    for (float v : oiio.pixels) peak = std::max(peak, v);
    expectSame(pbr::codec::readHdr(path), oiio, peak * 1e-6f);
}

TEST(Codecs, WrittenPngAndExrReadBackInOpenImageIo) {
    const std::vector<float> px = pattern(13, 7, 4);
    std::vector<uint8_t> bytes(px.size());
    for (size_t i = 0; i < px.size(); ++i) bytes[i] = uint8_t(std::lround(px[i] * 255.0f));
    const fs::path png = tempPath("ours.png");
    pbr::codec::writePng(png, png, bytes.data(), 13, 7, 4, {{"Software", "pbrender test"}}, 6);
    Decoded back = readWithOiio(png);
    EXPECT_EQ(back.channels, 4);
    expectSame(back, Decoded{13, 7, 4, false, px}, 1e-6f);  // v/255 in float, both ways
    auto in = OIIO::ImageInput::open(png.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("Software"), "pbrender test");

    const fs::path exr = tempPath("ours.exr");
    pbr::codec::writeExr(exr, exr, px.data(), 13, 7, {.channelNames = {"R", "G", "B", "A"}, .fullFloat = true}, {});
    expectSame(readWithOiio(exr), Decoded{13, 7, 4, true, px}, 0.0f);
    fs::remove(png);
    fs::remove(exr);
}

// A 69-byte PNG may claim 65535²: it is refused from its header, naming the file.
TEST(Codecs, AnImageClaimingTooManyPixelsIsRefusedBeforeDecoding) {
    const fs::path path = tempPath("liar.png");
    {
        std::vector<uint8_t> one = {0, 0, 0, 255};
        std::vector<uint8_t> png = pbr::codec::encodePng(one.data(), 1, 1, 4, 6);
        // IHDR (bytes 12-28: type and data) with width and height 65535, and its CRC recomputed.
        for (int i : {16, 20}) png[size_t(i)] = 0, png[size_t(i) + 1] = 0, png[size_t(i) + 2] = 0xFF, png[size_t(i) + 3] = 0xFF;
        const uLong crc = crc32(0, png.data() + 12, 17);
        for (int i = 0; i < 4; ++i) png[size_t(29 + i)] = uint8_t(crc >> (24 - 8 * i));
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    }
    expectRefusedNamingTheFile(path, "65535x65535 pixels: the limit is");
}

// Found by fuzz_image (tests/fuzz): a 250-byte PNG whose tEXt chunk claimed 1.1 GB made libpng
// allocate and clear that much (5 s, 1 GB resident) before it found the file too short.
TEST(Codecs, APngChunkClaimingMoreThanAChunkMayHoldIsRefusedWithoutAllocatingIt) {
    const fs::path path = tempPath("chunk-liar.png");
    {
        std::vector<uint8_t> one = {0, 0, 0, 255};
        std::vector<uint8_t> png = pbr::codec::encodePng(one.data(), 1, 1, 4, 6);
        png.resize(33);  // signature and IHDR; then a tEXt chunk of 2^30 bytes, of which 12 are there
        const uint8_t text[] = {0x40, 0, 0, 0, 't', 'E', 'X', 't', 'S', 'o', 'f', 't', 'w', 'a', 'r', 'e', 0, 'a', 'b', 'c'};
        png.insert(png.end(), std::begin(text), std::end(text));
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    }
    expectRefusedNamingTheFile(path, "a chunk claims 10737418");
}

// Found by fuzz_image: OpenEXR sizes a string attribute by its claim before reading it, so a
// 250-byte file claiming a 1.8 GB string took 1.8 GB of memory. The claim is checked against the
// bytes the file has.
TEST(Codecs, AnExrAttributeClaimingMoreBytesThanTheFileHasIsRefused) {
    const fs::path path = tempPath("attribute-liar.exr");
    {
        std::vector<uint8_t> exr = {0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0};  // magic, version 2
        const std::string attribute("Software\0string\0", 16);
        exr.insert(exr.end(), attribute.begin(), attribute.end());
        const uint8_t size[] = {0, 0, 0, 0x08};  // 2^27 bytes, little-endian
        exr.insert(exr.end(), std::begin(size), std::end(size));
        exr.insert(exr.end(), {'o', 'i', 'i', 'o', 0});
        std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(exr.data()), std::streamsize(exr.size()));
    }
    try {
        pbr::readImage(path);
        FAIL() << "expected InputError";
    } catch (const pbr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'Software' (string) claims 134217728 bytes, but the file has 5 left"),
                  std::string::npos)
            << e.what();
    }
    fs::remove(path);
}

// Found by fuzz_image: stb_image reads zeros past the end of a Radiance file, and a run-length
// scanline cut short then looped forever on "copy 0 bytes" (a 119-byte file hung pbrender).
TEST(Codecs, ATruncatedRunLengthHdrScanlineIsAnErrorNotAHang) {
    const fs::path path = tempPath("truncated-rle.hdr");
    const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n";
    const std::string scanline("\x02\x02\x00\x10\x03\x0e\x16\x1e", 8);  // 16 wide, 3 of 16 red bytes
    std::ofstream(path, std::ios::binary) << header << scanline;
    for (bool headerOnly : {false, true}) {
        try {
            const Decoded d = pbr::codec::readHdr(path, headerOnly);
            EXPECT_TRUE(headerOnly) << "expected InputError";
            EXPECT_EQ(d.width, 16);
            EXPECT_EQ(d.height, 8);
        } catch (const pbr::InputError& e) {
            EXPECT_FALSE(headerOnly) << e.what();
            EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("ends early (truncated)"), std::string::npos) << e.what();
        }
    }
    fs::remove(path);
}

}  // namespace
