// `pbrender render [SCENE...] -o FILE...`: registers the options; batch_runner.cpp runs them (a
// still is a batch of one frame).
#include <memory>

#include "cli/batch_runner.h"
#include "cli/command.h"
#include "cli/render_options.h"

namespace pbr::cli {

Command registerRenderCommand(CLI::App& parent) {
    auto args = std::make_shared<RenderArgs>();
    auto* sub = parent.add_subcommand("render", "Render scene files (or the built-in sphere grid) to EXR/PNG: stills, "
                                                "animations, turntables and sweeps");
    sub->add_option("scene", args->scenes,
                    "Scene JSON files (docs/scene-format.md); several share one device, pipelines, uploads and IBL; "
                    "omitted: the built-in default scene")
        ->check(CLI::ExistingFile);
    sub->add_option("-o,--output", args->outputs,
                    "Output file, repeatable; by extension: .exr linear radiance (half; --float for 32-bit), "
                    ".png 8-bit sRGB after exposure and tone mapping. For several frames a pattern: "
                    "frames/helmet_####.png (#### = zero-padded frame number, %04d also accepted); "
                    "{scene} = the scene file's name; missing folders are created");
    sub->add_option("--set", args->sets, "Override a scene value, repeatable: PATH=VALUE, e.g. camera.fov=30");
    sub->add_option("--search-path", args->searchPaths, "Extra folder to resolve relative scene paths in, repeatable");
    sub->add_flag("--allow-external-paths", args->allowExternalPaths,
                  "Let glTF buffer and image URIs (and OBJ/FBX/DAE material and texture files) leave the model's folder tree (../, absolute paths, file://) "
                  "and the scene's own \"output\" paths leave the scene's folder; refused by default so a "
                  "hostile model cannot read other files nor a hostile scene overwrite them (docs/gltf-support.md)");
    sub->add_option("--width", args->width, "Image width in pixels (render.width)");
    sub->add_option("--height", args->height, "Image height in pixels (render.height)");
    sub->add_option("--quality", args->quality,
                    "Quality preset: draft (fast previews), default, final (stills to match a path tracer: "
                    "3x3 supersampling, 64 IBL samples), thesis (the founding thesis's pipeline exactly); "
                    "keys set beside it win (render.quality, docs/shading.md)");
    sub->add_option("--supersample", args->supersample,
                    "Samples per pixel per axis, 1-4, filtered down with render.filter (render.supersample)");
    sub->add_option("--msaa", args->msaa, "MSAA samples 1/2/4/8 as the device allows (render.msaa, default 4)");
    sub->add_option("--samples", args->samples, "IBL importance samples per pixel (render.samples, default 16)");
    sub->add_option("--exposure", args->exposure, "Exposure in EV for PNG output (render.exposure, default 0)");
    sub->add_option("--tonemap", args->tonemap, "PNG tone mapper: none, reinhard, aces, neutral (default neutral)");
    sub->add_option("--ibl", args->ibl, "Image-based lighting: importance, split-sum, off (render.ibl)");
    sub->add_option("--view", args->view,
                    "Debug view: final, basecolor, normal, ..., depth, aa-roughness, "
                    "specular-occlusion, energy-compensation, shadow, clearcoat, sheen, "
                    "anisotropy, transmission, ambient-occlusion, iridescence, parallax (render.view; docs/shading.md)");
    sub->add_option("--device", args->device, "Vulkan device: INDEX or NAME-SUBSTRING (see 'pbrender info')");
    sub->add_flag("--validate", args->validate, "Enable Vulkan validation (VK_LAYER_KHRONOS_validation, with synchronization validation); any validation message fails the render");
    sub->add_flag("--float", args->fullFloat, "Write EXR as 32-bit float instead of half");
    sub->add_flag("--dump-scene", args->dumpScene,
                  "Print the resolved scene as JSON on stdout and exit: every default, the camera "
                  "as look-at, the -o outputs");
    sub->add_option("--stats", args->statsFile,
                    "Write timings and counts as JSON: set-up stages, and per frame render/readback/encode/wait");
    sub->add_option("--aov", args->aov,
                    "Extra EXR channels, comma-separated debug views, e.g. basecolor,normal,depth "
                    "(normal → N.X/Y/Z in [-1,1], depth → Z in scene units, others → VIEW.R/G/B)");
    sub->add_option("--cache-dir", args->cacheDir,
                    "Folder of the pre-computed IBL cache (default: $XDG_CACHE_HOME/pbrender or ~/.cache/pbrender)");
    sub->add_flag("--no-cache", args->noCache, "Neither read nor write the IBL cache");
    // Batch: docs/batch.md.
    sub->add_option("--frames", args->frames,
                    "Frames to render: A-B or A-B:STEP (inclusive, 0-based; default: every frame of the animation)");
    sub->add_option("--frame", args->frame, "Render only frame N of the animation");
    sub->add_option("--shard", args->shard,
                    "I/N: render the I-th of N contiguous, disjoint parts of the frame set (1-based), "
                    "e.g. --shard $((SLURM_ARRAY_TASK_ID+1))/$SLURM_ARRAY_TASK_COUNT");
    sub->add_flag("--skip-existing", args->skipExisting,
                  "Skip frames whose output files all exist (resume an interrupted batch; files are written atomically)");
    sub->add_option("--video", args->video,
                    "Also encode the frames to FILE.mp4 with ffmpeg (H.264, yuv420p, the animation's fps)");
    sub->add_option("--progress-every", args->progressEvery,
                    "When stderr is not a terminal, print a progress line every N frames (default 1; -q: none)");
    return {sub, [args] { return runBatch(*args); }};
}

}  // namespace pbr::cli
