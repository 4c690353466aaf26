#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <map>
#include <optional>

#include "core/error.h"
#include "core/log.h"
#include "image/filtered_downsample.h"
#include "environment/ibl_cache.h"
#include "render/baked_occlusion_gpu.h"
#include "render/environment_gpu.h"
#include "render/forward_pass.h"
#include "gpu/vulkan_error.h"
#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/pipelines.h"
#include "render/shadow_pass.h"
#include "render/supersample.h"
#include "render/transmission_backdrop.h"
#include "scene/camera.h"
#include "scene/frame_lights.h"
#include "scene/shadow_views.h"
#include "shared/gpu_types.h"

namespace pbr {

static_assert(sizeof(shader::FrameUniforms) == 2 * 64 + 9 * 16 + 9 * 16, "std140 layout of FrameUniforms");
static_assert(sizeof(shader::GpuLight) == 64, "std430 layout of GpuLight");

struct Renderer::Impl {
    Impl(const GpuOptions& options, const std::filesystem::path& cacheDir) : ctx(options), defaults(ctx) {
        if (!cacheDir.empty()) iblCache.emplace(cacheDir);
        frameUniforms = gpu::createHostBuffer(ctx, sizeof(shader::FrameUniforms),
                                              vk::BufferUsageFlagBits::eUniformBuffer | vk::BufferUsageFlagBits::eTransferDst);
    }

    const Pipelines& pipelinesFor(vk::SampleCountFlagBits samples) {
        auto it = pipelines.find(samples);
        if (it == pipelines.end()) it = pipelines.emplace(samples, std::make_unique<Pipelines>(ctx, samples)).first;
        return *it->second;
    }

    gpu::Context ctx;
    DefaultTextures defaults;
    std::map<vk::SampleCountFlagBits, std::unique_ptr<Pipelines>> pipelines;
    // Split-sum resources, created on first use: the table is environment-independent.
    IblPrecompute& precompute() {
        if (!iblPrecompute) iblPrecompute = std::make_unique<IblPrecompute>(ctx);
        return *iblPrecompute;
    }
    const gpu::Image& lut() {
        if (!brdfLut) brdfLut = precompute().brdfLut(ctx);
        return *brdfLut;
    }

    std::optional<IblCache> iblCache;
    std::unique_ptr<IblPrecompute> iblPrecompute;
    std::optional<gpu::Image> brdfLut;
    std::optional<GpuEnvironment> environment;  // the last one, reused while unchanged
    std::string unreportedIblCache;  // how `environment` was built, until a frame reports it
    std::optional<FrameTargets> targets;
    std::optional<TransmissionBackdrop> backdrop;  // of the targets' extent, once a draw is transmissive
    gpu::Buffer frameUniforms;
    gpu::Buffer lightBuffer;  // the frame's lights; grows to the largest list seen
    vk::raii::DescriptorPool framePool = nullptr;
    std::optional<vk::raii::DescriptorSets> frameSets;
    // What frameSets point at.
    std::tuple<const GpuEnvironment*, const Pipelines*, const gpu::Image*, vk::Buffer, vk::ImageView, vk::ImageView,
               vk::Buffer>
        frameSetFor{};
    BakedOcclusionGpu bakedOcclusion;  // render.ambientOcclusion: per-vertex values, re-baked on change
    std::array<gpu::Buffer, kSlots> readback;
    std::array<std::vector<float>, kSlots> supersampled;  // filtered frames of supersampled renders
    // The uploaded scene (for LoadedScene::contentId == uploadedId) and the device models it uses.
    std::optional<GpuScene> uploaded;
    uint64_t uploadedId = 0;
    const Pipelines* uploadedPipes = nullptr;
    std::map<std::string, std::shared_ptr<GpuModel>> modelCache;
    // Shadow maps (created on first use) and their depth pipelines per forward layout.
    std::unique_ptr<ShadowMaps> shadowMaps;
    std::map<const Pipelines*, std::unique_ptr<ShadowPipelines>> shadowPipelines;
    int warnedUnshadowed = 0;  // lights last reported as casting no shadow for want of layers
    bool releaseTexels = false;  // releaseTexelsAfterUpload

