// Per-stage timings and counts of a render, printed as one line and written as JSON (--stats).
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace pbr {

struct RenderStats {
    std::vector<std::pair<std::string, double>> stageMs;  // in pipeline order
    int width = 0, height = 0, msaa = 1;
    int supersample = 1;  // samples per pixel per axis before the pixel filter
    size_t triangles = 0;
    size_t drawCalls = 0;
    size_t textures = 0;
    std::string device;
    size_t deviceBytes = 0;  // textures + geometry of the scene
    size_t textureUploads = 0;  // textures uploaded by this render (0 when the upload was reused)
    int shadowLayers = 0;       // shadow-map layers rendered (6 per point light)
    std::string iblCache = "off";  // "hit", "miss", "off" (no disk cache) or "reused" (in-process)

    void add(const std::string& stage, double ms);
    double totalMs() const;
    std::string summaryLine() const;  // "512x512 4xMSAA, 15452 triangles, 1 draw: load 12 ms, ..."
};

// Peak resident memory of this process so far, in bytes (getrusage).
size_t peakResidentBytes();

// Measures wall time from construction to stop() (or destruction) into stats.stageMs.
class StageTimer {
public:
    StageTimer(RenderStats& stats, std::string stage);
    ~StageTimer();
    void stop();

private:
    RenderStats& stats_;
    std::string stage_;
    std::chrono::steady_clock::time_point start_;
    bool stopped_ = false;
};

}  // namespace pbr
