// What a batch measured: set-up stages per scene and stage times per frame, summarised as medians
// and written by --stats as JSON.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/render_stats.h"

namespace pbr::cli {

struct FrameRecord {
    std::string scene;
    int frame = 0;
    bool skipped = false;
    RenderStats stages;     // main thread: animate, environment, pipelines, upload, render, wait
    double readbackMs = 0;  // encoder thread
    double encodeMs = 0;    // encoder thread
    double frameMs =
        0;  // main-thread period: start of this frame to start of the next (or the end)
};

struct BatchStats {
    RenderStats first;  // the first scene's set-up and first frame, as a still reports it
    std::vector<FrameRecord> frames;  // in render order
    std::map<std::string, double> perFrameMedianMs()
        const;  // over rendered frames after each scene's first
};

// Median of `values` (0 when empty).
double median(std::vector<double> values);

// One line: "72 frames (0 skipped) in 6.1 s, 11.8 frames/s; median per frame after the first: ...".
std::string batchSummary(const BatchStats& stats, double wallSeconds);

void writeStatsFile(const std::filesystem::path& file, const BatchStats& stats);

}  // namespace pbr::cli
