// assets/decoded_image_cache.h: entries round-trip bit-exactly; a damaged, truncated or renamed
// entry is a warning, is removed and is a miss; a folder others may write is not used; and a
// glTF loaded through the cache gets the texels decoding gives, also after its image changes.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "assets/decoded_image_cache.h"
#include "assets/gltf_loader.h"
#include "gltf_builder.h"
#include "image/codecs.h"

namespace pbr {
namespace {

namespace fs = std::filesystem;

ImageData noiseImage(int width, int height, uint32_t seed) {
    ImageData image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * size_t(height) * 4);
    for (uint8_t& b : image.rgba) b = uint8_t((seed = seed * 1664525u + 1013904223u) >> 24);
    return image;
}

// A folder of mode 0700 in the running test's directory (test::testDir() empties that only on
// the test's first call).
fs::path privateDir(const std::string& name) {
    static std::string test;
    static fs::path base;
    const std::string current = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    if (current != test) test = current, base = test::testDir();
    const fs::path dir = base / name;
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::owner_all);
    return dir;
}

std::vector<char> readAll(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& file, const std::vector<char>& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

const std::string kKey = DecodedImageCache::keyOf(std::vector<uint8_t>{1, 2, 3});

TEST(DecodedImageCache, RoundTripIsBitExact) {
    const DecodedImageCache cache(privateDir("cache"));
    const ImageData image = noiseImage(300, 200, 7);
    EXPECT_EQ(cache.lookup(kKey).state, DecodedImageCache::State::Miss);
    cache.markSeen(kKey);
    EXPECT_EQ(cache.lookup(kKey).state, DecodedImageCache::State::Seen);
    cache.store(kKey, image);
    const DecodedImageCache::Lookup loaded = cache.lookup(kKey);
    ASSERT_EQ(loaded.state, DecodedImageCache::State::Hit);
    EXPECT_EQ(loaded.image.width, 300);
    EXPECT_EQ(loaded.image.height, 200);
    EXPECT_EQ(loaded.image.rgba, image.rgba);
    EXPECT_NE(DecodedImageCache::keyOf(std::vector<uint8_t>{1, 2, 4}), kKey);
    EXPECT_EQ(kKey.size(), 40u);
}

// Stores an entry, damages its file, and expects one warning naming the file and `reason`, the
// file removed, and a miss.
void expectRejected(const std::function<void(std::vector<char>&)>& damage, const std::string& reason) {
    const DecodedImageCache cache(privateDir("cache"));
    cache.store(kKey, noiseImage(64, 64, 3));
    const fs::path file = cache.entryPath(kKey);
    std::vector<char> bytes = readAll(file);
    damage(bytes);
    writeAll(file, bytes);
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(cache.lookup(kKey).state, DecodedImageCache::State::Miss);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(file.string()), std::string::npos) << err;
    EXPECT_NE(err.find(reason), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(file));
}

TEST(DecodedImageCache, DamagedEntriesAreMissesThatGo) {
    expectRejected([](auto& b) { b[b.size() / 2] ^= 0x20; }, "checksum mismatch");
    expectRejected([](auto& b) { b.resize(b.size() - 100); }, "truncated");
    expectRejected([](auto& b) { b.push_back(0); }, "trailing bytes");
    expectRejected([](auto& b) { b[0] = 'X'; }, "not an entry of this version and key");
    expectRejected([](auto& b) { b.resize(10); }, "truncated");
}

TEST(DecodedImageCache, AnEntryUnderAnotherKeyIsAMiss) {
    const DecodedImageCache cache(privateDir("cache"));
    const std::string other = DecodedImageCache::keyOf(std::vector<uint8_t>{9});
    cache.store(other, noiseImage(32, 32, 5));
    fs::copy_file(cache.entryPath(other), cache.entryPath(kKey));  // a rename
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(cache.lookup(kKey).state, DecodedImageCache::State::Miss);
    EXPECT_NE(::testing::internal::GetCapturedStderr().find("not an entry of this version and key"), std::string::npos);
    EXPECT_EQ(cache.lookup(other).state, DecodedImageCache::State::Hit);
}

