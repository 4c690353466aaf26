// Output handling through the executable: folders created, parents that are files, every output
// checked before rendering (also frame patterns and every scene of a call), provenance in the
// metadata (also per frame), warnings for flags that change nothing.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "cli/run_pbrender.h"
#include "image/image_io.h"

namespace fs = std::filesystem;

namespace {

const std::string kSmall = "render --width 16 --height 16 --msaa 1 ";

std::string metadata(const fs::path& image, const std::string& key) {
    auto in = OIIO::ImageInput::open(image.string());
    return in ? in->spec().get_string_attribute(key) : "";
}

// 3 frames of a camera turntable with a dimming light; `output` is the scene's own, if given.
std::string animatedScene(const fs::path& output = {}) {
    return R"({"version": 1, "models": [{"builtin": "sphere"}],
      "lights": [{"type": "point", "position": [2, 2, 3], "intensity": 2}],
      "render": {"width": 16, "height": 16, "msaa": 1, "ibl": "off"},)" +
           (output.empty() ? "" : R"("output": [")" + output.string() + R"("],)") +
           R"("animation": {"frames": 3, "turntable": {"rotate": "camera", "degrees": 90},
        "tracks": [{"path": "lights[0].intensity", "keys": [[0, 2], [2, 0.5]]}]}})";
}

fs::path writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

TEST(CliOutputPaths, MissingOutputFoldersAreCreated) {
    const auto dir = freshTempDir("mkdirs");
    const fs::path png = dir / "a" / "b" / "c.png", stats = dir / "s" / "stats.json";
    const RunResult r = runPbrender(kSmall + "-o " + shellQuoted(png) + " --stats " + shellQuoted(stats));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_regular_file(png));
    EXPECT_TRUE(fs::is_regular_file(stats));
}

TEST(CliOutputPaths, ParentThatIsAFileIsNamedAndNothingIsWritten) {
    const auto dir = freshTempDir("parentfile");
    std::ofstream(dir / "out") << "a file";
    for (const char* bad : {"out/a.exr", "out/sub/a.exr"}) {
        const RunResult r = runPbrender(kSmall + "-o " + shellQuoted(dir / "good" / "a.png") + " -o " +
                                        shellQuoted(dir / bad));
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_TRUE(contains(r.err, "'" + (dir / "out").string() + "' is a file, not a folder"))
            << r.err;
        EXPECT_FALSE(contains(r.err, "does not exist")) << r.err;
        EXPECT_FALSE(fs::exists(dir / "good")) << "every output is checked before rendering";
    }
    const RunResult stats = runPbrender(kSmall + "-o " + shellQuoted(dir / "a.png") + " --stats " +
                                        shellQuoted(dir / "out" / "s.json"));
    EXPECT_EQ(stats.exitCode, 2);
    EXPECT_FALSE(fs::exists(dir / "a.png"));
}

TEST(CliOutputPaths, ExposureAndTonemapWithOnlyExrOutputsWarn) {
    const auto dir = freshTempDir("exrwarn");
    const RunResult exrOnly =
        runPbrender(kSmall + "--exposure 1.5 --tonemap aces -o " + shellQuoted(dir / "a.exr"));
    ASSERT_EQ(exrOnly.exitCode, 0) << exrOnly.err;
    EXPECT_TRUE(contains(
        exrOnly.err, "warning: --exposure 1.5, --tonemap aces have no effect: every output is EXR"))
        << exrOnly.err;
    const RunResult viaSet =
        runPbrender(kSmall + "--set render.tonemap=none -o " + shellQuoted(dir / "b.exr"));
    EXPECT_TRUE(contains(viaSet.err, "--set 1 'render.tonemap=none' has no effect")) << viaSet.err;
    const RunResult withPng = runPbrender(kSmall + "--exposure 1.5 -o " + shellQuoted(dir / "c.exr") +
                                          " -o " + shellQuoted(dir / "c.png"));
    EXPECT_FALSE(contains(withPng.err, "warning")) << withPng.err;
    const RunResult none = runPbrender(kSmall + "-o " + shellQuoted(dir / "d.exr"));
    EXPECT_FALSE(contains(none.err, "warning")) << none.err;
}

TEST(CliOutputPaths, MetadataReproducesTheImage) {
    const auto dir = freshTempDir("provenance");
    const fs::path first = dir / "first.exr";
    const RunResult r = runPbrender(
        kSmall + "--set environment.type=sky --set 'camera.fov=30' --ibl off --aov normal -o " +
            shellQuoted(first),
        "");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string command = metadata(first, "pbrender:command");
    EXPECT_EQ(command,
              "pbrender render --set environment.type=sky --set camera.fov=30 --width 16 --height "
              "16 --msaa 1 "
              "--ibl off --aov normal");
    EXPECT_EQ(
        metadata(first, "pbrender:sets"),
        R"(["environment.type=sky","camera.fov=30","render.width=16","render.height=16","render.msaa=1","render.ibl=\"off\""])");
    EXPECT_FALSE(metadata(first, "pbrender:commit").empty());
    // Run the recorded command (with a new output): the same pixels.
    const fs::path second = dir / "second.exr";
    const RunResult again =
        runPbrender(command.substr(std::string("pbrender ").size()) + " -o " + shellQuoted(second));
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(pbr::readImage(first).pixels, pbr::readImage(second).pixels);
}

