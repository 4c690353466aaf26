// The IBL disk cache: keys (content hash + parameters), exact round trips, and bad entries being
// detected, reported once, removed and never used.
#include "environment/ibl_cache.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "core/error.h"
#include "env_test_util.h"

namespace fs = std::filesystem;

namespace pbr {
namespace {

// A cube of deterministic pseudo-random floats (with a few awkward values) and `mips` levels.
Cubemap noiseCube(int size, int mips, std::uint32_t seed) {
    Cubemap cube;
    cube.size = size;
    cube.mipCount = mips;
    std::uint32_t state = seed * 747796405u + 2891336453u;
    for (int m = 0; m < mips; ++m) {
        const int s = std::max(1, size >> m);
        std::vector<float> level(std::size_t(6) * s * s * 4);
        for (float& v : level) {
            state = state * 1664525u + 1013904223u;
            v = float(state >> 8) / float(1 << 24) * 100.0f - 10.0f;
        }
        cube.levels.push_back(std::move(level));
    }
    cube.levels[0][0] = -0.0f;
    cube.levels[0][1] = std::numeric_limits<float>::denorm_min();
    cube.levels[0][2] = std::numeric_limits<float>::quiet_NaN();
    cube.levels[0][3] = std::numeric_limits<float>::infinity();
    return cube;
}

IblData sampleData(int size = 16, int prefilterSize = 8, int prefilterLevels = 4, int tableSize = 4) {
    IblData data;
    data.radiance = noiseCube(size, fullMipCount(size), 1);
    if (prefilterSize > 0) data.prefiltered = noiseCube(prefilterSize, prefilterLevels, 2);
    data.tableSize = tableSize;
    for (int i = 0; i < tableSize * tableSize * 4; ++i) data.table.push_back(0.25f * float(i) - 3.0f);
    for (int i = 0; i < 9; ++i) data.sh.coeffs[i] = glm::vec3(float(i), -0.5f * float(i), 1e-7f);
    return data;
}

// Bitwise equality (NaN payloads and -0 included).
void expectSameCube(const Cubemap& a, const Cubemap& b) {
    ASSERT_EQ(a.size, b.size);
    ASSERT_EQ(a.mipCount, b.mipCount);
    ASSERT_EQ(a.levels.size(), b.levels.size());
    for (std::size_t m = 0; m < a.levels.size(); ++m) {
        ASSERT_EQ(a.levels[m].size(), b.levels[m].size()) << "level " << m;
        EXPECT_EQ(
            std::memcmp(a.levels[m].data(), b.levels[m].data(), a.levels[m].size() * sizeof(float)),
            0)
            << "level " << m;
    }
}

void expectSameData(const IblData& a, const IblData& b) {
    expectSameCube(a.radiance, b.radiance);
    expectSameCube(a.prefiltered, b.prefiltered);
    EXPECT_EQ(std::memcmp(&a.sh, &b.sh, sizeof a.sh), 0);
    EXPECT_EQ(a.tableSize, b.tableSize);
    EXPECT_EQ(a.table, b.table);
}

std::vector<unsigned char> readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& file, const std::vector<unsigned char>& bytes) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

const std::string kKey = "0123456789abcdef0123456789abcdef01234567";
const std::string kOtherKey = "fedcba9876543210fedcba9876543210fedcba98";

// Stores an entry, damages its file with `damage`, and expects load to warn once (naming the file
// and `reason`), delete the file and miss; a second load is a silent miss.
void expectRejected(const std::function<void(std::vector<unsigned char>&)>& damage,
                    const std::string& reason) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    cache.store(kKey, sampleData());
    const fs::path file = cache.entryPath(kKey);
    ASSERT_TRUE(fs::is_regular_file(file));
    std::vector<unsigned char> bytes = readBytes(file);
    damage(bytes);
    writeBytes(file, bytes);

