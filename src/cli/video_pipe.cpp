#include "cli/video_pipe.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.h"
#include "image/tonemap.h"

extern char** environ;

namespace pbr::cli {

std::filesystem::path findFfmpeg() {
    if (const char* exe = std::getenv("PBRENDER_FFMPEG"); exe && *exe) return exe;
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "";
    for (size_t start = 0; start <= dirs.size();) {
        const size_t end = std::min(dirs.find(':', start), dirs.size());
        const std::filesystem::path candidate =
            std::filesystem::path(dirs.substr(start, end - start)) / "ffmpeg";
        if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
        start = end + 1;
    }
    throw InputError("--video",
                     "needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg; "
                     "tools/install-deps.sh installs it)");
}

VideoPipe::VideoPipe(const std::filesystem::path& output, int width, int height, float fps)
    : output_(output), temp_(output.string() + ".partial"), width_(width), height_(height) {
    const std::string exe = findFfmpeg().string();
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    const std::string rate = std::to_string(fps);
    std::vector<std::string> args = {exe,
                                     "-hide_banner",
                                     "-loglevel",
                                     "error",
                                     "-y",
                                     "-f",
                                     "rawvideo",
                                     "-pix_fmt",
                                     "rgb24",
                                     "-s",
                                     size,
                                     "-framerate",
                                     rate,
                                     "-i",
                                     "-",
                                     "-vf",
                                     "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                     "-c:v",
                                     "libx264",
                                     "-pix_fmt",
                                     "yuv420p",
                                     "-r",
                                     rate,
                                     "-movflags",
                                     "+faststart",
                                     "-f",
                                     "mp4",
                                     temp_.string()};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe(fds) != 0)
        throw RenderError(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    resetSignalsForChild(attributes);
    tempOnInterrupt_ = std::make_unique<InterruptibleTemporary>(temp_);
    int rc = 0;
    ffmpegOnInterrupt_ = std::make_unique<InterruptibleChild>([&] {
        rc = posix_spawn(&pid_, exe.c_str(), &actions, &attributes, argv.data(), environ);
        return rc == 0 ? pid_ : pid_t(-1);
    });
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    if (rc != 0) {
        ::close(fds[1]);
        pid_ = -1;
        throw RenderError("cannot start " + exe + ": " + std::strerror(rc));
    }
    fd_ = fds[1];
    ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
    ::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg becomes a write error, not a silent exit
}

VideoPipe::~VideoPipe() {
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        int status = 0;
        ::waitpid(pid_, &status, 0);
    }
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
}

void VideoPipe::write(const std::vector<uint8_t>& rgb) {
    PBR_CHECK(rgb.size() == size_t(width_) * size_t(height_) * 3, "video frame of the wrong size");
    size_t written = 0;
    while (written < rgb.size()) {
        const ssize_t n = ::write(fd_, rgb.data() + written, rgb.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            throw RenderError("ffmpeg stopped reading frames for " + output_.string() +
                              " (see its message above)");
        written += size_t(n);
    }
}

void VideoPipe::finish() {
    ::close(fd_);
    fd_ = -1;
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    ffmpegOnInterrupt_.reset();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw RenderError("ffmpeg failed to encode " + output_.string() + " (exit status " +
                          std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
    tempOnInterrupt_->renameTo(output_);
}

std::vector<uint8_t> displayRgb8(const Image& linear, const DisplayOptions& display) {
    const Image shown = toDisplay(linear, display.exposureEV, display.toneMapper);
    std::vector<uint8_t> rgb(size_t(shown.width) * size_t(shown.height) * 3);
    for (size_t i = 0; i < shown.pixelCount(); ++i)
        for (size_t c = 0; c < 3; ++c)
            rgb[i * 3 + c] = uint8_t(std::lround(
                std::clamp(shown.pixels[i * size_t(shown.channels) + c], 0.0f, 1.0f) * 255.0f));
    return rgb;
}

std::vector<uint8_t> fileRgb8(const std::filesystem::path& file, const DisplayOptions& display,
                              int width, int height) {
    const bool png = outputKindFor(file) == OutputKind::Png;
    const Image image = png ? readImageRaw(file) : readImage(file);
    if (image.width != width || image.height != height)
        throw InputError(file.string(), "existing frame is " + std::to_string(image.width) + "x" +
                                            std::to_string(image.height) + ", the video is " +
                                            std::to_string(width) + "x" + std::to_string(height));
    if (!png) return displayRgb8(image, display);
    std::vector<uint8_t> rgb(size_t(width) * size_t(height) * 3);
    for (size_t i = 0; i < image.pixelCount(); ++i)
        for (size_t c = 0; c < 3; ++c) {
            const size_t from = std::min<size_t>(c, size_t(image.channels) - 1);
            rgb[i * 3 + c] = uint8_t(std::lround(
                std::clamp(image.pixels[i * size_t(image.channels) + from], 0.0f, 1.0f) * 255.0f));
        }
    return rgb;
}

}  // namespace pbr::cli
