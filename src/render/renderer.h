// The renderer: owns the GPU context and pipelines for the whole process, so a batch of frames or
// scenes pays device creation and pipeline compilation once. No Vulkan types in this header.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <vector>
#include <string>

#include "gpu/device_info.h"
#include "image/image.h"
#include "scene/loaded_scene.h"
#include "core/render_stats.h"
#include "scene/scene.h"

namespace pbr {

class Renderer {
public:
    // `iblCacheDir`: where pre-computed IBL is cached across processes; empty = no disk cache.
    explicit Renderer(const GpuOptions& options, const std::filesystem::path& iblCacheDir = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    const DeviceInfo& device() const;

    // Checks settings against the device (MSAA counts, image size limit) before any work;
    // throws InputError naming the setting.
    void checkSupported(const RenderSettings& settings) const;

    // Builds ahead what a render of `scene` needs whatever its models hold: its environment (IBL)
    // and the pipelines for its MSAA. Optional (a render builds what is missing), but called
    // while the models load on other threads it overlaps that work. Throws what checkSupported
    // throws.
    void prepare(const Scene& scene, RenderStats& stats);

    // Renders one frame of `scene` (models already loaded) into linear RGBA radiance, in the
    // scene's render.view.
    Image render(const LoadedScene& scene, RenderStats& stats);

    // Renders the same frame once per debug view, uploading the scene once (AOV outputs).
    std::vector<Image> renderViews(const LoadedScene& scene, std::span<const DebugView> views, RenderStats& stats);

    // Batch form: renders `scene` in its render.view into readback slot `slot` (0 or 1) and
    // returns its pixels (linear RGBA float, rows top to bottom), valid until the next render into
    // the same slot — so another thread can encode frame N from one slot while frame N+1 renders
    // into the other.
    //
    // What persists between calls: the scene's geometry and textures stay uploaded while
    // scene.contentId is the same (and models are shared with later scenes that use the same
    // files); each call only rewrites the frame uniforms (camera, lights, environment rotation and
    // intensity), the material uniforms and the draw list. The environment is rebuilt only when its
    // source changes; rotation and intensity never re-prefilter.
    struct Pixels {
        const float* data = nullptr;
        int width = 0, height = 0;
    };
    Pixels renderToSlot(const LoadedScene& scene, int slot, RenderStats& stats);
    static constexpr int kSlots = 2;

    // From now on, frees each image's CPU texels (ImageData::rgba) once its textures are on the
    // device: less peak memory, for callers that never change a loaded scene's textures. Uploading
    // a scene whose texels were released is then an internal error.
    void releaseTexelsAfterUpload(bool release);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pbr
