// Command-line parsing and exit codes, through the real executable.
#include <gtest/gtest.h>

#include "cli/run_pbrender.h"

namespace {

TEST(CliUsage, HelpListsSubcommandsExamplesAndExitCodes) {
    const RunResult r = runPbrender("--help");
    EXPECT_EQ(r.exitCode, 0);
    for (const char* word : {"render", "info", "compare", "validate", "Examples:", "Exit codes"})
        EXPECT_TRUE(contains(r.out, word)) << word << "\n" << r.out;
}

TEST(CliUsage, RenderHelpDocumentsOutputs) {
    const RunResult r = runPbrender("render --help");
    EXPECT_EQ(r.exitCode, 0);
    for (const char* word : {"--output", ".exr", ".png", "--tonemap", "--validate", "--device", "--set"})
        EXPECT_TRUE(contains(r.out, word)) << word;
}

TEST(CliUsage, VersionPrintsVersion) {
    const RunResult r = runPbrender("--version");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "pbrender 0.")) << r.out;
}

TEST(CliUsage, BadUsageExitsTwoWithMessageOnStderr) {
    for (const char* args : {"frobnicate", "render --no-such-flag", "render --width abc",
                             "render /nonexistent/scene.json -o a.png"}) {
        const RunResult r = runPbrender(args);
        EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
        EXPECT_FALSE(r.err.empty()) << args;
        EXPECT_TRUE(r.out.empty()) << args << ": stdout must stay clean\n" << r.out;
    }
}

TEST(CliUsage, BarePbrenderPrintsTheOverview) {
    const RunResult r = runPbrender("");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "Usage: pbrender")) << r.out;
    EXPECT_TRUE(contains(r.out, "Exit codes")) << r.out;
}

TEST(CliUsage, ErrorsPointAtTheSubcommandsHelp) {
    const std::pair<const char*, const char*> cases[] = {
        {"render --width abc", "Run 'pbrender render --help'"},
        {"compare only-one.png", "Run 'pbrender compare --help'"},
        {"info --bogus", "Run 'pbrender info --help'"},
        {"render -q --no-such-flag", "Run 'pbrender render --help'"},
    };
    for (const auto& [args, hint] : cases) {
        const RunResult r = runPbrender(args);
        EXPECT_EQ(r.exitCode, 2) << args;
        EXPECT_TRUE(contains(r.err, hint)) << args << "\n" << r.err;
    }
}

TEST(CliUsage, UnknownSubcommandSuggestsTheNearestOne) {
    const RunResult r = runPbrender("rendr scene.json");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "unknown subcommand 'rendr' (did you mean 'render'?)")) << r.err;
    const RunResult far = runPbrender("frobnicate");
    EXPECT_TRUE(contains(far.err, "allowed: 'render', 'info', 'compare', 'validate'")) << far.err;
}

TEST(CliUsage, UnknownOutputExtensionIsRejectedBeforeRendering) {
    const auto dir = freshTempDir("ext");
    const RunResult r = runPbrender("render -o '" + (dir / "a.png").string() + "' -o '" + (dir / "a.tiff").string() + "'");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "a.tiff")) << r.err;
    EXPECT_TRUE(contains(r.err, "unknown output extension")) << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << "nothing may be written when an output is bad";
}

TEST(CliUsage, NoOutputIsAnError) {
    const RunResult r = runPbrender("render");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "-o")) << r.err;
}

}  // namespace
