// Batch rendering through the executable: frame patterns, --frame vs --frames, shards, resume,
// several scenes, video, stats. Tiny images (32², no MSAA, no IBL) keep it fast.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "image/image_io.h"
#include "run_pbrender.h"

namespace {

namespace fs = std::filesystem;

// 6 frames: the camera orbits 180°, the light dims, the sphere's roughness rises.
const char* kScene = R"({"version": 1,
  "models": [{"builtin": "sphere"}],
  "lights": [{"type": "point", "position": [2, 2, 3], "intensity": 2}],
  "environment": {"type": "sky"},
  "render": {"width": 32, "height": 32, "msaa": 1, "ibl": "off"},
  "animation": {"frames": 6, "fps": 12, "turntable": {"rotate": "camera", "degrees": 180},
    "tracks": [{"path": "lights[0].intensity", "keys": [[0, 2], [5, 0.5]]},
               {"path": "models[0].materials.m0_r0.roughness", "interpolation": "smooth", "keys": [[0, 0.1], [5, 0.9]]}]}})";

fs::path writeScene(const fs::path& dir, const std::string& name = "anim.json",
                    const char* text = kScene) {
    std::ofstream(dir / name) << text;
    return dir / name;
}

std::string frameName(const fs::path& dir, const std::string& stem, int frame,
                      const char* ext = ".exr") {
    char buf[32];
    std::snprintf(buf, sizeof buf, "_%04d", frame);
    return (dir / (stem + buf + ext)).string();
}

// Bit-identical pixels (files differ anyway: EXR headers carry a capture date).
bool samePixels(const fs::path& a, const fs::path& b) {
    const pbr::Image x = pbr::readImageRaw(a), y = pbr::readImageRaw(b);
    return x.width == y.width && x.height == y.height && x.channels == y.channels &&
           std::memcmp(x.pixels.data(), y.pixels.data(), x.pixels.size() * sizeof(float)) == 0;
}

TEST(CliBatch, RendersEveryFrameToAPattern) {
    const auto dir = freshTempDir("batch_all");
    const auto scene = writeScene(dir);
    const RunResult r = runPbrender("render " + shellQuoted(scene) + " -o " + shellQuoted(dir / "f_####.exr") + " -o " +
                                    shellQuoted(dir / "f_%04d.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int f = 0; f < 6; ++f) {
        EXPECT_TRUE(fs::exists(frameName(dir, "f", f))) << f;
        EXPECT_TRUE(fs::exists(frameName(dir, "f", f, ".png"))) << f;
    }
    EXPECT_FALSE(fs::exists(frameName(dir, "f", 6)));
    EXPECT_TRUE(contains(r.err, "frame 5 done (6/6)"))
        << "plain progress lines when stderr is not a terminal\n"
        << r.err;
    // Frames differ: the animation really moves.
    EXPECT_FALSE(samePixels(frameName(dir, "f", 0), frameName(dir, "f", 3)));
}

TEST(CliBatch, SeveralFramesNeedAPattern) {
    const auto dir = freshTempDir("batch_nopattern");
    const RunResult r = runPbrender("render " + shellQuoted(writeScene(dir)) + " -o " + shellQuoted(dir / "still.png"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "still.png")) << r.err;
    EXPECT_TRUE(contains(r.err, "####")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "still.png"));
    EXPECT_EQ(
        runPbrender("render " + shellQuoted(writeScene(dir)) + " --frames 2-9 -o " + shellQuoted(dir / "f_##.png"))
            .exitCode,
        2);
    EXPECT_EQ(runPbrender("render " + shellQuoted(writeScene(dir)) + " --frame 1 --frames 0-2 -o " +
                          shellQuoted(dir / "f_##.png"))
                  .exitCode,
              2);
    // One frame of an animation may go to a plain name.
    EXPECT_EQ(runPbrender("render " + shellQuoted(writeScene(dir)) + " --frame 4 -o " + shellQuoted(dir / "still.png"))
                  .exitCode,
              0);
    EXPECT_TRUE(fs::exists(dir / "still.png"));
}