TEST(CliOutputPaths, VersionNamesCommitAndBuildType) {
    const RunResult r = runPbrender("--version");
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.out, "build)")) << r.out;
    EXPECT_TRUE(contains(r.out, std::string(PBR_BUILD_TYPE) + " build")) << r.out;
    // The embedded commit is one of this repository's (the build may predate the latest commit,
    // so it is not compared with HEAD); git itself says whether it exists.
    const size_t at = r.out.find("(commit ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string commit = r.out.substr(at + 8, 12);
    if (commit.rfind("unknown", 0) == 0) return;  // built outside a git checkout
    const std::string cmd = "git -C '" PBR_SOURCE_DIR "' cat-file -t " + commit + " 2>/dev/null";
    std::string type;
    if (FILE* git = ::popen(cmd.c_str(), "r")) {
        char buf[32] = {};
        if (std::fgets(buf, sizeof buf, git)) type = buf;
        ::pclose(git);
    }
    EXPECT_EQ(type, "commit\n") << commit << " is not a commit of " << PBR_SOURCE_DIR;
}

TEST(CliOutputPaths, VerbosePrintsResolvedPathsAndTimings) {
    const auto dir = freshTempDir("verbose");
    const RunResult quiet = runPbrender(kSmall + "-o " + shellQuoted(dir / "a.png"));
    const RunResult verbose = runPbrender("-v " + kSmall + "-o " + shellQuoted(dir / "a.png"));
    ASSERT_EQ(verbose.exitCode, 0) << verbose.err;
    for (const std::string& line :
         {std::string("scene: built-in default scene"), std::string("(asset root)"),
          std::string("model 0: builtin sphere-grid"), std::string("IBL cache: "),
          "output: " + (dir / "a.png").string(), std::string("device: llvmpipe"),
          std::string("  render "), std::string("  total "), std::string("peak memory")}) {
        EXPECT_TRUE(contains(verbose.err, line)) << line << "\n" << verbose.err;
        EXPECT_FALSE(contains(quiet.err, line)) << line;
    }
    EXPECT_TRUE(verbose.out.empty());
    // -v after the subcommand works too.
    EXPECT_TRUE(
        contains(runPbrender(kSmall + "-v -o " + shellQuoted(dir / "b.png")).err, "model 0: builtin"));
}

TEST(CliOutputPaths, FramePatternFoldersAreCreated) {
    const auto dir = freshTempDir("patterndirs");
    const fs::path a = writeFile(dir / "a.json", animatedScene());
    const fs::path b = writeFile(dir / "b.json", animatedScene());
    const RunResult r = runPbrender("render " + shellQuoted(a) + " " + shellQuoted(b) + " -o " +
                                    shellQuoted(dir / "x" / "{scene}" / "y" / "f_####.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* stem : {"a", "b"})
        for (const char* frame : {"0000", "0001", "0002"})
            EXPECT_TRUE(
                fs::is_regular_file(dir / "x" / stem / "y" / ("f_" + std::string(frame) + ".png")))
                << stem << " " << frame;
}

TEST(CliOutputPaths, PatternUnderAFileFailsBeforeAnyFrameOfAnySceneRenders) {
    const auto dir = freshTempDir("patternparentfile");
    writeFile(dir / "out", "a file");
    const fs::path anim = writeFile(dir / "anim.json", animatedScene());
    const fs::path first =
        writeFile(dir / "first.json", animatedScene(dir / "good" / "1_####.png"));
    const fs::path second =
        writeFile(dir / "second.json", animatedScene(dir / "out" / "2_####.png"));
    // Two outputs of one scene; two scenes whose second has the bad output.
    for (const std::string& args : {shellQuoted(anim) + " -o " + shellQuoted(dir / "good" / "f_####.png") +
                                        " -o " + shellQuoted(dir / "out" / "f_####.exr"),
                                    shellQuoted(first) + " " + shellQuoted(second)}) {
        const RunResult r = runPbrender("render " + args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_TRUE(contains(r.err, "'" + (dir / "out").string() + "' is a file, not a folder"))
            << r.err;
        EXPECT_FALSE(fs::exists(dir / "good")) << "nothing is written: " << args;
    }
}

TEST(CliOutputPaths, EachFrameRecordsTheCommandThatReproducesIt) {
    const auto dir = freshTempDir("frameprovenance");
    const fs::path scene = writeFile(dir / "anim.json", animatedScene());
    const RunResult r =
        runPbrender("render " + shellQuoted(scene) + " --set camera.fov=40 --width 12 -o " +
                    shellQuoted(dir / "f_####.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const fs::path frame1 = dir / "f_0001.exr";
    EXPECT_EQ(metadata(frame1, "pbrender:frame"), "1");
    const std::string command = metadata(frame1, "pbrender:command");
    EXPECT_TRUE(contains(command, " --set camera.fov=40 --width 12 --frame 1")) << command;
    EXPECT_EQ(metadata(frame1, "pbrender:sets"), R"(["camera.fov=40","render.width=12"])");
    // The recorded command renders that frame alone: frame 1's pixels, not frame 0's.
    const RunResult again = runPbrender(command.substr(std::string("pbrender ").size()) + " -o " +
                                        shellQuoted(dir / "again.exr"));
    ASSERT_EQ(again.exitCode, 0) << again.err;
    const auto pixels = [&](const char* name) { return pbr::readImage(dir / name).pixels; };
    EXPECT_EQ(pixels("f_0001.exr"), pixels("again.exr"));
    EXPECT_NE(pixels("f_0000.exr"), pixels("again.exr"));
}

}  // namespace
