#include "cli/batch_stats.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/version.h"

namespace pbr::cli {
namespace {

double stage(const RenderStats& s, const char* name) {
    for (const auto& [n, ms] : s.stageMs)
        if (n == name) return ms;
    return 0.0;
}

}  // namespace

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::map<std::string, double> BatchStats::perFrameMedianMs() const {
    std::map<std::string, std::vector<double>> values;
    std::string lastScene;
    bool firstOfScene = true;
    for (const FrameRecord& f : frames) {
        if (f.scene != lastScene) lastScene = f.scene, firstOfScene = true;
        if (f.skipped) continue;
        if (firstOfScene) {  // pays the scene's set-up (upload, environment, shader JIT)
            firstOfScene = false;
            continue;
        }
        for (const char* name : {"animate", "upload", "render", "wait"})
            values[name].push_back(stage(f.stages, name));
        values["readback"].push_back(f.readbackMs);
        values["encode"].push_back(f.encodeMs);
        values["frame"].push_back(f.frameMs);
    }
    std::map<std::string, double> out;
    for (auto& [name, v] : values) out[name] = median(v);
    return out;
}

std::string batchSummary(const BatchStats& stats, double wallSeconds) {
    size_t skipped = 0;
    for (const FrameRecord& f : stats.frames) skipped += f.skipped;
    const size_t rendered = stats.frames.size() - skipped;
    char buf[512];
    std::snprintf(buf, sizeof buf, "%zu frame%s (%zu skipped) in %.1f s, %.2f frames/s",
                  stats.frames.size(), stats.frames.size() == 1 ? "" : "s", skipped, wallSeconds,
                  wallSeconds > 0 ? double(rendered) / wallSeconds : 0.0);
    std::string line = buf;
    const auto m = stats.perFrameMedianMs();
    if (!m.empty()) {
        std::snprintf(buf, sizeof buf,
                      "; median per frame after the first: %.1f ms (render %.1f, readback %.1f, "
                      "encode %.1f, wait %.1f)",
                      m.at("frame"), m.at("render"), m.at("readback"), m.at("encode"),
                      m.at("wait"));
        line += buf;
    }
    return line;
}

void writeStatsFile(const std::filesystem::path& file, const BatchStats& stats) {
    const RenderStats& s = stats.first;
    nlohmann::json j;
    j["version"] = std::string(version());
    j["device"] = s.device;
    j["width"] = s.width;
    j["height"] = s.height;
    j["msaa"] = s.msaa;
    j["triangles"] = s.triangles;
    j["drawCalls"] = s.drawCalls;
    j["textures"] = s.textures;
    j["iblCache"] = s.iblCache;
    j["sceneDeviceBytes"] = s.deviceBytes;
    j["shadowLayers"] = s.shadowLayers;
    j["peakResidentBytes"] = peakResidentBytes();
    for (const auto& [name, ms] : s.stageMs) j["stagesMs"][name] = ms;
    j["totalMs"] = s.totalMs();
    j["frames"] = nlohmann::json::array();
    for (const FrameRecord& f : stats.frames) {
        nlohmann::json r = {{"scene", f.scene}, {"frame", f.frame}, {"skipped", f.skipped}};
        if (!f.skipped) {
            for (const auto& [name, ms] : f.stages.stageMs) r["stagesMs"][name] = ms;
            r["stagesMs"]["readback"] = f.readbackMs;
            r["stagesMs"]["encode"] = f.encodeMs;
            r["frameMs"] = f.frameMs;
            r["iblCache"] = f.stages.iblCache;
            r["textureUploads"] = f.stages.textureUploads;
        }
        j["frames"].push_back(r);
    }
    for (const auto& [name, ms] : stats.perFrameMedianMs()) j["perFrameMedianMs"][name] = ms;
    writeAtomically(file, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp);
        out << j.dump(2) << "\n";
        if (!out) throw InputError(file.string(), "cannot write stats file");
    });
}

}  // namespace pbr::cli
