// `pbrender compare` driven through CLI11 on a local App: exit codes and input errors.
#include "cli/command.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "compare/diff_map.h"
#include "compare_test_util.h"
#include "core/error.h"

namespace pbr::compare {
namespace {

using testutil::flat;
using testutil::pattern;
using testutil::ScratchDir;

// Parses `args` (after "pbrender") and runs the compare command. CLI11 parse errors propagate.
int runCommand(std::vector<std::string> args) {
    CLI::App app("pbrender");
    const cli::Command cmd = cli::registerCompareCommand(app);
    args.insert(args.begin(), "pbrender");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    app.parse(int(argv.size()), argv.data());
    EXPECT_TRUE(cmd.app->parsed());
    return cmd.run();
}

class CompareCommand : public ::testing::Test {
  protected:
    void SetUp() override {
        ref_ = (dir_ / "ref.png").string();
        same_ = (dir_ / "same.png").string();
        spot_ = (dir_ / "spot.png").string();
        Image img = pattern(32, 32);
        writeDisplayPng(ref_, img);
        writeDisplayPng(same_, img);
        img.at(7, 9)[1] = 1.0f;
        writeDisplayPng(spot_, img);
    }
    ScratchDir dir_;
    std::string ref_, same_, spot_;
};

TEST_F(CompareCommand, ExitCodesForPassAndFail) {
    EXPECT_EQ(runCommand({"compare", ref_, same_}), kExitOk);
    EXPECT_EQ(runCommand({"compare", ref_, spot_}), kExitFailed);
    EXPECT_EQ(runCommand({"compare", ref_, spot_, "--threshold", "0", "--fail-fraction", "0.001"}),
              kExitOk);
    EXPECT_EQ(runCommand({"compare", ref_, spot_, "--flip-p95", "0.05"}), kExitOk);
    EXPECT_EQ(runCommand({"compare", ref_, spot_, "--threshold", "0", "--flip-p95", "0.05"}),
              kExitFailed);
    EXPECT_EQ(
        runCommand({"compare", ref_, spot_, "--threshold", "0", "--flip-p95", "0.05", "--any-of"}),
        kExitOk);
}

TEST_F(CompareCommand, WritesRequestedOutputs) {
    const std::string tol = (dir_ / "tol.json").string();
    std::ofstream(tol) << R"({"threshold": 0.0, "fail_fraction": 0.0})";
    EXPECT_EQ(
        runCommand({"compare", ref_, spot_, "--tolerance", tol, "--diff", (dir_ / "d.png").string(),
                    "--report", (dir_ / "r.html").string(), "--junit", (dir_ / "j.xml").string()}),
        kExitFailed);
    EXPECT_TRUE(std::filesystem::exists(dir_ / "d.png"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "r.html"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "j.xml"));
    // The flag overrides the file's fail fraction.
    EXPECT_EQ(runCommand({"compare", ref_, spot_, "--tolerance", tol, "--fail-fraction", "0.01"}),
              kExitOk);
}

// What runCommand printed on stderr.
struct CaptureStderr {
    std::ostringstream text;
    std::streambuf* old = std::cerr.rdbuf(text.rdbuf());
    ~CaptureStderr() { std::cerr.rdbuf(old); }
};

TEST_F(CompareCommand, ImagesThatCannotBeComparedExitTwoWithTheReason) {
    const std::string small = (dir_ / "small.png").string();
    writeDisplayPng(small, flat(16, 32, 0.5f, 0.5f, 0.5f));
    {
        CaptureStderr err;
        EXPECT_EQ(runCommand({"compare", ref_, small}), kExitBadInput);
        EXPECT_NE(err.text.str().find("16x32"), std::string::npos) << err.text.str();
        EXPECT_NE(err.text.str().find("32x32"), std::string::npos) << err.text.str();
    }
    const std::string missing = (dir_ / "missing.png").string();
    CaptureStderr err;
    EXPECT_EQ(runCommand({"compare", ref_, missing}), kExitBadInput);
    EXPECT_NE(err.text.str().find(missing), std::string::npos) << err.text.str();
}

TEST_F(CompareCommand, BadArgumentsAreThrown) {
    EXPECT_THROW(runCommand({"compare", ref_, same_, "--fail-fraction", "2"}), InputError);
    std::ofstream(dir_ / "plain") << "a file";
    EXPECT_THROW(
        runCommand({"compare", ref_, same_, "--report", (dir_ / "plain" / "r.html").string()}),
        InputError);
    EXPECT_THROW(runCommand({"compare", ref_, same_, "--mask", "m.png", "--mask-alpha"}),
                 CLI::ParseError);
    EXPECT_THROW(runCommand({"compare", ref_, same_, "--diff-scale", "0"}), InputError);
}

}  // namespace
}  // namespace pbr::compare