    ::testing::internal::CaptureStderr();
    const std::optional<IblData> loaded = cache.load(kKey);
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_FALSE(loaded.has_value());
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("warning: " + file.string()), std::string::npos) << err;
    EXPECT_NE(err.find(reason), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(file)) << "a bad entry is removed";

    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(cache.load(kKey).has_value());
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(IblCache, RoundTripIsExact) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path / "sub" / "dir");  // created on the first store
    const IblData data = sampleData();
    ::testing::internal::CaptureStderr();
    cache.store(kKey, data);
    const std::optional<IblData> loaded = cache.load(kKey);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    ASSERT_TRUE(loaded.has_value());
    expectSameData(data, *loaded);
    EXPECT_EQ(cache.entryPath(kKey), tmp.path / "sub" / "dir" / (kKey + ".pbribl"));
    EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path / "sub" / "dir"), {}), 1)
        << "no temporary files are left behind";
}

TEST(IblCache, RoundTripWithoutPrefilteredCube) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    const IblData data = sampleData(8, 0);
    cache.store(kKey, data);
    const std::optional<IblData> loaded = cache.load(kKey);
    ASSERT_TRUE(loaded.has_value());
    expectSameData(data, *loaded);
    EXPECT_EQ(loaded->prefiltered.size, 0);
    EXPECT_TRUE(loaded->prefiltered.levels.empty());
}

TEST(IblCache, RoundTripOfTinyAndOddSizes) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    const IblData tiny = sampleData(1, 0);  // the whole entry is shorter than a maximal header
    cache.store("k", tiny);
    std::optional<IblData> loaded = cache.load("k");
    ASSERT_TRUE(loaded.has_value());
    expectSameData(tiny, *loaded);

    const IblData odd = sampleData(6, 3, 2);  // levels 6, 3, 1 and 3, 1
    cache.store(kKey, odd);
    loaded = cache.load(kKey);
    ASSERT_TRUE(loaded.has_value());
    expectSameData(odd, *loaded);
}

TEST(IblCache, StoreReplacesAnEntry) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    cache.store(kKey, sampleData(8));
    const IblData second = sampleData(32, 16, 5);
    cache.store(kKey, second);
    const std::optional<IblData> loaded = cache.load(kKey);
    ASSERT_TRUE(loaded.has_value());
    expectSameData(second, *loaded);
}

// A realistic entry (256² radiance with 9 mips, 128² prefiltered with 6 levels): exact, and the
// times are reported for docs/environments.md.
TEST(IblCache, RoundTripOfA256CubeWithMips) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    const IblData data = sampleData(256, 128, 6);
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    cache.store(kKey, data);
    const auto t1 = Clock::now();
    const std::optional<IblData> loaded = cache.load(kKey);
    const auto t2 = Clock::now();
    ASSERT_TRUE(loaded.has_value());
    expectSameData(data, *loaded);
    const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    std::printf("[ timing ] entry %.2f MB: store %.2f ms, load %.2f ms\n",
                double(fs::file_size(cache.entryPath(kKey))) / 1e6, ms(t1 - t0), ms(t2 - t1));
}

TEST(IblCache, MissOnEmptyOrMissingFolder) {
    test::TempFolder tmp;
    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(IblCache(tmp.path).load(kKey).has_value());
    EXPECT_FALSE(IblCache(tmp.path / "does-not-exist").load(kKey).has_value());
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "a miss is silent";
    EXPECT_FALSE(fs::exists(tmp.path / "does-not-exist")) << "load creates nothing";
}

TEST(IblCache, TruncatedEntryIsRejected) {
    expectRejected([](auto& b) { b.erase(b.end() - 100, b.end()); }, "truncated");
    expectRejected([](auto& b) { b.resize(b.size() / 2); }, "truncated");
    expectRejected([](auto& b) { b.resize(20); }, "truncated");
    expectRejected([](auto& b) { b.resize(3); }, "truncated");
    expectRejected([](auto& b) { b.clear(); }, "truncated");
}

TEST(IblCache, TrailingBytesAreRejected) {
    expectRejected([](auto& b) { b.push_back(0); }, "trailing bytes");
}

TEST(IblCache, FlippedPayloadByteIsRejected) {
    expectRejected([](auto& b) { b[b.size() / 2] ^= 0x10; }, "checksum mismatch");
    expectRejected([](auto& b) { b[b.size() - 9] ^= 0x01; },
                   "checksum mismatch");                                     // last payload byte
    expectRejected([](auto& b) { b.back() ^= 0x80; }, "checksum mismatch");  // the checksum itself
    // A byte of the SH in the header (magic 6 + version 2 + length 4 + key + shape 20).
    expectRejected([](auto& b) { b[12 + kKey.size() + 20 + 5] ^= 0x04; }, "checksum mismatch");
    // The stored key itself: reported as corrupt, not as another key.
    expectRejected([](auto& b) { b[12 + 3] ^= 0x01; }, "checksum mismatch");
}

