#include "core/render_stats.h"

#include <sys/resource.h>

#include <cstdio>

namespace pbr {

void RenderStats::add(const std::string& stage, double ms) {
    for (auto& [name, value] : stageMs)
        if (name == stage) {
            value += ms;
            return;
        }
    stageMs.emplace_back(stage, ms);
}

double RenderStats::totalMs() const {
    double total = 0;
    for (const auto& [name, ms] : stageMs) total += ms;
    return total;
}

std::string RenderStats::summaryLine() const {
    std::string line = std::to_string(width) + "x" + std::to_string(height) + " " +
                       std::to_string(msaa) + "xMSAA, " +
                       (supersample > 1 ? std::to_string(supersample) + "x" + std::to_string(supersample) + " supersampled, " : "") +
                       std::to_string(triangles) + " triangles, " +
                       std::to_string(drawCalls) + " draws:";
    char buf[64];
    for (const auto& [name, ms] : stageMs) {
        std::snprintf(buf, sizeof buf, " %s %.0f ms,", name.c_str(), ms);
        line += buf;
    }
    std::snprintf(buf, sizeof buf, " total %.0f ms; IBL cache %s", totalMs(), iblCache.c_str());
    return line + buf;
}

size_t peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return size_t(usage.ru_maxrss) * 1024;  // Linux reports kilobytes
}

StageTimer::StageTimer(RenderStats& stats, std::string stage)
    : stats_(stats), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}

StageTimer::~StageTimer() { stop(); }

void StageTimer::stop() {
    if (stopped_) return;
    stopped_ = true;
    const auto elapsed = std::chrono::steady_clock::now() - start_;
    stats_.add(stage_, std::chrono::duration<double, std::milli>(elapsed).count());
}

}  // namespace pbr
