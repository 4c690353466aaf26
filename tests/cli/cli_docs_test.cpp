// README.md, docs/compare.md and --help describe the same command line: every subcommand in
// --help is in the README, every flag the README's examples use exists in that subcommand's
// --help, every compare flag is documented, and the exit codes agree.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "cli/run_pbrender.h"

namespace {

std::set<std::string> flagsIn(const std::string& text) {
    std::set<std::string> flags;
    const std::regex flag("(^|[\\s\\[(`,])(--[a-z][a-z0-9-]*)");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), flag);
         it != std::sregex_iterator(); ++it)
        flags.insert((*it)[2].str());
    return flags;
}

std::vector<std::string> subcommandsInHelp() {
    const std::string help = runPbrender("--help").out;
    std::vector<std::string> subs;
    std::istringstream in(help.substr(help.find("Subcommands:")));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line) && !line.empty())
        subs.push_back(line.substr(2, line.find(' ', 2) - 2));
    return subs;
}

const std::string kReadme = readFile(PBR_SOURCE_DIR "/README.md");

TEST(CliDocs, ReadmeNamesEverySubcommand) {
    const std::vector<std::string> subs = subcommandsInHelp();
    ASSERT_GE(subs.size(), 6u);
    for (const std::string& sub : subs) EXPECT_TRUE(contains(kReadme, "pbrender " + sub)) << sub;
}

TEST(CliDocs, EveryFlagOfTheReadmeExamplesIsInThatSubcommandsHelp) {
    const std::string global = runPbrender("--help").out;
    std::istringstream in(kReadme);
    int checked = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("pbrender ", 0) != 0) continue;
        const std::string sub = line.substr(9, line.find(' ', 9) - 9);
        const RunResult help = runPbrender(sub + " --help");
        ASSERT_EQ(help.exitCode, 0) << "README example uses 'pbrender " << sub << "'";
        for (const std::string& flag : flagsIn(line.substr(0, line.find('#')))) {
            EXPECT_TRUE(contains(help.out, flag) || contains(global, flag)) << line << ": " << flag;
            ++checked;
        }
    }
    EXPECT_GE(checked, 8);
}

TEST(CliDocs, EveryFlagTheReadmeMentionsExists) {
    std::string allHelp = runPbrender("--help").out;
    for (const std::string& sub : subcommandsInHelp()) allHelp += runPbrender(sub + " --help").out;
    allHelp += runPbrender("cache trim --help").out;
    const std::set<std::string> flags = flagsIn(kReadme);
    EXPECT_GE(flags.size(), 25u);
    for (const std::string& flag : flags) {
        if (flag == "--install" || flag == "--prefix" || flag == "--info")
            continue;  // cmake's, oiiotool's
        EXPECT_TRUE(contains(allHelp, flag)) << flag;
    }
}

TEST(CliDocs, EveryCompareFlagIsDocumentedAndEveryDocumentedFlagExists) {
    const std::string doc = readFile(PBR_SOURCE_DIR "/docs/compare.md");
    const std::string help = runPbrender("compare --help").out;
    const std::string usage = doc.substr(0, doc.find("The design follows"));
    for (const std::string& flag : flagsIn(help)) {
        if (flag == "--help") continue;
        EXPECT_TRUE(contains(usage, flag)) << flag << " missing from docs/compare.md's synopsis";
    }
    for (const std::string& flag : flagsIn(usage))
        EXPECT_TRUE(contains(help, flag)) << flag << " is not a compare flag";
}

TEST(CliDocs, ExitCodesAgree) {
    const std::string help = runPbrender("--help").out;
    for (const char* code :
         {"0 success", "1 a render or comparison failed", "2 bad usage or bad input"}) {
        EXPECT_TRUE(contains(help, code)) << code;
        EXPECT_TRUE(contains(kReadme, code)) << code;
    }
    EXPECT_TRUE(contains(help, "3 compare passed but over a --warn-* threshold"));
    EXPECT_TRUE(contains(kReadme, "3 a\n  comparison passed but is over a `--warn-*` threshold"));
    EXPECT_TRUE(
        contains(runPbrender("compare --help").out, "3 all passed but one is over a --warn-*"));
}

TEST(CliDocs, ReadmeInstallCommandsExist) {
    EXPECT_TRUE(contains(kReadme, "cmake --install build"));
    EXPECT_TRUE(std::filesystem::exists(PBR_SOURCE_DIR "/tools/build-deb.sh"));
    EXPECT_TRUE(std::filesystem::exists(PBR_SOURCE_DIR "/docs/ci/render-and-compare.sh"));
}

}  // namespace