TEST(IblCache, WrongMagicIsRejected) {
    expectRejected([](auto& b) { b[0] = 'X'; }, "bad magic");
}

TEST(IblCache, WrongVersionIsRejected) {
    expectRejected(
        [](auto& b) {
            b[6] = 1;  // the u16 file format version after the 6-byte magic
        },
        "file format version 1, expected 2");
}

TEST(IblCache, ImplausibleSizesAreRejected) {
    // The radiance size (first int32 after the key) made huge. (The version and size checks come
    // before the checksum, and the expected reasons show that they, not the checksum, fired.)
    expectRejected(
        [](auto& b) {
            const std::size_t at = 12 + kKey.size();
            const std::int32_t huge = 1 << 20;
            std::memcpy(b.data() + at, &huge, 4);
        },
        "implausible cube sizes");
}

TEST(IblCache, ImplausibleTableSizeIsRejected) {
    expectRejected(
        [](auto& b) {
            const std::size_t at = 12 + kKey.size() + 16;  // the fifth int32 of the shape
            const std::int32_t huge = 1 << 20;
            std::memcpy(b.data() + at, &huge, 4);
        },
        "implausible BRDF table size");
}

TEST(IblCache, EntryWithoutTableRoundTrips) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    const IblData data = sampleData(8, 4, 3, 0);
    cache.store(kKey, data);
    const std::optional<IblData> loaded = cache.load(kKey);
    ASSERT_TRUE(loaded.has_value());
    expectSameData(data, *loaded);
}

TEST(IblCache, EntryStoredUnderAnotherKeyIsRejected) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    cache.store(kKey, sampleData(8));
    cache.store(kOtherKey, sampleData(16));
    fs::copy_file(cache.entryPath(kOtherKey), cache.entryPath(kKey),
                  fs::copy_options::overwrite_existing);  // a rename or a hash collision
    ::testing::internal::CaptureStderr();
    EXPECT_FALSE(cache.load(kKey).has_value());
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find(cache.entryPath(kKey).string()), std::string::npos) << err;
    EXPECT_NE(err.find("stored under another key (" + kOtherKey + ")"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(cache.entryPath(kKey)));
    EXPECT_TRUE(cache.load(kOtherKey).has_value()) << "the original entry is untouched";
}

TEST(IblCache, StoreIntoAnUnwritableFolderOnlyWarns) {
    test::TempFolder tmp;
    writeBytes(tmp.path / "plain-file", {1, 2, 3});
    const IblCache underFile(tmp.path / "plain-file" / "cache");  // cannot be created, even as root
    ::testing::internal::CaptureStderr();
    EXPECT_NO_THROW(underFile.store(kKey, sampleData(4)));
    std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("warning: "), std::string::npos) << err;
    EXPECT_NE(err.find("cannot write IBL cache entry"), std::string::npos) << err;
    EXPECT_FALSE(underFile.load(kKey).has_value());

    // The final rename fails: a folder sits where the entry would go.
    const IblCache blocked(tmp.path / "blocked");
    fs::create_directories(blocked.entryPath(kKey));
    ::testing::internal::CaptureStderr();
    EXPECT_NO_THROW(blocked.store(kKey, sampleData(4)));
    err = ::testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("cannot write IBL cache entry"), std::string::npos) << err;
    EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path / "blocked"), {}), 1)
        << "the temporary file is removed";
}

// Loads kKey from `cache` and returns stderr; `loaded` says whether it was a hit.
std::string loadCapturingStderr(const IblCache& cache, bool& loaded) {
    ::testing::internal::CaptureStderr();
    loaded = cache.load(kKey).has_value();
    return ::testing::internal::GetCapturedStderr();
}