    void prepareEnvironment(const Scene& scene, RenderStats& stats);
    void prepareBrdfTable(const LoadedScene& loaded, RenderStats& stats);
    const GpuScene& prepareScene(const LoadedScene& loaded, const Pipelines& pipes, RenderStats& stats);
    vk::DescriptorSet frameSet(const Pipelines& pipes, const gpu::Image& lut);
    // The backdrop of transmissive draws at the targets' size, or null when no draw is transmissive.
    const TransmissionBackdrop* backdropFor(std::span<const Draw> draws);
    // Writes the frame's lights into lightBuffer (growing it), renders their shadow maps from
    // `draws`, and returns how many lights there are.
    int prepareLights(const LoadedScene& loaded, const Pipelines& pipes, std::span<const Draw> draws,
                      RenderStats& stats);
    const gpu::Buffer& readbackFor(int slot, vk::Extent2D extent);
    // Records and submits one view of the frame into `slot`, waits for the device.
    void renderView(const LoadedScene& loaded, const Pipelines& pipes, const shader::FrameUniforms& uniforms,
                    DebugView view, std::span<const Draw> draws, int slot, RenderStats& stats);
    // Everything of one frame; `copies` (if given) receives each view's image.
    Pixels renderFrame(const LoadedScene& loaded, std::span<const DebugView> views, int slot, RenderStats& stats,
                       std::vector<Image>* copies);
    void useTargets(vk::Extent2D extent, vk::SampleCountFlagBits samples);
    // One view at one sample per pixel, into readback slot `slot`; returns its pixels.
    const float* renderWhole(const LoadedScene& loaded, const Pipelines& pipes, const CameraMatrices& cam,
                             int lightCount, DebugView view, std::span<const Draw> draws, int slot, RenderStats& stats);
    // One view at render.supersample² samples per pixel, tile by tile (render/supersample.h), into
    // supersampled[slot]; returns its pixels.
    const float* renderSupersampled(const LoadedScene& loaded, const Pipelines& pipes, const CameraMatrices& cam,
                                    int lightCount, DebugView view, std::span<const Draw> draws, int slot,
                                    RenderStats& stats);
};

namespace {

// True when a visible model has a material with a clearcoat, a sheen or transmission: their
// albedos are in the table.
bool hasLayeredMaterial(const LoadedScene& loaded) {
    for (const PlacedModel& placed : loaded.models)
        if (placed.visible)
            for (const Material& m : placed.model.materials)
                if (m.clearcoat.factor > 0.0f || m.sheen.colorFactor != glm::vec3(0.0f) || m.transmissive()) return true;
    return false;
}

// The BRDF table (split-sum A, B and the sheen albedo) is read by split-sum IBL, by the
// multiple-scattering compensation and by the clearcoat, sheen and transmission layers.
bool needsBrdfTable(const LoadedScene& loaded) {
    const RenderSettings& r = loaded.scene.render;
    return r.ibl == IblMode::SplitSum || r.multipleScattering || hasLayeredMaterial(loaded);
}

shader::FrameUniforms frameUniforms(const LoadedScene& loaded, const CameraMatrices& cam,
                                    const GpuEnvironment& env, int lightCount) {
    const Scene& scene = loaded.scene;
    const RenderSettings& r = scene.render;
    shader::FrameUniforms u{};
    u.viewProj = cam.projection * cam.view;
    u.invViewProj = glm::inverse(u.viewProj);
    u.cameraPos = glm::vec4(cam.position, 1.0f);
    const float rot = glm::radians(scene.environment.rotationDeg);
    u.env = {scene.environment.intensity, std::cos(rot), std::sin(rot), float(env.radiance.mipLevels)};
    u.shading = {effectiveAmbient(r), float(r.iblSamples), float(env.faceSize),
                 env.prefiltered ? float(env.prefiltered->mipLevels) : 1.0f};
    u.modes = {int(r.ibl), int(r.view), lightCount, r.iblDiffuse ? 1 : 0};
    u.features = {(r.multipleScattering ? shader::kFeatureMultipleScattering : 0) |
                      (r.specularAntiAliasing ? shader::kFeatureSpecularAntiAliasing : 0) |
                      (r.specularOcclusion ? shader::kFeatureSpecularOcclusion : 0) |
                      (r.horizonOcclusion ? shader::kFeatureHorizonOcclusion : 0) |
                      (r.ambientOcclusion ? shader::kFeatureAmbientOcclusion : 0) |
                      (r.parallax ? shader::kFeatureParallax : 0),
                  needsBrdfTable(loaded) ? 1 : 0, 0, 0};
    u.background = r.backgroundColor;
    u.depthRange = {cam.nearPlane, cam.farPlane, 0.0f, 0.0f};
    u.shadow = {r.shadowSoftness, float(r.shadowMapSize), 0.0f, 0.0f};
    for (int i = 0; i < 9; ++i) u.sh[i] = env.sh[i];
    return u;
}


}  // namespace

Renderer::Renderer(const GpuOptions& options, const std::filesystem::path& iblCacheDir)
    : impl_(gpu::withVulkanErrorsExplained([&] { return std::make_unique<Impl>(options, iblCacheDir); })) {}
Renderer::~Renderer() = default;

const DeviceInfo& Renderer::device() const { return impl_->ctx.info(); }

namespace {

// The size the targets are created at: the frame, or one supersampled tile with its margin (every
// tile renders at the size of a full one; edge tiles see past the frame and are cropped).
vk::Extent2D targetExtent(const RenderSettings& r) {
    if (r.supersample <= 1) return {uint32_t(r.width), uint32_t(r.height)};
    const int margin = kSupersampleMargin;
    return {uint32_t((std::min(kSupersampleTileSize, r.width) + 2 * margin) * r.supersample),
            uint32_t((std::min(kSupersampleTileSize, r.height) + 2 * margin) * r.supersample)};
}

std::string gib(uint64_t bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f GiB", double(bytes) / double(1ull << 30));
    return text;
}

}  // namespace

void Renderer::checkSupported(const RenderSettings& settings) const {
    const DeviceInfo& info = device();
    const auto& counts = info.msaaSampleCounts;
    if (std::find(counts.begin(), counts.end(), settings.msaa) == counts.end()) {
        std::string list;
        for (int c : counts) list += (list.empty() ? "" : ", ") + std::to_string(c);
        throw InputError("render.msaa", std::to_string(settings.msaa) + "x MSAA is not supported by " + info.name +
                                            " (supported: " + list + ")");
    }
    const uint32_t limit = info.maxImageDimension2D;
    if (uint32_t(settings.width) > limit || uint32_t(settings.height) > limit)
        throw InputError("render.width/height", std::to_string(settings.width) + "x" + std::to_string(settings.height) +
                                                    " exceeds the device limit of " + std::to_string(limit));
    const FrameMemory needed = frameMemory(targetExtent(settings), settings.msaa, kSlots);
    const bool tooLarge = (info.maxAllocationBytes && needed.largestAllocation > info.maxAllocationBytes) ||
                          (info.memoryHeapBytes && needed.total > info.memoryHeapBytes);
    if (tooLarge)
        throw InputError("render.width/height",
                         std::to_string(settings.width) + "x" + std::to_string(settings.height) + " at " +
                             std::to_string(settings.msaa) + "x MSAA needs " + gib(needed.total) +
                             " of render targets (the colour target alone " + gib(needed.largestAllocation) +
                             "); " + info.name + " has " + gib(info.memoryHeapBytes) + " of memory and allocates at most " +
                             gib(info.maxAllocationBytes) +
                             " at once: use a smaller size or --msaa 1, or render.supersample (renders in tiles)");
}

void Renderer::Impl::prepareEnvironment(const Scene& scene, RenderStats& stats) {
    StageTimer timer(stats, "environment");
    const RenderSettings& r = scene.render;
    const EnvironmentRequest request{.desc = scene.environment,
                                     .splitSum = r.ibl == IblMode::SplitSum,
                                     .prefilterSamples = r.prefilterSamples};
    if (!environment || !satisfies(*environment, request)) {
        frameSets.reset();  // points at the old environment
        environment.reset();
        environment = pbr::prepareEnvironment(ctx, [this]() -> IblPrecompute& { return precompute(); },
                                              iblCache ? &*iblCache : nullptr, request);
        stats.iblCache = !iblCache ? "off" : environment->cacheHit ? "hit" : "miss";
        unreportedIblCache = stats.iblCache;
        if (!brdfLut && environment->brdfTable) brdfLut = std::move(environment->brdfTable);
    } else {
        // The first frame after Renderer::prepare reports where that environment came from.
        stats.iblCache = unreportedIblCache.empty() ? "reused" : unreportedIblCache;
    }
}

void Renderer::Impl::prepareBrdfTable(const LoadedScene& loaded, RenderStats& stats) {
    if (!needsBrdfTable(loaded) || brdfLut) return;
    StageTimer timer(stats, "brdf-table");
    lut();  // built once per process
}

const GpuScene& Renderer::Impl::prepareScene(const LoadedScene& loaded, const Pipelines& pipes, RenderStats& stats) {
    if (bakedOcclusion.prepare(ctx, loaded, stats)) frameSets.reset();  // points at the old buffer
    const BakedOcclusion* occlusion = bakedOcclusion.baked(loaded);
    StageTimer timer(stats, "upload");
    if (uploaded && uploadedId == loaded.contentId && uploadedPipes == &pipes &&
        uploaded->models.size() == loaded.models.size()) {
        refreshScene(*uploaded, loaded, occlusion);
        stats.textureUploads = 0;
        return *uploaded;
    }
    uploaded.reset();
    // Keep only device models this scene uses (shared ones survive, the rest are freed).
    std::map<std::string, std::shared_ptr<GpuModel>> keep;
    for (const ModelDesc& desc : loaded.scene.models)
        if (auto it = modelCache.find(gpuModelKey(desc)); it != modelCache.end()) keep.insert(*it);
    modelCache = std::move(keep);
    uploaded = uploadScene(ctx, pipes, defaults, loaded, modelCache, releaseTexels, occlusion);
    uploadedId = loaded.contentId;
    uploadedPipes = &pipes;
    stats.textureUploads = uploaded->textureUploads;
    return *uploaded;
}

vk::DescriptorSet Renderer::Impl::frameSet(const Pipelines& pipes, const gpu::Image& lutImage) {
    const GpuEnvironment& env = *environment;
    const vk::ImageView backdropView = backdrop ? backdrop->view() : *defaults.white.view;
    const vk::Buffer occlusionBuffer = bakedOcclusion.buffer(ctx);
    const auto wanted = std::tuple{&env,        &pipes, &lutImage, *lightBuffer.buffer, shadowMaps->view(),
                                   backdropView, occlusionBuffer};
    if (frameSets && frameSetFor == wanted) return *(*frameSets)[0];
    frameSets.reset();
    if (!*framePool) {
        const std::array sizes = {vk::DescriptorPoolSize{vk::DescriptorType::eUniformBuffer, 1},
                                  vk::DescriptorPoolSize{vk::DescriptorType::eCombinedImageSampler, 5},
                                  vk::DescriptorPoolSize{vk::DescriptorType::eStorageBuffer, 3}};
        framePool = ctx.device().createDescriptorPool({.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                       .maxSets = 1,
                                                       .poolSizeCount = uint32_t(sizes.size()),
                                                       .pPoolSizes = sizes.data()});
    }
    framePool.reset();
    frameSets.emplace(ctx.device(), vk::DescriptorSetAllocateInfo{.descriptorPool = *framePool,
                                                                  .descriptorSetCount = 1,
                                                                  .pSetLayouts = &*pipes.frameLayout});
    const vk::DescriptorSet set = *(*frameSets)[0];
    const vk::DescriptorBufferInfo uboInfo{.buffer = *frameUniforms.buffer, .range = sizeof(shader::FrameUniforms)};
    const vk::DescriptorBufferInfo lightInfo{.buffer = *lightBuffer.buffer, .range = VK_WHOLE_SIZE};
    const vk::DescriptorImageInfo envInfo{.sampler = *env.sampler,
                                          .imageView = *env.radiance.view,
                                          .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    // Importance mode binds the radiance cube as the (unused) prefiltered cube.
    const vk::DescriptorImageInfo prefilteredInfo{.sampler = *env.sampler,
                                                  .imageView = env.prefiltered ? *env.prefiltered->view : *env.radiance.view,
                                                  .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    const vk::DescriptorImageInfo shadowInfo{.sampler = shadowMaps->sampler(),
                                             .imageView = shadowMaps->view(),
                                             .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    const vk::DescriptorBufferInfo shadowViewsInfo{.buffer = shadowMaps->viewBuffer(), .range = VK_WHOLE_SIZE};
    const vk::DescriptorBufferInfo occlusionInfo{.buffer = occlusionBuffer, .range = VK_WHOLE_SIZE};
    const vk::DescriptorImageInfo lutInfo{.sampler = *defaults.clampSampler,
                                          .imageView = *lutImage.view,
                                          .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    // Without transmissive draws nothing samples the backdrop binding; a white texel fills it.
    const vk::DescriptorImageInfo backdropInfo{.sampler = backdrop ? backdrop->sampler() : *defaults.clampSampler,
                                               .imageView = backdropView,
                                               .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    ctx.device().updateDescriptorSets(
        {vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kFrameUniforms, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eUniformBuffer, .pBufferInfo = &uboInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kEnvironment, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &envInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kPrefiltered, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &prefilteredInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kBrdfLut, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &lutInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kLights, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &lightInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kShadowMap, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &shadowInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kShadowViews, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &shadowViewsInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kBackdrop, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &backdropInfo},
         vk::WriteDescriptorSet{.dstSet = set, .dstBinding = Bindings::kAmbientOcclusion, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &occlusionInfo}},
        {});
    frameSetFor = wanted;
    return set;
}

int Renderer::Impl::prepareLights(const LoadedScene& loaded, const Pipelines& pipes, std::span<const Draw> draws,
                                  RenderStats& stats) {
    StageTimer timer(stats, "shadows");
    const RenderSettings& r = loaded.scene.render;
    std::vector<shader::GpuLight> lights = frameLights(loaded);
    glm::vec3 lo, hi;
    ShadowPlan plan;
    if (r.shadows && sceneBounds(loaded, lo, hi))
        plan = planShadowViews(lights, lo, hi, r.shadowMapSize, r.shadowSoftness);
    else
        disableShadows(lights);
    if (plan.unshadowedLights > 0 && plan.unshadowedLights != warnedUnshadowed)
        log::warn(std::to_string(plan.unshadowedLights) + " light(s) cast no shadow: the first lights used all " +
                  std::to_string(shader::kMaxShadowLayers) + " shadow-map layers (a point light takes 6)");
    warnedUnshadowed = plan.unshadowedLights;
    if (!shadowMaps) shadowMaps = std::make_unique<ShadowMaps>(ctx);
    auto& depthPipes = shadowPipelines[&pipes];
    if (!plan.views.empty() && !depthPipes) depthPipes = std::make_unique<ShadowPipelines>(ctx, pipes);
    const vk::ImageView before = shadowMaps->view();
    shadowMaps->render(ctx, depthPipes.get(), *pipes.layout, draws, plan.views, r.shadowMapSize);
    if (shadowMaps->view() != before) frameSets.reset();  // points at the old image
    stats.shadowLayers = int(plan.views.size());
    // At least one element: a storage buffer binding may not be empty.
    const vk::DeviceSize bytes = std::max<size_t>(lights.size(), 1) * sizeof(shader::GpuLight);
    if (lightBuffer.size < bytes) {
        frameSets.reset();  // points at the old buffer
        lightBuffer = gpu::createHostBuffer(ctx, bytes, vk::BufferUsageFlagBits::eStorageBuffer);
    }
    if (!lights.empty()) std::memcpy(lightBuffer.mapped, lights.data(), lights.size() * sizeof(shader::GpuLight));
    return int(lights.size());
}

const gpu::Buffer& Renderer::Impl::readbackFor(int slot, vk::Extent2D extent) {
    PBR_CHECK(slot >= 0 && slot < kSlots, "readback slot out of range");
    const vk::DeviceSize bytes = vk::DeviceSize(extent.width) * extent.height * 16;
    gpu::Buffer& buffer = readback[size_t(slot)];
    if (buffer.size < bytes) buffer = gpu::createHostBuffer(ctx, bytes, vk::BufferUsageFlagBits::eTransferDst);
    return buffer;
}

const TransmissionBackdrop* Renderer::Impl::backdropFor(std::span<const Draw> draws) {
    if (std::none_of(draws.begin(), draws.end(), [](const Draw& d) { return d.transmissive(); })) return nullptr;
    if (!backdrop || backdrop->extent() != targets->extent) {
        frameSets.reset();  // points at the old backdrop
        backdrop.reset();
        backdrop.emplace(ctx, targets->extent);
    }
    return &*backdrop;
}

void Renderer::Impl::renderView(const LoadedScene& loaded, const Pipelines& pipes,
                                const shader::FrameUniforms& uniforms, DebugView view, std::span<const Draw> draws,
                                int slot, RenderStats& stats) {
    const RenderSettings& r = loaded.scene.render;
    const gpu::Image& lutImage = needsBrdfTable(loaded) ? lut() : defaults.white;
    const TransmissionBackdrop* backdropImage = backdropFor(draws);
    const vk::DescriptorSet set = frameSet(pipes, lutImage);
    const gpu::Buffer& target = readbackFor(slot, targets->extent);
    StageTimer renderTimer(stats, "render");
    shader::FrameUniforms viewUniforms = uniforms;
    viewUniforms.modes.y = int(view);
    if (backdropImage) {
        const vk::Extent2D e = backdropImage->extent();
        viewUniforms.backdrop = {float(backdropImage->mipLevels()), std::log2(float(std::max(e.width, e.height))), 0.0f,
                                 0.0f};
    }
    // With a backdrop, the opaque scene is drawn in the final view first (forward_pass.h).
    const DebugViewSlot viewSlot{*frameUniforms.buffer, offsetof(shader::FrameUniforms, modes) + sizeof(int32_t),
                                 viewUniforms.modes.y};
    if (backdropImage) viewUniforms.modes.y = shader::kViewFinal;
    std::memcpy(frameUniforms.mapped, &viewUniforms, sizeof viewUniforms);
    const FrameTargets& t = *targets;
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        recordForwardPass(cmd, t, pipes, set, draws, r, backdropImage, viewSlot, *target.buffer);
    });
}

namespace {

// Blended draws back to front by distance from the camera.
std::vector<Draw> sortedDraws(const GpuScene& gpuScene, const CameraMatrices& cam) {
    std::vector<Draw> draws = gpuScene.draws;
    const auto firstBlend = std::find_if(draws.begin(), draws.end(), [](const Draw& d) { return d.blend; });
    std::stable_sort(firstBlend, draws.end(), [&](const Draw& a, const Draw& b) {
        return glm::distance(a.center, cam.position) > glm::distance(b.center, cam.position);
    });
    return draws;
}

}  // namespace

Renderer::Pixels Renderer::Impl::renderFrame(const LoadedScene& loaded, std::span<const DebugView> views, int slot,
                                             RenderStats& stats, std::vector<Image>* copies) {
    const RenderSettings& r = loaded.scene.render;
    const auto samples = vk::SampleCountFlagBits(r.msaa);
    prepareEnvironment(loaded.scene, stats);
    unreportedIblCache.clear();
    prepareBrdfTable(loaded, stats);
    StageTimer pipelineTimer(stats, "pipelines");
    const Pipelines& pipes = pipelinesFor(samples);
    pipelineTimer.stop();
    const GpuScene& gpuScene = prepareScene(loaded, pipes, stats);
    const CameraMatrices cam = computeCamera(loaded, float(r.width) / float(r.height));
    const std::vector<Draw> draws = sortedDraws(gpuScene, cam);
    const int lightCount = prepareLights(loaded, pipes, draws, stats);

    const float* pixels = nullptr;
    for (DebugView view : views) {
        pixels = r.supersample > 1 ? renderSupersampled(loaded, pipes, cam, lightCount, view, draws, slot, stats)
                                   : renderWhole(loaded, pipes, cam, lightCount, view, draws, slot, stats);
        if (!copies) continue;
        StageTimer readbackTimer(stats, "readback");
        Image image(r.width, r.height, 4);
        std::memcpy(image.pixels.data(), pixels, image.pixels.size() * sizeof(float));
        copies->push_back(std::move(image));
    }

    stats.width = r.width;
    stats.height = r.height;
    stats.msaa = r.msaa;
    stats.supersample = r.supersample;
    stats.triangles = gpuScene.triangles;
    stats.drawCalls = draws.size() + (r.background == BackgroundKind::Environment ? 1 : 0);
    stats.textures = gpuScene.textures;
    stats.deviceBytes = sceneDeviceBytes(loaded);
    stats.device = ctx.info().name;
    return {pixels, r.width, r.height};
}

void Renderer::Impl::useTargets(vk::Extent2D extent, vk::SampleCountFlagBits samples) {
    if (targets && targets->extent == extent && targets->samples == samples) return;
    targets.reset();
    targets.emplace(ctx, extent, samples);
}

const float* Renderer::Impl::renderWhole(const LoadedScene& loaded, const Pipelines& pipes, const CameraMatrices& cam,
                                         int lightCount, DebugView view, std::span<const Draw> draws, int slot,
                                         RenderStats& stats) {
    const RenderSettings& r = loaded.scene.render;
    useTargets(targetExtent(r), vk::SampleCountFlagBits(r.msaa));
    renderView(loaded, pipes, pbr::frameUniforms(loaded, cam, *environment, lightCount), view, draws, slot, stats);
    return static_cast<const float*>(readback[size_t(slot)].mapped);
}

const float* Renderer::Impl::renderSupersampled(const LoadedScene& loaded, const Pipelines& pipes,
                                                const CameraMatrices& cam, int lightCount, DebugView view,
                                                std::span<const Draw> draws, int slot, RenderStats& stats) {
    const RenderSettings& r = loaded.scene.render;
    const int s = r.supersample, margin = kSupersampleMargin;
    const int tileWidth = std::min(kSupersampleTileSize, r.width) + 2 * margin;
    const int tileHeight = std::min(kSupersampleTileSize, r.height) + 2 * margin;
    useTargets(targetExtent(r), vk::SampleCountFlagBits(r.msaa));  // created once for all tiles
    std::vector<float>& frame = supersampled[size_t(slot)];
    frame.resize(size_t(r.width) * r.height * 4);
    std::vector<float> filtered(size_t(tileWidth) * tileHeight * 4);
    const PixelFilterShape filter = pixelFilterShape(r.filter);
    // Mitchell's negative lobes can undershoot at hard edges; radiance stays ≥ 0.
    const bool clampNegative = view == DebugView::Final && r.filter == PixelFilter::Mitchell;
    for (const SupersampleTile& tile : supersampleTiles(r.width, r.height)) {
        CameraMatrices tileCam = cam;
        tileCam.projection = cropProjection(cam.projection, tile.x - margin, tile.y - margin, tileWidth, tileHeight,
                                            r.width, r.height);
        renderView(loaded, pipes, pbr::frameUniforms(loaded, tileCam, *environment, lightCount), view, draws, slot,
                   stats);
        StageTimer filterTimer(stats, "filter");
        filteredDownsample(static_cast<const float*>(readback[size_t(slot)].mapped), tileWidth * s, tileHeight * s, s,
                           filter.name, filter.width, filtered.data());
        for (int y = 0; y < tile.height; ++y) {
            const float* from = filtered.data() + (size_t(y + margin) * tileWidth + margin) * 4;
            float* to = frame.data() + (size_t(tile.y + y) * r.width + tile.x) * 4;
            std::copy(from, from + size_t(tile.width) * 4, to);
            if (clampNegative)
                for (float* p = to; p != to + size_t(tile.width) * 4; ++p) *p = std::max(*p, 0.0f);
        }
    }
    return frame.data();
}

std::vector<Image> Renderer::renderViews(const LoadedScene& loaded, std::span<const DebugView> views,
                                         RenderStats& stats) {
    checkSupported(loaded.scene.render);
    std::vector<Image> images;
    gpu::withVulkanErrorsExplained([&] { impl_->renderFrame(loaded, views, 0, stats, &images); });
    return images;
}

Renderer::Pixels Renderer::renderToSlot(const LoadedScene& loaded, int slot, RenderStats& stats) {
    checkSupported(loaded.scene.render);
    const DebugView view = loaded.scene.render.view;
    return gpu::withVulkanErrorsExplained(
        [&] { return impl_->renderFrame(loaded, std::span(&view, 1), slot, stats, nullptr); });
}

void Renderer::releaseTexelsAfterUpload(bool release) {
    impl_->releaseTexels = release;
}

void Renderer::prepare(const Scene& scene, RenderStats& stats) {
    checkSupported(scene.render);
    gpu::withVulkanErrorsExplained([&] {
        impl_->prepareEnvironment(scene, stats);
        StageTimer timer(stats, "pipelines");
        impl_->pipelinesFor(vk::SampleCountFlagBits(scene.render.msaa));
    });
}

Image Renderer::render(const LoadedScene& loaded, RenderStats& stats) {
    const DebugView view = loaded.scene.render.view;
    return std::move(renderViews(loaded, std::span(&view, 1), stats).front());
}

}  // namespace pbr