TEST(DecodedImageCache, AFolderOthersMayWriteIsNotUsed) {
    const fs::path dir = privateDir("shared");
    fs::permissions(dir, fs::perms::all);  // 0777
    const DecodedImageCache cache(dir);
    cache.store(kKey, noiseImage(32, 32, 1));
    EXPECT_FALSE(fs::exists(cache.entryPath(kKey)));
    fs::permissions(dir, fs::perms::owner_all);
    cache.store(kKey, noiseImage(32, 32, 1));
    fs::permissions(dir, fs::perms::all);
    EXPECT_EQ(cache.lookup(kKey).state, DecodedImageCache::State::Miss) << "an entry in a folder others may write was used";
}

// A textured triangle whose base colour image is `png` beside it.
fs::path texturedModel(const fs::path& dir, const std::string& png) {
    test::GltfBuilder b;
    const int pos = b.floats(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int uv = b.floats(std::vector<glm::vec2>{{0, 1}, {1, 1}, {0, 0}});
    const std::string attrs = "\"attributes\":{\"POSITION\":" + std::to_string(pos) +
                              ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"material\":0";
    return b.write(dir, "model.gltf",
                   test::singlePrimitive(attrs, "\"images\":[{\"uri\":\"" + png + "\"}],\"textures\":[{\"source\":0}]") +
                       ",\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}]");
}

void writePngFile(const fs::path& file, const ImageData& image) {
    const std::vector<uint8_t> png = codec::encodePng(image.rgba.data(), image.width, image.height, 4, 1);
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
}

std::vector<uint8_t> fileBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t entryCount(const fs::path& dir) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".pbrimg";
    return n;
}

TEST(DecodedImageCache, LoadingThroughTheCacheGivesTheDecodedTexels) {
    const fs::path dir = privateDir("model"), cacheDir = privateDir("images");
    const ImageData first = noiseImage(256, 256, 11), second = noiseImage(256, 256, 12);
    writePngFile(dir / "base.png", first);
    const fs::path model = texturedModel(dir, "base.png");
    const Model uncached = loadGltf(model);
    const std::string key = DecodedImageCache::keyOf(fileBytes(dir / "base.png"));
    const DecodedImageCache cache(cacheDir);
    const Model marked = loadGltf(model, {.imageCacheDir = cacheDir});  // first decode: a marker
    EXPECT_EQ(cache.lookup(key).state, DecodedImageCache::State::Seen);
    const Model stored = loadGltf(model, {.imageCacheDir = cacheDir});  // second: stored
    EXPECT_EQ(cache.lookup(key).state, DecodedImageCache::State::Hit);
    const Model hit = loadGltf(model, {.imageCacheDir = cacheDir});
    ASSERT_EQ(hit.images.size(), 1u);
    EXPECT_EQ(uncached.images[0].rgba, first.rgba);
    EXPECT_EQ(marked.images[0].rgba, first.rgba);
    EXPECT_EQ(stored.images[0].rgba, first.rgba);
    EXPECT_EQ(hit.images[0].rgba, first.rgba);
    EXPECT_EQ(hit.images[0].name, "base.png");
    EXPECT_EQ(entryCount(cacheDir), 1u);
    // Content-addressed: a changed file is decoded again, never served the old texels.
    writePngFile(dir / "base.png", second);
    EXPECT_EQ(loadGltf(model, {.imageCacheDir = cacheDir}).images[0].rgba, second.rgba);
    EXPECT_EQ(loadGltf(model, {.imageCacheDir = cacheDir}).images[0].rgba, second.rgba);
    EXPECT_EQ(loadGltf(model, {.imageCacheDir = cacheDir}).images[0].rgba, second.rgba);
    EXPECT_EQ(entryCount(cacheDir), 2u);
}

TEST(DecodedImageCache, SmallImagesAreNotStored) {
    const fs::path dir = privateDir("small"), cacheDir = privateDir("small-cache");
    writePngFile(dir / "tiny.png", noiseImage(64, 64, 2));  // 16 KB of texels
    const fs::path model = texturedModel(dir, "tiny.png");
    loadGltf(model, {.imageCacheDir = cacheDir});
    loadGltf(model, {.imageCacheDir = cacheDir});
    EXPECT_EQ(entryCount(cacheDir), 0u);
}

}  // namespace
}  // namespace pbr