// A cache others can write could hold a forged entry with a valid checksum (the red
// render that reported "cache hit"): such a folder is not used at all, however valid its entries.
TEST(IblCache, AFolderWritableByOthersIsNotUsed) {
    test::TempFolder tmp;
    const fs::path dir = tmp.path / "shared";
    IblCache(dir).store(kKey, sampleData(4));
    fs::permissions(dir, fs::perms::all);  // 0777, as a shared temporary folder would be
    const IblCache cache(dir);
    bool loaded = true;
    const std::string err = loadCapturingStderr(cache, loaded);
    EXPECT_FALSE(loaded) << "a valid entry in a world-writable folder was used";
    EXPECT_NE(err.find("warning: " + dir.string() + ": IBL cache folder not used: writable by other users"),
              std::string::npos)
        << err;
    fs::remove(cache.entryPath(kKey));
    ::testing::internal::CaptureStderr();
    cache.store(kKey, sampleData(4));
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "warned once per cache";
    EXPECT_FALSE(fs::exists(cache.entryPath(kKey))) << "nothing is stored there either";

    fs::permissions(dir, fs::perms::owner_all);
    const IblCache privateAgain(dir);
    privateAgain.store(kKey, sampleData(4));
    EXPECT_TRUE(privateAgain.load(kKey).has_value());
}

TEST(IblCache, AFolderOfAnotherUserIsNotUsed) {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a folder to another user";
    test::TempFolder tmp;
    const fs::path dir = tmp.path / "theirs";
    IblCache(dir).store(kKey, sampleData(4));
    ASSERT_EQ(::chown(dir.c_str(), 65534, 65534), 0);
    bool loaded = true;
    const std::string err = loadCapturingStderr(IblCache(dir), loaded);
    EXPECT_FALSE(loaded);
    EXPECT_NE(err.find("owned by user 65534, not by this user"), std::string::npos) << err;
}

// Entries must be this user's regular files: a link (to a valid entry elsewhere) or an entry
// others may write is removed and recomputed.
TEST(IblCache, AnEntryThatIsALinkOrWritableByOthersIsRejected) {
    test::TempFolder tmp;
    const IblCache elsewhere(tmp.path / "elsewhere");
    elsewhere.store(kKey, sampleData(4));
    const IblCache cache(tmp.path / "cache");
    cache.store(kOtherKey, sampleData(4));  // creates the folder
    fs::create_symlink(elsewhere.entryPath(kKey), cache.entryPath(kKey));
    bool loaded = true;
    std::string err = loadCapturingStderr(cache, loaded);
    EXPECT_FALSE(loaded);
    EXPECT_NE(err.find(cache.entryPath(kKey).string() + ": IBL cache entry not used: a symbolic link"),
              std::string::npos)
        << err;
    EXPECT_FALSE(fs::exists(fs::symlink_status(cache.entryPath(kKey)))) << "the link is removed";
    EXPECT_TRUE(fs::exists(elsewhere.entryPath(kKey))) << "its target is untouched";

    cache.store(kKey, sampleData(4));
    fs::permissions(cache.entryPath(kKey), fs::perms::others_write, fs::perm_options::add);
    err = loadCapturingStderr(cache, loaded);
    EXPECT_FALSE(loaded);
    EXPECT_NE(err.find("IBL cache entry not used: writable by other users"), std::string::npos) << err;
}

// The folder and the entries are the owner's only, also under a umask of 002 (which would make
// entries group-writable, and every later load would refuse them).
TEST(IblCache, StoreCreatesTheFolderAndEntriesForItsOwnerOnly) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path / "new");
    const mode_t old = ::umask(002);
    cache.store(kKey, sampleData(4));
    ::umask(old);
    EXPECT_EQ(fs::status(tmp.path / "new").permissions() & fs::perms::all, fs::perms::owner_all);
    EXPECT_EQ(fs::status(cache.entryPath(kKey)).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
    EXPECT_TRUE(cache.load(kKey).has_value());
}

TEST(IblCache, InconsistentDataIsABug) {
    test::TempFolder tmp;
    const IblCache cache(tmp.path);
    IblData data = sampleData(8);
    data.radiance.levels.pop_back();  // mipCount no longer matches
    EXPECT_THROW(cache.store(kKey, data), std::logic_error);
    EXPECT_THROW(cache.load("../escape"), std::logic_error) << "keys are plain file names";
}

// ---- keys ----

EnvironmentDesc panoramaEnv(const fs::path& file) {
    EnvironmentDesc env;
    env.kind = EnvironmentKind::Panorama;
    env.file = file;
    return env;
}