TEST(CliBatch, AFrameAloneIsBitIdenticalToTheSameFrameInARange) {
    const auto dir = freshTempDir("batch_alone");
    const auto scene = writeScene(dir);
    ASSERT_EQ(
        runPbrender("render --float " + shellQuoted(scene) + " --frames 0-5 -o " + shellQuoted(dir / "range_####.exr"))
            .exitCode,
        0);
    for (int f : {4, 1}) {
        ASSERT_EQ(runPbrender("render --float " + shellQuoted(scene) + " --frame " + std::to_string(f) +
                              " -o " + shellQuoted(dir / "alone_####.exr"))
                      .exitCode,
                  0);
        EXPECT_TRUE(samePixels(frameName(dir, "alone", f), frameName(dir, "range", f)))
            << "frame " << f;
    }
    ASSERT_EQ(
        runPbrender("render --float " + shellQuoted(scene) + " --frames 1-5:2 -o " + shellQuoted(dir / "step_####.exr"))
            .exitCode,
        0);
    EXPECT_FALSE(fs::exists(frameName(dir, "step", 2)));
    EXPECT_TRUE(samePixels(frameName(dir, "step", 5), frameName(dir, "range", 5)));
}

TEST(CliBatch, ShardsReassembleExactlyTheSingleProcessFrames) {
    const auto dir = freshTempDir("batch_shards");
    const auto scene = writeScene(dir);
    ASSERT_EQ(runPbrender("render --float " + shellQuoted(scene) + " -o " + shellQuoted(dir / "one_####.exr")).exitCode,
              0);
    for (int i = 1; i <= 4; ++i)  // 6 frames over 4 shards: sizes 1, 2, 1, 2
        ASSERT_EQ(runPbrender("render --float " + shellQuoted(scene) + " --shard " + std::to_string(i) +
                              "/4 -o " + shellQuoted(dir / "sh_####.exr"))
                      .exitCode,
                  0);
    for (int f = 0; f < 6; ++f)
        EXPECT_TRUE(samePixels(frameName(dir, "sh", f), frameName(dir, "one", f))) << f;
    EXPECT_EQ(runPbrender("render --float " + shellQuoted(scene) + " --shard 5/4 -o " + shellQuoted(dir / "x_####.exr"))
                  .exitCode,
              2);
}

TEST(CliBatch, ParallelShardsWithGnuParallel) {
    if (std::system("command -v parallel >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "GNU parallel is not installed (tools/debian-packages.txt)";
    const auto dir = freshTempDir("batch_parallel");
    const auto scene = writeScene(dir);
    ASSERT_EQ(runPbrender("render --float " + shellQuoted(scene) + " -o " + shellQuoted(dir / "one_####.exr")).exitCode,
              0);
    const std::string cmd =
        "cd " + shellQuoted(dir) +
        " && XDG_CACHE_HOME='" PBR_BINARY_DIR
        "/test-cache' parallel --halt now,fail=1 -j3 '" PBRENDER_EXE
        "' -q render --float anim.json --shard {}/3 -o 'par_####.exr' ::: 1 2 3";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir))
        files += e.path().filename().string().rfind("par_", 0) == 0;
    EXPECT_EQ(files, 6u);
    for (int f = 0; f < 6; ++f)
        EXPECT_TRUE(samePixels(frameName(dir, "par", f), frameName(dir, "one", f))) << f;
}

