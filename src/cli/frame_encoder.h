// The batch's second thread: copies a finished frame out of its readback slot, writes its output
// files and feeds the video, in frame order, while the main thread renders the next frame into
// the other slot. Bounded: the main thread waits (the "wait" stage) only when it wants a slot the
// encoder has not finished reading.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "cli/outputs.h"
#include "render/renderer.h"

namespace pbr::cli {

struct FrameJob {
    int frame = 0;
    std::vector<std::filesystem::path> outputs;
    OutputSettings settings;
    // Either a readback slot to copy from (batch fast path) ...
    int slot = -1;
    Renderer::Pixels pixels;
    // ... or the image already copied, with its AOV channels for EXR (AOV frames) ...
    std::vector<Image> images;
    std::optional<Image> withAovs;
    // ... or nothing: the frame exists (--skip-existing) and only feeds the video.
    bool skipped = false;
};

// Stage times of one frame measured on the encoder thread.
struct EncodeTimes {
    int frame = 0;
    double readbackMs = 0, encodeMs = 0;
};

class FrameEncoder {
  public:
    // `onFrame` runs on the encoder thread after each frame (times, skipped); `video`, if set, gets
    // each frame's 8-bit RGB in order.
    using FrameCallback = std::function<void(const FrameJob&, const EncodeTimes&)>;
    using VideoSink = std::function<void(const FrameJob&, const Image* linear)>;
    FrameEncoder(FrameCallback onFrame, VideoSink video);
    ~FrameEncoder();  // finishes queued work; exceptions are only reported by finish()

    // Blocks until `slot` is no longer being read (returns the time waited, ms), then the caller
    // may render into it.
    double acquireSlot(int slot);
    void push(FrameJob job);  // takes ownership; a slot job marks the slot busy
    void finish();            // waits for every job; rethrows the first error of the thread

  private:
    void run();
    void encode(FrameJob& job);

    FrameCallback onFrame_;
    VideoSink video_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<FrameJob> queue_;
    bool busy_[Renderer::kSlots] = {};
    bool stopping_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace pbr::cli
