#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

#include "core/error.h"
#include "environment/ibl_cache.h"
#include "render/environment_gpu.h"
#include "render/forward_pass.h"
#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/pipelines.h"
#include "scene/camera.h"
#include "scene/frame_lights.h"
#include "shared/gpu_types.h"

namespace pbr {

static_assert(sizeof(shader::FrameUniforms) == 2 * 64 + 6 * 16 + 9 * 16, "std140 layout of FrameUniforms");
static_assert(sizeof(shader::GpuLight) == 64, "std430 layout of GpuLight");

struct Renderer::Impl {
    Impl(const GpuOptions& options, const std::filesystem::path& cacheDir) : ctx(options), defaults(ctx) {
        if (!cacheDir.empty()) iblCache.emplace(cacheDir);
        frameUniforms = gpu::createHostBuffer(ctx, sizeof(shader::FrameUniforms), vk::BufferUsageFlagBits::eUniformBuffer);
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
    std::optional<FrameTargets> targets;
    gpu::Buffer frameUniforms;
    gpu::Buffer lightBuffer;  // grows to the largest light list seen
    vk::raii::DescriptorPool framePool = nullptr;
};

namespace {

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
    u.background = r.backgroundColor;
    u.depthRange = {cam.nearPlane, cam.farPlane, 0.0f, 0.0f};
    for (int i = 0; i < 9; ++i) u.sh[i] = env.sh[i];
    return u;
}


}  // namespace

Renderer::Renderer(const GpuOptions& options, const std::filesystem::path& iblCacheDir)
    : impl_(std::make_unique<Impl>(options, iblCacheDir)) {}
Renderer::~Renderer() = default;

const DeviceInfo& Renderer::device() const { return impl_->ctx.info(); }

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
}