TEST(CliBatch, SkipExistingResumesOnlyMissingFrames) {
    const auto dir = freshTempDir("batch_resume");
    const auto scene = writeScene(dir);
    ASSERT_EQ(runPbrender("render " + shellQuoted(scene) + " -o " + shellQuoted(dir / "r_####.exr")).exitCode, 0);
    fs::copy_file(frameName(dir, "r", 2), dir / "frame2.exr");
    fs::remove(frameName(dir, "r", 2));
    fs::remove(frameName(dir, "r", 5));
    const auto kept = fs::last_write_time(frameName(dir, "r", 3));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const RunResult r =
        runPbrender("render " + shellQuoted(scene) + " --skip-existing -o " + shellQuoted(dir / "r_####.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "4 skipped")) << r.err;
    EXPECT_TRUE(samePixels(frameName(dir, "r", 2), dir / "frame2.exr"));
    EXPECT_TRUE(fs::exists(frameName(dir, "r", 5)));
    EXPECT_EQ(fs::last_write_time(frameName(dir, "r", 3)), kept)
        << "an existing frame was rewritten";
}

TEST(CliBatch, SeveralScenesShareOneCallWithTheirOwnOutputs) {
    const auto dir = freshTempDir("batch_scenes");
    const auto a = writeScene(dir, "a.json");
    const auto b = writeScene(dir, "b.json", R"({"version": 1, "models": [{"builtin": "sphere"}],
        "render": {"width": 32, "height": 32, "msaa": 1, "ibl": "off"}})");
    const RunResult r = runPbrender("render " + shellQuoted(a) + " " + shellQuoted(b) + " -o " +
                                    shellQuoted(dir / "{scene}_####.exr") + " --stats " + shellQuoted(dir / "s.json"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int f = 0; f < 6; ++f) EXPECT_TRUE(fs::exists(frameName(dir, "a", f))) << f;
    EXPECT_TRUE(fs::exists(dir / "b_0000.exr"));
    // The same frame as a call of its own: sharing the device and uploads changes no pixel.
    ASSERT_EQ(runPbrender("render " + shellQuoted(b) + " -o " + shellQuoted(dir / "alone.exr")).exitCode, 0);
    EXPECT_TRUE(samePixels(dir / "alone.exr", dir / "b_0000.exr"));
    const std::string stats = readFile(dir / "s.json");
    EXPECT_TRUE(contains(stats, "\"frames\"")) << stats;
    EXPECT_TRUE(contains(stats, "\"perFrameMedianMs\"")) << stats;
    EXPECT_TRUE(contains(stats, "\"wait\"")) << stats;
    const RunResult clash =
        runPbrender("render " + shellQuoted(a) + " " + shellQuoted(b) + " -o " + shellQuoted(dir / "same_####.exr"));
    EXPECT_EQ(clash.exitCode, 2);
    EXPECT_TRUE(contains(clash.err, "{scene}")) << clash.err;
}

TEST(CliBatch, BadTrackIsBadInputWithItsPointer) {
    const auto dir = freshTempDir("batch_badtrack");
    const auto scene =
        writeScene(dir, "bad.json", R"({"version": 1, "models": [{"builtin": "sphere"}],
        "animation": {"frames": 3, "tracks": [{"path": "camera.fov", "keys": [[0, 40], [2, 400]]}]}})");
    const RunResult r = runPbrender("render " + shellQuoted(scene) + " -o " + shellQuoted(dir / "f_#.png"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "bad.json:/animation/tracks/0/keys/1")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "f_0.png"));
}

