// --video: finished frames piped to ffmpeg (Debian's package) as raw 8-bit RGB, encoded H.264,
// yuv420p, at the scene's fps. Written to a temporary name and renamed when ffmpeg succeeds, so a
// video file exists only complete.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/interrupt.h"
#include "image/image.h"
#include "image/image_io.h"

namespace pbr::cli {

// The ffmpeg executable on PATH (or $PBRENDER_FFMPEG); throws InputError when there is none.
std::filesystem::path findFfmpeg();

class VideoPipe {
  public:
    VideoPipe(const std::filesystem::path& output, int width, int height, float fps);
    ~VideoPipe();  // a pipe not finished is aborted: ffmpeg killed, the temporary file removed
    VideoPipe(const VideoPipe&) = delete;
    VideoPipe& operator=(const VideoPipe&) = delete;

    // Appends one frame: `rgb` is width × height × 3 bytes, rows top to bottom.
    void write(const std::vector<uint8_t>& rgb);
    // Closes the pipe, waits for ffmpeg and renames the result into place. Throws RenderError.
    void finish();

    int width() const { return width_; }
    int height() const { return height_; }

  private:
    std::filesystem::path output_, temp_;
    int width_ = 0, height_ = 0;
    int fd_ = -1;
    pid_t pid_ = -1;
    std::unique_ptr<InterruptibleTemporary> tempOnInterrupt_;  // removed if pbrender is interrupted
    std::unique_ptr<InterruptibleChild> ffmpegOnInterrupt_;    // killed if pbrender is interrupted
};

// 8-bit sRGB RGB of a linear frame after exposure and tone mapping (what the PNG shows over black).
std::vector<uint8_t> displayRgb8(const Image& linear, const DisplayOptions& display);

// 8-bit RGB of an image file already written (a frame skipped by --skip-existing): PNG bytes as
// stored, EXR tone-mapped with `display`. Throws InputError when it cannot be read or its size
// differs.
std::vector<uint8_t> fileRgb8(const std::filesystem::path& file, const DisplayOptions& display,
                              int width, int height);

}  // namespace pbr::cli
