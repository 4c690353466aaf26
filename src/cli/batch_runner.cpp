#include "cli/batch_runner.h"

#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <future>
#include <memory>
#include <mutex>

#include "anim/frame_scene.h"
#include "anim/frame_set.h"
#include "cli/aov.h"
#include "cli/batch_outputs.h"
#include "cli/batch_stats.h"
#include "cli/frame_encoder.h"
#include "cli/outputs.h"
#include "cli/progress.h"
#include "cli/render_report.h"
#include "cli/video_pipe.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/version.h"
#include "environment/ibl_cache.h"
#include "scene/camera.h"
#include "scene/scene_json.h"

namespace pbr::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Frames allocate several 512²-and-up float images each; glibc would mmap and unmap each one,
// paying page faults and zeroing every frame. Keeping them in the heap makes reuse free.
void keepLargeAllocationsInTheHeap() {
    mallopt(M_MMAP_THRESHOLD, 512 << 20);
    mallopt(M_TRIM_THRESHOLD, 1024 << 20);
}

double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

struct BatchPlan {
    std::optional<anim::FrameRange> range;
    std::optional<anim::Shard> shard;
    std::vector<DebugView> aovs;
    fs::path cacheDir;
};

BatchPlan planFromArgs(const RenderArgs& a) {
    BatchPlan plan;
    if (a.frame && !a.frames.empty())
        throw InputError("--frame", "give --frame N or --frames A-B[:STEP], not both");
    if (a.frame) {
        if (*a.frame < 0)
            throw InputError("--frame",
                             "frame numbers start at 0, got " + std::to_string(*a.frame));
        plan.range = anim::FrameRange{*a.frame, *a.frame, 1};
    }
    if (!a.frames.empty()) plan.range = anim::parseFrameRange(a.frames);
    if (!a.shard.empty()) plan.shard = anim::parseShard(a.shard);
    if (!a.aov.empty()) plan.aovs = parseAovList(a.aov);
    if (!a.video.empty()) {
        if (plan.shard)
            throw InputError(
                "--video",
                "cannot be combined with --shard (each shard has only part of the frames); "
                "render the shards, then encode the numbered frames (docs/batch.md)");
        if (fs::path(a.video).extension() != ".mp4")
            throw InputError(a.video, "the video must be an .mp4 file (H.264)");
        findFfmpeg();
    }
    if (a.progressEvery < 1) throw InputError("--progress-every", "must be at least 1");
    plan.cacheDir = a.noCache            ? fs::path()
                    : a.cacheDir.empty() ? defaultCacheDir()
                                         : fs::path(a.cacheDir);
    return plan;
}

class BatchRunner {
  public:
    BatchRunner(const RenderArgs& args, BatchPlan plan) : a_(args), plan_(std::move(plan)) {}

    void runScene(const Scene& scene, double parseMs, size_t sceneCount);
    BatchStats& stats() { return stats_; }

  private:
    Renderer& renderer(RenderStats& setup) {
        if (!renderer_) {
            StageTimer timer(setup, "device");
            renderer_ = std::make_unique<Renderer>(
                GpuOptions{.deviceSelector = a_.device, .validate = a_.validate}, plan_.cacheDir);
            // Each scene is loaded anew and its textures never change between frames.
            renderer_->releaseTexelsAfterUpload(true);
        }
        return *renderer_;
    }

    const RenderArgs& a_;
    BatchPlan plan_;
    std::unique_ptr<Renderer> renderer_;
    BatchStats stats_;
    bool firstReported_ = false;
};

