#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "core/log.h"

namespace pbr::cli {
namespace {

std::string duration(double seconds) {
    const long s = long(seconds + 0.5);
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    return buf;
}

}  // namespace

Progress::Progress(std::string label, int total, int every)
    : label_(std::move(label)),
      total_(total),
      every_(every < 1 ? 1 : every),
      tty_(isatty(STDERR_FILENO) == 1),
      quiet_(log::level() == log::Level::Quiet) {}

Progress::~Progress() {
    if (tty_ && !quiet_ && done_ > 0) std::fputc('\n', stderr);
}

bool Progress::enabledByDefault() {
    return log::level() != log::Level::Quiet;
}

void Progress::frameDone(int frame, bool skipped) {
    std::lock_guard lock(mutex_);
    ++done_;
    if (!skipped) ++rendered_, written_.push_back(frame);
    if (quiet_) return;
    if (tty_ || done_ % every_ == 0 || done_ == total_) draw(frame, skipped);
}

void Progress::reportFailure() {
    std::lock_guard lock(mutex_);
    if (tty_ && !quiet_) std::fputc('\n', stderr);  // below the bar
    std::fprintf(stderr, "%s: the batch stopped after writing %zu of %d frames%s%s\n",
                 label_.c_str(), written_.size(), total_, written_.empty() ? "" : ": ",
                 frameRanges(written_).c_str());
}

std::string frameRanges(std::vector<int> frames) {
    std::sort(frames.begin(), frames.end());
    std::string text;
    for (size_t i = 0; i < frames.size();) {
        size_t j = i;
        while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
        text += (text.empty() ? "" : ", ") + std::to_string(frames[i]);
        if (j > i) text += "-" + std::to_string(frames[j]);
        i = j + 1;
    }
    return text;
}

void Progress::draw(int frame, bool skipped) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double fps = elapsed > 0.0 ? rendered_ / elapsed : 0.0;
    const int left = total_ - done_;
    const std::string eta = fps > 0.0 ? duration(left / fps) : "?";
    if (tty_) {
        constexpr int kWidth = 30;
        const int filled = total_ > 0 ? done_ * kWidth / total_ : kWidth;
        std::string bar(size_t(filled), '#');
        bar.resize(kWidth, '.');
        std::fprintf(stderr, "\r%s [%s] %d/%d frames  %.2f frames/s  ETA %s  ", label_.c_str(),
                     bar.c_str(), done_, total_, fps, eta.c_str());
    } else {
        std::fprintf(stderr, "%s: frame %d %s (%d/%d), %.2f frames/s, ETA %s\n", label_.c_str(),
                     frame, skipped ? "exists, skipped" : "done", done_, total_, fps, eta.c_str());
    }
    std::fflush(stderr);
}

}  // namespace pbr::cli
