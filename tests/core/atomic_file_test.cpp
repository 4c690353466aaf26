#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "core/error.h"

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("pbr_core_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicFile, WritesThroughTemporaryAndRenames) {
    const fs::path dir = freshDir("ok");
    const fs::path target = dir / "a.txt";
    fs::path seenTemp;
    pbr::writeAtomically(target, [&](const fs::path& temp) {
        seenTemp = temp;
        EXPECT_EQ(temp.parent_path(), target.parent_path());  // same folder: rename is atomic
        EXPECT_EQ(temp.extension(), ".txt");                  // writers pick formats by extension
        std::ofstream(temp) << "hello";
    });
    EXPECT_EQ(slurp(target), "hello");
    EXPECT_FALSE(fs::exists(seenTemp));
}

TEST(AtomicFile, FailedWriteLeavesNothingAndKeepsOldContent) {
    const fs::path dir = freshDir("fail");
    const fs::path target = dir / "a.txt";
    std::ofstream(target) << "old";
    EXPECT_THROW(pbr::writeAtomically(target,
                                      [&](const fs::path& temp) {
                                          std::ofstream(temp) << "partial";
                                          throw std::runtime_error("disk full");
                                      }),
                 std::runtime_error);
    EXPECT_EQ(slurp(target), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, CheckWritableAcceptsMissingFoldersAndRejectsFilesAndFolders) {
    const fs::path dir = freshDir("check");
    EXPECT_NO_THROW(pbr::checkWritable(dir / "x.png"));
    EXPECT_NO_THROW(pbr::checkWritable(dir / "missing" / "deeper" / "x.png"));
    EXPECT_FALSE(fs::exists(dir / "missing")) << "checking creates nothing";
    std::ofstream(dir / "plain.txt") << "x";
    for (const fs::path& bad : {dir / "plain.txt" / "x.png", dir / "plain.txt" / "sub" / "x.png"}) {
        try {
            pbr::checkWritable(bad);
            FAIL() << "expected InputError for " << bad;
        } catch (const pbr::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("'" + (dir / "plain.txt").string() +
                                                 "' is a file, not a folder"),
                      std::string::npos)
                << e.what();
        }
    }
    EXPECT_THROW(pbr::checkWritable(dir), pbr::InputError);
}

TEST(AtomicFile, CheckWritableRejectsAReadOnlyAncestor) {
    if (::geteuid() == 0) GTEST_SKIP() << "root may write into read-only folders";
    const fs::path dir = freshDir("readonly");
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(pbr::checkWritable(dir / "a" / "x.png"), pbr::InputError);
    fs::permissions(dir, fs::perms::owner_all);
}

// issue 13: a read-only output was silently replaced, a symlinked one became a regular file.
TEST(AtomicFile, AReadOnlyOutputFileIsRefusedAndKept) {
    const fs::path dir = freshDir("readonly_file");
    const fs::path target = dir / "keep.png";
    std::ofstream(target) << "precious";
    fs::permissions(target, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    try {
        pbr::checkWritable(target);
        FAIL() << "expected InputError";
    } catch (const pbr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos) << e.what();
    }
    EXPECT_EQ(slurp(target), "precious");
    fs::permissions(target, fs::perms::owner_all);
    fs::remove_all(dir);
}

TEST(AtomicFile, ASymlinkedOutputIsWrittenThroughAndStaysALink) {
    const fs::path dir = freshDir("symlink");
    const fs::path real = dir / "real.txt", link = dir / "link.txt";
    std::ofstream(real) << "old";
    fs::create_symlink(real, link);
    pbr::writeAtomically(link, [](const fs::path& temp) { std::ofstream(temp) << "new"; });
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(slurp(real), "new");
    EXPECT_EQ(slurp(link), "new");
    fs::remove_all(dir);
}

TEST(AtomicFile, WriteCreatesMissingFolders) {
    const fs::path dir = freshDir("mkdir");
    const fs::path target = dir / "a" / "b" / "c.txt";
    pbr::writeAtomically(target, [](const fs::path& temp) { std::ofstream(temp) << "new"; });
    EXPECT_EQ(slurp(target), "new");
}

}  // namespace

// A name near the 255-byte limit still gets a temporary name within it (it used to fail after the
// render with "File name too long" naming the temporary file); a name over it is refused up front.
TEST(AtomicFile, NamesNearTheFileNameLimitAreWrittenAndLongerOnesRefused) {
    const fs::path dir = freshDir("long");
    const fs::path longest = dir / (std::string(251, 'a') + ".png");  // 255 bytes
    pbr::checkWritable(longest);
    pbr::writeAtomically(longest, [&](const fs::path& temp) {
        EXPECT_LE(temp.filename().string().size(), 255u);
        std::ofstream(temp) << "x";
    });
    EXPECT_EQ(slurp(longest), "x");
    const fs::path tooLong = dir / (std::string(252, 'a') + ".png");
    try {
        pbr::checkWritable(tooLong);
        FAIL() << "a 256-byte name was accepted";
    } catch (const pbr::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("256 bytes long"), std::string::npos) << e.what();
    }
}

// Errors from the writer name the output the user asked for, not the hidden temporary file.
TEST(AtomicFile, WriteErrorsNameTheTargetNotTheTemporary) {
    const fs::path target = freshDir("msg") / "out.exr";
    try {
        pbr::writeAtomically(target, [](const fs::path& temp) {
            throw pbr::RenderError("cannot write \"" + temp.filename().string() + "\": File too large");
        });
        FAIL() << "no error";
    } catch (const pbr::RenderError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write \"out.exr\": File too large");
    }
}