void BatchRunner::runScene(const Scene& scene, double parseMs, size_t sceneCount) {
    const std::string label = sceneLabel(scene), stem = sceneStem(scene);
    RenderStats setup;
    setup.add("parse", parseMs);
    const std::vector<fs::path> patterns = outputsFor(a_, scene, sceneCount);
    logResolvedRender(scene, patterns, plan_.cacheDir, sceneOptions(a_));

    // Loading needs no device, and decodes textures on all cores; creating the device and
    // building the pipelines and the environment mostly keep one core busy. So they overlap.
    // Decoded-image entries count against the folder's size cap too; the IBL store trims only
    // when it stores, so the folder is also trimmed before each scene loads.
    if (!plan_.cacheDir.empty()) IblCache(plan_.cacheDir).trim(IblCache::sizeLimit());
    RenderStats loadStats, prepared;
    Scene toLoad = scene;
    toLoad.imageCacheDir = plan_.cacheDir;  // decoded images beside the IBL entries; empty with --no-cache
    std::future<LoadedScene> loading = std::async(std::launch::async, [&] { return loadScene(toLoad, loadStats); });
    Renderer& r = renderer(setup);
    r.prepare(scene, prepared);  // a device error or an unsupported setting is reported first
    LoadedScene loaded = loading.get();
    for (const RenderStats* part : {&loadStats, &prepared})
        for (const auto& [stage, ms] : part->stageMs) setup.add(stage, ms);
    const anim::FrameEvaluator evaluator(loaded);
    const std::vector<int> frames =
        anim::selectFrames(plan_.range, evaluator.frameCount(), plan_.shard);
    refuseOverwritingSceneInputs(a_, loaded, frames, sceneCount);
    prepareSceneOutputs(patterns, frames, stem);
    const fs::path video = a_.video.empty() ? fs::path() : anim::expandPattern(a_.video, 0, stem);

    OutputSettings settings;
    settings.exr.fullFloat = a_.fullFloat;
    settings.metadata = {{"Software", "pbrender " + std::string(version())},
                         {"pbrender:version", std::string(version())},
                         {"pbrender:device", r.device().name},
                         {"pbrender:driver", r.device().driverInfo},
                         {"pbrender:scene", label}};
    // What reproduces an image: the overrides, and for a frame of an animation its number.
    const RenderProvenance provenance{label, a_.sets, shortcutOverrides(a_), provenanceArgs(a_)};
    addProvenance(settings.metadata, provenance);

    std::mutex recordsMutex;
    std::vector<FrameRecord> records(frames.size());
    for (size_t k = 0; k < frames.size(); ++k)
        records[k].scene = label, records[k].frame = frames[k];
    const bool batch = frames.size() > 1;
    std::optional<Progress> progress;
    if (batch) progress.emplace(label, int(frames.size()), a_.progressEvery);
    std::unique_ptr<VideoPipe> pipe;
    const int pngCompression = DisplayOptions{}.pngCompression;
    DisplayOptions display{scene.render.exposureEV, scene.render.toneMapper, pngCompression};

    FrameEncoder encoder(
        [&](const FrameJob& job, const EncodeTimes& times) {
            {
                std::lock_guard lock(recordsMutex);
                for (FrameRecord& rec : records)
                    if (rec.frame == job.frame) rec.readbackMs = times.readbackMs, rec.encodeMs = times.encodeMs;
            }
            if (progress) progress->frameDone(job.frame, job.skipped);
        },
        video.empty() ? FrameEncoder::VideoSink()
                      : [&](const FrameJob& job, const Image* linear) {
                            std::vector<uint8_t> rgb;
                            if (linear) rgb = displayRgb8(*linear, job.settings.display);
                            const int w = linear ? linear->width : scene.render.width;
                            const int h = linear ? linear->height : scene.render.height;
                            if (!linear) {
                                const fs::path* source = &job.outputs.front();
                                for (const fs::path& o : job.outputs)
                                    if (outputKindFor(o) == OutputKind::Png) source = &o;
                                rgb = fileRgb8(*source, job.settings.display, w, h);
                            }
                            if (!pipe) pipe = std::make_unique<VideoPipe>(video, w, h, evaluator.fps());
                            if (w != pipe->width() || h != pipe->height())
                                throw InputError(video.string(), "frame " + std::to_string(job.frame) +
                                                                     " has another size than the first; a video needs one size");
                            pipe->write(rgb);
                        });

    const auto batchStart = Clock::now();
    Clock::time_point previousStart{};
    FrameRecord* previous = nullptr;
    int slot = 0;
    Clock::time_point drainStart;
    try {
        for (size_t k = 0; k < frames.size(); ++k) {
            const int f = frames[k];
            const auto start = Clock::now();
            if (previous) previous->frameMs = msBetween(previousStart, start);
            FrameRecord& rec = records[k];
            FrameJob job;
            job.frame = f;
            job.outputs = framePaths(patterns, f, stem);
            job.settings = settings;
            job.settings.display = display;
            if (scene.animation.present) {
                job.settings.metadata["pbrender:frame"] = std::to_string(f);
                RenderProvenance frameProvenance = provenance;
                frameProvenance.moreArgs.insert(frameProvenance.moreArgs.end(),
                                                {"--frame", std::to_string(f)});
                addProvenance(job.settings.metadata, frameProvenance);
            }
            if (a_.skipExisting && allExist(job.outputs)) {
                rec.skipped = true;
                job.skipped = true;
                encoder.push(std::move(job));
                previous = nullptr;
                continue;
            }
            if (evaluator.animated()) {
                StageTimer timer(rec.stages, "animate");
                evaluator.apply(loaded, f);
            }
            r.checkSupported(loaded.scene.render);
            job.settings.display = {loaded.scene.render.exposureEV, loaded.scene.render.toneMapper,
                                    pngCompression};
            rec.stages.add("wait", encoder.acquireSlot(slot));
            if (plan_.aovs.empty()) {
                job.pixels = r.renderToSlot(loaded, slot, rec.stages);
                job.slot = slot;
                slot = (slot + 1) % Renderer::kSlots;
            } else {
                std::vector<DebugView> views = {loaded.scene.render.view};
                views.insert(views.end(), plan_.aovs.begin(), plan_.aovs.end());
                std::vector<Image> images = r.renderViews(loaded, views, rec.stages);
                const CameraMatrices cam = computeCamera(
                    loaded, float(loaded.scene.render.width) / float(loaded.scene.render.height));
                AovImage combined =
                    combineAovs(images.front(), plan_.aovs,
                                std::vector<Image>(images.begin() + 1, images.end()), cam);
                job.settings.exr.channelNames = combined.names;
                job.withAovs = std::move(combined.image);
                job.images.push_back(std::move(images.front()));
            }
            encoder.push(std::move(job));
            previous = &rec;
            previousStart = start;
        }
        drainStart = Clock::now();
        encoder.finish();
        if (pipe) pipe->finish();
    } catch (...) {
        if (progress) {
            try {
                encoder.finish();  // the frames already handed over are written (or fail) first
            } catch (...) {
            }
            progress->reportFailure();
        }
        throw;
    }
    if (previous) {
        previous->frameMs = msBetween(previousStart, Clock::now());
        previous->stages.add("wait", msBetween(drainStart, Clock::now()));
    }
    progress.reset();
    const double wall = msBetween(batchStart, Clock::now()) / 1000.0;

    if (!firstReported_) {  // what a still reports: set-up and its first rendered frame
        stats_.first = setup;
        for (const FrameRecord& rec : records) {
            if (rec.skipped) continue;
            for (const auto& [name, ms] : rec.stages.stageMs)
                if (name != "wait" && name != "animate") stats_.first.add(name, ms);
            stats_.first.add("readback", rec.readbackMs);
            stats_.first.add("encode", rec.encodeMs);
            RenderStats& s = stats_.first;
            s.width = rec.stages.width, s.height = rec.stages.height, s.msaa = rec.stages.msaa;
            s.triangles = rec.stages.triangles, s.drawCalls = rec.stages.drawCalls,
            s.textures = rec.stages.textures;
            s.device = rec.stages.device, s.deviceBytes = rec.stages.deviceBytes,
            s.iblCache = rec.stages.iblCache;
            break;
        }
        firstReported_ = true;
    }
    BatchStats sceneStats;
    sceneStats.frames = records;
    stats_.frames.insert(stats_.frames.end(), records.begin(), records.end());
    if (!batch) {
        if (!records.empty() && !records.front().skipped) {
            RenderStats line = setup;
            for (const auto& [name, ms] : records.front().stages.stageMs)
                if (name != "wait" && name != "animate") line.add(name, ms);
            line.add("readback", records.front().readbackMs);
            line.add("encode", records.front().encodeMs);
            const RenderStats& st = records.front().stages;
            line.width = st.width, line.height = st.height, line.msaa = st.msaa,
            line.triangles = st.triangles;
            line.drawCalls = st.drawCalls, line.iblCache = st.iblCache, line.device = st.device;
            log::info(line.summaryLine());
            logStageTimings(line);
        }
        for (const fs::path& p : framePaths(patterns, frames.empty() ? 0 : frames.front(), stem))
            log::info((records.empty() || records.front().skipped ? "exists, skipped " : "wrote ") +
                      p.string());
    } else {
        log::info(label + ": " + batchSummary(sceneStats, wall));
        setup.device = r.device().name;
        logStageTimings(setup);  // -v: the set-up; the summary has the per-frame medians
        for (const fs::path& p : patterns)
            log::info("wrote " + anim::expandPattern(p, frames.front(), stem).string() + " ... " +
                      anim::expandPattern(p, frames.back(), stem).filename().string());
    }
    if (!video.empty()) log::info("wrote " + video.string());
}

}  // namespace