TEST(CliBatch, VideoHasEveryFrame) {
    if (std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "ffmpeg is not installed (tools/debian-packages.txt)";
    const auto dir = freshTempDir("batch_video");
    const auto scene = writeScene(dir);
    const RunResult r = runPbrender("render " + shellQuoted(scene) + " -o " + shellQuoted(dir / "v_####.png") +
                                    " --video " + shellQuoted(dir / "v.mp4"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const RunResult probe =
        runPbrender("--version");  // keeps runPbrender's temp naming; ffprobe below
    (void)probe;
    const std::string cmd =
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames,codec_name,pix_fmt,r_frame_rate -of csv=p=0 " +
        shellQuoted(dir / "v.mp4") + " > " + shellQuoted(dir / "probe.txt");
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(readFile(dir / "probe.txt"), "h264,yuv420p,12/1,6\n");
    // Resuming with every frame present still makes the whole video, from the files.
    fs::remove(dir / "v.mp4");
    ASSERT_EQ(runPbrender("render " + shellQuoted(scene) + " --skip-existing -o " + shellQuoted(dir / "v_####.png") +
                          " --video " + shellQuoted(dir / "v.mp4"))
                  .exitCode,
              0);
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(readFile(dir / "probe.txt"), "h264,yuv420p,12/1,6\n");
}

TEST(CliBatch, VideoWithoutFfmpegIsAClearError) {
    const auto dir = freshTempDir("batch_noffmpeg");
    const RunResult r = runPbrender("render " + shellQuoted(writeScene(dir)) + " -o " +
                                        shellQuoted(dir / "v_####.png") + " --video " + shellQuoted(dir / "v.mp4"),
                                    "PATH=/nonexistent PBRENDER_FFMPEG=");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(contains(r.err, "ffmpeg")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "v_0000.png"));
}

}  // namespace

// SIGTERM in the middle of a batch: exit code 143, the frames already written stay whole, and no
// temporary file is left beside them.
TEST(CliBatch, SigtermMidBatchKeepsFinishedFramesAndLeavesNoTemporaryFiles) {
    const auto dir = freshTempDir("batch_sigterm");
    std::string scene = kScene;
    scene.replace(scene.find("\"frames\": 6"), 11, "\"frames\": 5000");
    const auto scenePath = writeScene(dir, "long.json", scene.c_str());
    const std::string exe = pbrenderExe(), err = (dir / "stderr.txt").string();
    const pid_t child = ::fork();
    if (child == 0) {
        std::freopen(err.c_str(), "w", stderr);
        ::execl(exe.c_str(), exe.c_str(), "render", scenePath.c_str(), "-o",
                (dir / "frames" / "f_####.png").c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(frameName(dir / "frames", "f", 2, ".png")) &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(child, SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 143) << readFile(err);
    EXPECT_TRUE(contains(readFile(err), "interrupted by SIGTERM")) << readFile(err);
    int frames = 0;
    for (const auto& entry : fs::directory_iterator(dir / "frames")) {
        const std::string name = entry.path().filename();
        EXPECT_NE(name[0], '.') << "temporary file left: " << name;
        EXPECT_EQ(pbr::readImageRaw(entry.path()).width, 32) << name;  // whole, readable frames
        ++frames;
    }
    EXPECT_GE(frames, 3);
    EXPECT_LT(frames, 5000);
}

// A failure in the middle of a batch (here ffmpeg giving up after a few frames) names the frames
// already written, so a rerun knows what is left.
TEST(CliBatch, AFailedBatchNamesTheFramesItWrote) {
    const auto dir = freshTempDir("batch_failed");
    std::string scene = kScene;
    scene.replace(scene.find("\"frames\": 6"), 11, "\"frames\": 40");
    const auto scenePath = writeScene(dir, "long.json", scene.c_str());
    const fs::path ffmpeg = writeText(dir / "ffmpeg-gives-up.sh", "#!/bin/sh\nhead -c 10000 >/dev/null\nexit 1\n");
    fs::permissions(ffmpeg, fs::perms::owner_all);
    const RunResult r = runPbrender("render " + shellQuoted(scenePath) + " -o " + shellQuoted(dir / "f_####.png") + " --video " +
                                        shellQuoted(dir / "v.mp4"),
                                    "PBRENDER_FFMPEG=" + shellQuoted(ffmpeg));
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const size_t at = r.err.find("long.json: the batch stopped after writing ");
    ASSERT_NE(at, std::string::npos) << r.err;
    int written = 0, total = 0, last = -1;
    ASSERT_EQ(std::sscanf(r.err.c_str() + at, "long.json: the batch stopped after writing %d of %d frames: 0-%d",
                          &written, &total, &last),
              3)
        << r.err;
    EXPECT_EQ(total, 40);
    EXPECT_EQ(last, written - 1);
    for (int f = 0; f < written; ++f) EXPECT_TRUE(fs::exists(frameName(dir, "f", f, ".png"))) << f;
    EXPECT_FALSE(fs::exists(dir / "v.mp4"));
}