std::vector<Image> Renderer::renderViews(const LoadedScene& loaded, std::span<const DebugView> views,
                                         RenderStats& stats) {
    Impl& s = *impl_;
    const RenderSettings& r = loaded.scene.render;
    checkSupported(r);
    const auto samples = vk::SampleCountFlagBits(r.msaa);
    const vk::Extent2D extent{uint32_t(r.width), uint32_t(r.height)};

    {
        StageTimer timer(stats, "environment");
        const EnvironmentRequest request{.desc = loaded.scene.environment,
                                         .splitSum = r.ibl == IblMode::SplitSum,
                                         .prefilterSamples = r.prefilterSamples};
        if (!s.environment || !satisfies(*s.environment, request)) {
            s.environment.reset();
            s.environment = prepareEnvironment(s.ctx, s.precompute(), s.iblCache ? &*s.iblCache : nullptr, request);
            stats.iblCache = !s.iblCache ? "off" : s.environment->cacheHit ? "hit" : "miss";
        } else {
            stats.iblCache = "reused";
        }
        if (request.splitSum) s.lut();  // built once per process
    }
    const GpuEnvironment& env = *s.environment;
    const gpu::Image& lut = r.ibl == IblMode::SplitSum ? s.lut() : s.defaults.white;
    StageTimer pipelineTimer(stats, "pipelines");
    const Pipelines& pipes = s.pipelinesFor(samples);
    pipelineTimer.stop();

    StageTimer uploadTimer(stats, "upload");
    GpuScene gpuScene = uploadScene(s.ctx, pipes, s.defaults, loaded);
    if (!s.targets || s.targets->extent != extent || s.targets->samples != samples) {
        s.targets.reset();
        s.targets.emplace(s.ctx, extent, samples);
    }
    const CameraMatrices cam = computeCamera(loaded, float(r.width) / float(r.height));
    const std::vector<shader::GpuLight> lights = frameLights(loaded);
    const shader::FrameUniforms uniforms = frameUniforms(loaded, cam, env, int(lights.size()));
    // At least one element: a storage buffer binding may not be empty.
    const vk::DeviceSize lightBytes = std::max<size_t>(lights.size(), 1) * sizeof(shader::GpuLight);
    if (s.lightBuffer.size < lightBytes)
        s.lightBuffer = gpu::createHostBuffer(s.ctx, lightBytes, vk::BufferUsageFlagBits::eStorageBuffer);
    if (!lights.empty()) std::memcpy(s.lightBuffer.mapped, lights.data(), lights.size() * sizeof(shader::GpuLight));

    if (!*s.framePool) {
        const std::array sizes = {vk::DescriptorPoolSize{vk::DescriptorType::eUniformBuffer, 1},
                                  vk::DescriptorPoolSize{vk::DescriptorType::eCombinedImageSampler, 3},
                                  vk::DescriptorPoolSize{vk::DescriptorType::eStorageBuffer, 1}};
        s.framePool = s.ctx.device().createDescriptorPool({.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                           .maxSets = 1,
                                                           .poolSizeCount = uint32_t(sizes.size()),
                                                           .pPoolSizes = sizes.data()});
    }
    s.framePool.reset();
    vk::raii::DescriptorSets frameSets(s.ctx.device(), {.descriptorPool = *s.framePool,
                                                        .descriptorSetCount = 1,
                                                        .pSetLayouts = &*pipes.frameLayout});
    const vk::DescriptorBufferInfo uboInfo{.buffer = *s.frameUniforms.buffer, .range = sizeof(shader::FrameUniforms)};
    const vk::DescriptorBufferInfo lightInfo{.buffer = *s.lightBuffer.buffer, .range = lightBytes};
    const vk::DescriptorImageInfo envInfo{.sampler = *env.sampler,
                                          .imageView = *env.radiance.view,
                                          .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    // Importance mode binds the radiance cube as the (unused) prefiltered cube.
    const vk::DescriptorImageInfo prefilteredInfo{.sampler = *env.sampler,
                                                  .imageView = env.prefiltered ? *env.prefiltered->view : *env.radiance.view,
                                                  .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    const vk::DescriptorImageInfo lutInfo{.sampler = *s.defaults.clampSampler,
                                          .imageView = *lut.view,
                                          .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
    s.ctx.device().updateDescriptorSets(
        {vk::WriteDescriptorSet{.dstSet = *frameSets[0], .dstBinding = Bindings::kFrameUniforms, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eUniformBuffer, .pBufferInfo = &uboInfo},
         vk::WriteDescriptorSet{.dstSet = *frameSets[0], .dstBinding = Bindings::kEnvironment, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &envInfo},
         vk::WriteDescriptorSet{.dstSet = *frameSets[0], .dstBinding = Bindings::kPrefiltered, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &prefilteredInfo},
         vk::WriteDescriptorSet{.dstSet = *frameSets[0], .dstBinding = Bindings::kBrdfLut, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eCombinedImageSampler, .pImageInfo = &lutInfo},
         vk::WriteDescriptorSet{.dstSet = *frameSets[0], .dstBinding = Bindings::kLights, .descriptorCount = 1,
                                .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &lightInfo}},
        {});
    uploadTimer.stop();

    // Blended draws back to front by distance from the camera.
    std::vector<Draw> draws = gpuScene.draws;
    const auto firstBlend = std::find_if(draws.begin(), draws.end(), [](const Draw& d) { return d.blend; });
    std::stable_sort(firstBlend, draws.end(), [&](const Draw& a, const Draw& b) {
        return glm::distance(a.center, cam.position) > glm::distance(b.center, cam.position);
    });

    std::vector<Image> images;
    for (DebugView view : views) {
        StageTimer renderTimer(stats, "render");
        shader::FrameUniforms viewUniforms = uniforms;
        viewUniforms.modes.y = int(view);
        std::memcpy(s.frameUniforms.mapped, &viewUniforms, sizeof viewUniforms);
        const FrameTargets& t = *s.targets;
        s.ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
            recordForwardPass(cmd, t, pipes, *frameSets[0], draws, r);
        });
        renderTimer.stop();

        StageTimer readbackTimer(stats, "readback");
        Image image(r.width, r.height, 4);
        std::memcpy(image.pixels.data(), t.readback.mapped, image.pixels.size() * sizeof(float));
        images.push_back(std::move(image));
    }

    stats.width = r.width;
    stats.height = r.height;
    stats.msaa = r.msaa;
    stats.triangles = gpuScene.triangles;
    stats.drawCalls = draws.size() + (r.background == BackgroundKind::Environment ? 1 : 0);
    stats.textures = gpuScene.textures.size();
    stats.deviceBytes = sceneDeviceBytes(loaded);
    stats.device = device().name;
    return images;
}

Image Renderer::render(const LoadedScene& loaded, RenderStats& stats) {
    const DebugView view = loaded.scene.render.view;
    return std::move(renderViews(loaded, std::span(&view, 1), stats).front());
}

}  // namespace pbr
