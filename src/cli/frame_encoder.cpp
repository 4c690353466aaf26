#include "cli/frame_encoder.h"

#include <chrono>
#include <cstring>

namespace pbr::cli {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

FrameEncoder::FrameEncoder(FrameCallback onFrame, VideoSink video)
    : onFrame_(std::move(onFrame)), video_(std::move(video)), thread_([this] { run(); }) {}

FrameEncoder::~FrameEncoder() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

double FrameEncoder::acquireSlot(int slot) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !busy_[slot] || error_; });
    if (error_) std::rethrow_exception(error_);
    return msSince(start);
}

void FrameEncoder::push(FrameJob job) {
    {
        std::lock_guard lock(mutex_);
        if (error_) std::rethrow_exception(error_);
        if (job.slot >= 0) busy_[job.slot] = true;
        queue_.push_back(std::move(job));
    }
    changed_.notify_all();
}

void FrameEncoder::finish() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() || error_; });
    changed_.wait(lock, [&] { return (!busy_[0] && !busy_[1]) || error_; });
    if (error_) std::rethrow_exception(error_);
}

void FrameEncoder::run() {
    for (;;) {
        FrameJob job;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
            if (queue_.empty()) return;
            job = std::move(queue_.front());
        }
        try {
            encode(job);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
        }
        {
            std::lock_guard lock(mutex_);
            queue_.pop_front();
            if (job.slot >= 0) busy_[job.slot] = false;
        }
        changed_.notify_all();
    }
}

void FrameEncoder::encode(FrameJob& job) {
    {
        std::lock_guard lock(mutex_);
        if (error_) return;  // after a failure, drain without writing anything more
    }
    EncodeTimes times{.frame = job.frame};
    if (job.skipped) {
        if (video_) video_(job, nullptr);
        if (onFrame_) onFrame_(job, times);
        return;
    }
    auto start = std::chrono::steady_clock::now();
    if (job.slot >= 0) {
        Image image(job.pixels.width, job.pixels.height, 4);
        std::memcpy(image.pixels.data(), job.pixels.data, image.pixels.size() * sizeof(float));
        job.images.insert(job.images.begin(), std::move(image));
        {
            std::lock_guard lock(mutex_);
            busy_[job.slot] = false;  // the renderer may overwrite the slot now
        }
        changed_.notify_all();
        job.slot = -1;
    }
    times.readbackMs = msSince(start);
    start = std::chrono::steady_clock::now();
    const Image& final = job.images.front();
    writeOutputs(job.outputs, final, job.withAovs ? &*job.withAovs : nullptr, job.settings);
    if (video_) video_(job, &final);
    times.encodeMs = msSince(start);
    if (onFrame_) onFrame_(job, times);
}

}  // namespace pbr::cli