IblParams baseParams() {
    return IblParams{.faceSize = 256,
                     .prefilterSize = 128,
                     .prefilterSamples = 1024,
                     .prefilterLevels = 6,
                     .formatVersion = 1,
                     .algorithm = "ggx-fis-v1"};
}

TEST(IblCacheKey, IsStableLowercaseHex) {
    EnvironmentDesc env;  // studio
    const std::string key = iblCacheKey(env, baseParams());
    EXPECT_EQ(key.size(), 40u);
    EXPECT_TRUE(std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    })) << key;
    EXPECT_EQ(iblCacheKey(env, baseParams()), key);
    EXPECT_EQ(environmentContentHash(env).size(), 40u);
}

TEST(IblCacheKey, EveryParameterChangesTheKey) {
    const EnvironmentDesc env;
    const IblParams base = baseParams();
    const std::string baseKey = iblCacheKey(env, base);
    const std::vector<std::pair<const char*, std::function<void(IblParams&)>>> changes = {
        {"faceSize", [](IblParams& p) { p.faceSize = 512; }},
        {"prefilterSize", [](IblParams& p) { p.prefilterSize = 64; }},
        {"prefilterSamples", [](IblParams& p) { p.prefilterSamples = 1025; }},
        {"prefilterLevels", [](IblParams& p) { p.prefilterLevels = 5; }},
        {"formatVersion", [](IblParams& p) { p.formatVersion = 2; }},
        {"algorithm", [](IblParams& p) { p.algorithm = "ggx-fis-v2"; }},
        {"algorithm empty", [](IblParams& p) { p.algorithm.clear(); }},
    };
    std::vector<std::string> keys = {baseKey};
    for (const auto& [name, change] : changes) {
        IblParams p = base;
        change(p);
        keys.push_back(iblCacheKey(env, p));
        EXPECT_NE(keys.back(), baseKey) << name;
    }
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(std::unique(keys.begin(), keys.end()), keys.end()) << "all keys differ";

    // Swapping values between fields is not the same key either.
    IblParams a = base, b = base;
    a.faceSize = 128, a.prefilterSize = 256;
    b.faceSize = 256, b.prefilterSize = 128;
    EXPECT_NE(iblCacheKey(env, a), iblCacheKey(env, b));
}

TEST(IblCacheKey, RotationAndIntensityDoNotChangeTheKey) {
    EnvironmentDesc env;
    const std::string key = iblCacheKey(env, baseParams());
    env.rotationDeg = 90.0f;
    env.intensity = 3.0f;
    EXPECT_EQ(iblCacheKey(env, baseParams()), key);
}

TEST(IblCacheKey, ProceduralKindAndColourChangeTheKey) {
    EnvironmentDesc studio, sky, white, grey;
    sky.kind = EnvironmentKind::Sky;
    white.kind = grey.kind = EnvironmentKind::Uniform;
    grey.color = glm::vec3(0.5f);
    const std::vector<std::string> keys = {
        iblCacheKey(studio, baseParams()), iblCacheKey(sky, baseParams()),
        iblCacheKey(white, baseParams()), iblCacheKey(grey, baseParams())};
    for (std::size_t i = 0; i < keys.size(); ++i)
        for (std::size_t j = i + 1; j < keys.size(); ++j) EXPECT_NE(keys[i], keys[j]) << i << j;
    EnvironmentDesc grey2 = grey;
    grey2.file = "ignored.hdr";  // fields of other kinds are not part of the content
    EXPECT_EQ(iblCacheKey(grey2, baseParams()), keys[3]);
}