int runBatch(const RenderArgs& a) {
    BatchPlan plan = planFromArgs(a);
    keepLargeAllocationsInTheHeap();
    std::vector<std::string> files = a.scenes;
    if (files.empty()) files.push_back("");  // the built-in default scene
    // Every scene is parsed before anything renders: bad input fails before any output is written.
    std::vector<std::pair<Scene, double>> scenes;
    for (const std::string& file : files) {
        const auto start = Clock::now();
        Scene scene = resolveScene(a, file);
        scenes.emplace_back(std::move(scene), msBetween(start, Clock::now()));
    }
    if (a.dumpScene) {
        for (const auto& [scene, ms] : scenes) {
            std::vector<std::string> outputs;
            if (!a.outputs.empty())
                for (const fs::path& o : outputsFor(a, scene, scenes.size()))
                    outputs.push_back(withSceneName(o, sceneStem(scene)));
            dumpResolvedScene(scene, outputs);
        }
        return kExitOk;
    }
    if (!a.video.empty() && scenes.size() > 1 && a.video.find("{scene}") == std::string::npos)
        throw InputError(a.video,
                         "with several scenes the video name needs {scene}, e.g. out/{scene}.mp4");
    // Every output of every scene is checked before the first frame renders.
    std::vector<fs::path> allOutputs;
    for (const auto& [scene, ms] : scenes) {
        checkSceneOutputsEarly(a, scene, scenes.size());
        for (const fs::path& o : outputsFor(a, scene, scenes.size())) allOutputs.push_back(o);
    }
    if (!a.statsFile.empty()) checkWritable(a.statsFile);
    // No output may be an input of the run or another output (the first frame of each scene here;
    // every frame against the models' files once they are loaded).
    std::vector<RunFile> inputs, writes;
    for (const auto& [scene, ms] : scenes) {
        const std::vector<RunFile> in = sceneInputs(scene),
                                   out = sceneOutputFiles(a, scene, scenes.size(), 0);
        inputs.insert(inputs.end(), in.begin(), in.end());
        writes.insert(writes.end(), out.begin(), out.end());
    }
    if (!a.statsFile.empty()) writes.push_back({a.statsFile, "--stats"});
    refuseDuplicateOutputs(writes);
    refuseOverwritingInputs(writes, inputs);
    warnUnusedDisplaySettings(allOutputs, a.sets, shortcutOverrides(a));
    BatchRunner runner(a, std::move(plan));
    for (const auto& [scene, ms] : scenes) runner.runScene(scene, ms, scenes.size());
    if (!a.statsFile.empty()) writeStatsFile(a.statsFile, runner.stats());
    return kExitOk;
}

}  // namespace pbr::cli
