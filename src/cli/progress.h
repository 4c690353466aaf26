// Batch progress on stderr: a redrawn bar with frame count, frames/s and ETA on a terminal; one
// plain line per N finished frames otherwise (logs, CI, schedulers); nothing with -q.
#pragma once

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

namespace pbr::cli {

class Progress {
  public:
    // `total` frames of `label`; `every`: plain-mode line interval (>= 1).
    Progress(std::string label, int total, int every);
    ~Progress();  // ends the bar's line

    // Called (from any thread) when frame `frame` is written or skipped.
    void frameDone(int frame, bool skipped);

    // After a failure: one line naming the frames written so far, so a rerun with
    // --skip-existing or a shard can pick up the rest. Printed even with -q.
    void reportFailure();

    static bool
    enabledByDefault();  // stderr is a terminal and not --quiet; plain lines when not a terminal

  private:
    void draw(int frame, bool skipped);

    std::mutex mutex_;
    std::string label_;
    int total_ = 0, done_ = 0, rendered_ = 0, every_ = 1;
    std::vector<int> written_;
    bool tty_ = false, quiet_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// "0-11, 13, 20-21": sorted frame numbers as ranges.
std::string frameRanges(std::vector<int> frames);

}  // namespace pbr::cli