TEST(IblCacheKey, PanoramaKeyFollowsTheFileBytesNotItsName) {
    test::TempFolder tmp;
    std::vector<unsigned char> bytes(3'000'000);  // > one read chunk
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i * 31);
    writeBytes(tmp.path / "a.hdr", bytes);
    const std::string key = iblCacheKey(panoramaEnv(tmp.path / "a.hdr"), baseParams());

    fs::copy_file(tmp.path / "a.hdr", tmp.path / "renamed.hdr");
    EXPECT_EQ(iblCacheKey(panoramaEnv(tmp.path / "renamed.hdr"), baseParams()), key);

    bytes[2'500'000] ^= 1;  // in the second chunk
    writeBytes(tmp.path / "a.hdr", bytes);
    EXPECT_NE(iblCacheKey(panoramaEnv(tmp.path / "a.hdr"), baseParams()), key);

    bytes[2'500'000] ^= 1;
    bytes.push_back(0);  // appended byte
    writeBytes(tmp.path / "a.hdr", bytes);
    EXPECT_NE(iblCacheKey(panoramaEnv(tmp.path / "a.hdr"), baseParams()), key);

    bytes.pop_back();
    writeBytes(tmp.path / "a.hdr", bytes);
    EXPECT_EQ(iblCacheKey(panoramaEnv(tmp.path / "a.hdr"), baseParams()), key);
}

TEST(IblCacheKey, CubeFacesHashEveryFaceInOrder) {
    test::TempFolder tmp;
    EnvironmentDesc env;
    env.kind = EnvironmentKind::CubeFaces;
    for (int f = 0; f < 6; ++f) {
        env.faces.push_back(tmp.path / ("face" + std::to_string(f) + ".png"));
        writeBytes(env.faces.back(),
                   std::vector<unsigned char>(100 + f, static_cast<unsigned char>(f)));
    }
    const std::string key = iblCacheKey(env, baseParams());

    EnvironmentDesc swapped = env;
    std::swap(swapped.faces[2], swapped.faces[3]);
    EXPECT_NE(iblCacheKey(swapped, baseParams()), key);

    writeBytes(env.faces[5], std::vector<unsigned char>(105, 9));
    EXPECT_NE(iblCacheKey(env, baseParams()), key) << "the last face counts too";

    // The same bytes as a panorama are another environment.
    EXPECT_NE(environmentContentHash(panoramaEnv(env.faces[0])), environmentContentHash(env));
}

TEST(IblCacheKey, UnreadableFileIsAnInputErrorNamingIt) {
    test::TempFolder tmp;
    const fs::path missing = tmp.path / "missing.hdr";
    try {
        iblCacheKey(panoramaEnv(missing), baseParams());
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(environmentContentHash(panoramaEnv(tmp.path)), InputError) << "a folder";
    EnvironmentDesc five;
    five.kind = EnvironmentKind::CubeFaces;
    five.faces.assign(5, tmp.path / "x.png");
    EXPECT_THROW(environmentContentHash(five), InputError);
}

// ---- default location ----

// Sets (or unsets, for nullptr) an environment variable for the scope, then restores it.
struct ScopedEnv {
    std::string name;
    std::optional<std::string> old;
    ScopedEnv(const char* n, const char* value) : name(n) {
        if (const char* v = std::getenv(n)) old = v;
        if (value)
            ::setenv(n, value, 1);
        else
            ::unsetenv(n);
    }
    ~ScopedEnv() {
        if (old)
            ::setenv(name.c_str(), old->c_str(), 1);
        else
            ::unsetenv(name.c_str());
    }
};

TEST(IblCacheDir, HonoursXdgCacheHomeThenHome) {
    {
        ScopedEnv xdg("XDG_CACHE_HOME", "/var/tmp/xdg-test");
        ScopedEnv home("HOME", "/home/someone");
        EXPECT_EQ(defaultCacheDir(), fs::path("/var/tmp/xdg-test/pbrender"));
    }
    {
        ScopedEnv xdg("XDG_CACHE_HOME", "relative/dir");  // the XDG spec says: ignore it
        ScopedEnv home("HOME", "/home/someone");
        EXPECT_EQ(defaultCacheDir(), fs::path("/home/someone/.cache/pbrender"));
    }
    {
        ScopedEnv xdg("XDG_CACHE_HOME", "");
        ScopedEnv home("HOME", "/home/someone");
        EXPECT_EQ(defaultCacheDir(), fs::path("/home/someone/.cache/pbrender"));
    }
    {
        ScopedEnv xdg("XDG_CACHE_HOME", nullptr);
        ScopedEnv home("HOME", nullptr);
        const fs::path dir = defaultCacheDir();
        EXPECT_TRUE(dir.is_absolute()) << dir;
        EXPECT_EQ(dir.filename().string().rfind("pbrender-cache-", 0), 0u) << dir;
    }
}

}  // namespace
}  // namespace pbr
