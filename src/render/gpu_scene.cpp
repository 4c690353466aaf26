#include "render/gpu_scene.h"

#include <cstring>
#include <map>

#include "core/mip_levels.h"
#include "shared/gpu_types.h"

namespace pbr {
namespace {

static_assert(sizeof(shader::MaterialUniforms) == 16 * 16, "std140 layout of MaterialUniforms");

template <class T>
std::span<const std::byte> bytesOf(const std::vector<T>& v) {
    return std::as_bytes(std::span(v));
}

vk::SamplerAddressMode addressMode(Wrap w) {
    switch (w) {
        case Wrap::ClampToEdge: return vk::SamplerAddressMode::eClampToEdge;
        case Wrap::MirroredRepeat: return vk::SamplerAddressMode::eMirroredRepeat;
        default: return vk::SamplerAddressMode::eRepeat;
    }
}

vk::Filter filter(Filter f) { return f == Filter::Nearest ? vk::Filter::eNearest : vk::Filter::eLinear; }

vk::raii::Sampler createSampler(const gpu::Context& ctx, const Sampler& s) {
    return ctx.device().createSampler(
        {.magFilter = filter(s.magFilter),
         .minFilter = filter(s.minFilter),
         .mipmapMode = s.mipFilter == Filter::Nearest ? vk::SamplerMipmapMode::eNearest : vk::SamplerMipmapMode::eLinear,
         .addressModeU = addressMode(s.wrapS),
         .addressModeV = addressMode(s.wrapT),
         .addressModeW = vk::SamplerAddressMode::eRepeat,
         .maxLod = s.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f});
}

gpu::Image uploadTexture(gpu::Context& ctx, const ImageData& data, bool srgb) {
    const uint32_t w = uint32_t(data.width), h = uint32_t(data.height);
    gpu::Image image = gpu::createImage(
        ctx, {.format = srgb ? vk::Format::eR8G8B8A8Srgb : vk::Format::eR8G8B8A8Unorm,
              .extent = {w, h},
              .mipLevels = uint32_t(fullMipCount(int(w), int(h))),
              .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst |
                       vk::ImageUsageFlagBits::eTransferSrc});
    gpu::uploadWithMips(ctx, image, bytesOf(data.rgba));
    return image;
}

void writeTransform(shader::MaterialUniforms& u, int slot, const TextureSlot& tex) {
    const glm::mat3 m = tex.transform.matrix();
    u.uvTransform[slot * 2] = glm::vec4(m[0][0], m[1][0], m[2][0], 0.0f);
    u.uvTransform[slot * 2 + 1] = glm::vec4(m[0][1], m[1][1], m[2][1], 0.0f);
}

shader::MaterialUniforms materialUniforms(const Material& m, bool hasTangents) {
    shader::MaterialUniforms u{};
    u.baseColorFactor = m.baseColorFactor;
    u.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
    u.params = {m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength};
    const int mode = m.alphaMode == AlphaMode::Mask ? shader::kAlphaMask
                     : m.alphaMode == AlphaMode::Blend ? shader::kAlphaBlend : shader::kAlphaOpaque;
    u.alpha = {m.alphaCutoff, float(mode), m.doubleSided ? 1.0f : 0.0f, 0.0f};
    const TextureSlot* slots[] = {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion, &m.emissive};
    int mask = 0;
    for (int i = 0; i < 5; ++i) {
        if (slots[i]->present()) mask |= 1 << i;
        writeTransform(u, i, *slots[i]);
    }
    u.texCoordA = {m.baseColor.texCoord, m.metallicRoughness.texCoord, m.normal.texCoord, m.occlusion.texCoord};
    u.texCoordB = {m.emissive.texCoord, mask, hasTangents ? 1 : 0, 0};
    return u;
}

glm::mat4 normalMatrixFor(const glm::mat4& model) {
    glm::mat4 n = glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))));
    n[3][3] = glm::determinant(glm::mat3(model)) < 0.0f ? -1.0f : 1.0f;
    return n;
}

}  // namespace

DefaultTextures::DefaultTextures(gpu::Context& ctx) {
    white = gpu::createImage(ctx, {.format = vk::Format::eR8G8B8A8Unorm,
                                   .extent = {1, 1},
                                   .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst});
    const std::vector<uint8_t> pixel = {255, 255, 255, 255};
    gpu::uploadWithMips(ctx, white, bytesOf(pixel));
    sampler = createSampler(ctx, Sampler{});
    clampSampler = createSampler(ctx, Sampler{.mipmaps = false, .wrapS = Wrap::ClampToEdge, .wrapT = Wrap::ClampToEdge});
}

GpuScene uploadScene(gpu::Context& ctx, const Pipelines& pipelines, const DefaultTextures& defaults,
                     const LoadedScene& scene) {
    GpuScene gpuScene;
    const Material defaultMaterial;  // glTF default: white, metallic 1, roughness 1

    // One material set per (model, material, tangent presence); the default material last.
    struct MaterialKey {
        size_t model;
        int material;
        bool tangents;
        auto operator<=>(const MaterialKey&) const = default;
    };
    std::map<MaterialKey, size_t> setIndex;
    std::vector<std::pair<MaterialKey, const Material*>> materialList;

    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        if (!scene.models[mi].visible) continue;
        const Model& model = scene.models[mi].model;
        for (const Mesh& mesh : model.meshes)
            for (const Primitive& prim : mesh.primitives) {
                const MaterialKey key{mi, prim.material, prim.hasTangents};
                if (setIndex.emplace(key, materialList.size()).second)
                    materialList.emplace_back(key, prim.material >= 0 ? &model.materials[prim.material] : &defaultMaterial);
            }
    }
    const uint32_t setCount = uint32_t(std::max<size_t>(materialList.size(), 1));
    const std::array poolSizes = {
        vk::DescriptorPoolSize{vk::DescriptorType::eUniformBuffer, setCount},
        vk::DescriptorPoolSize{vk::DescriptorType::eCombinedImageSampler, setCount * Bindings::kTextureSlots}};
    gpuScene.pool = ctx.device().createDescriptorPool({.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                       .maxSets = setCount,
                                                       .poolSizeCount = uint32_t(poolSizes.size()),
                                                       .pPoolSizes = poolSizes.data()});

    // Material uniforms, one aligned slice each.
    const vk::DeviceSize align = ctx.physicalDevice().getProperties().limits.minUniformBufferOffsetAlignment;
    const vk::DeviceSize stride = (sizeof(shader::MaterialUniforms) + align - 1) / align * align;
    gpuScene.buffers.push_back(gpu::createHostBuffer(ctx, stride * setCount, vk::BufferUsageFlagBits::eUniformBuffer));
    const gpu::Buffer& uniforms = gpuScene.buffers.back();

    // Textures per (model, image, sRGB) and samplers per (model, sampler).
    std::map<std::tuple<size_t, int, bool>, size_t> textureIndex;
    std::map<std::pair<size_t, int>, size_t> samplerIndex;
    auto textureFor = [&](size_t mi, const TextureSlot& slot, bool srgb) -> std::pair<vk::ImageView, vk::Sampler> {
        if (!slot.present()) return {*defaults.white.view, *defaults.sampler};
        const Model& model = scene.models[mi].model;
        auto [it, fresh] = textureIndex.emplace(std::tuple{mi, slot.image, srgb}, gpuScene.textures.size());
        if (fresh) gpuScene.textures.push_back(uploadTexture(ctx, model.images[slot.image], srgb));
        vk::Sampler sampler = *defaults.sampler;
        if (slot.sampler >= 0) {
            auto [sit, sfresh] = samplerIndex.emplace(std::pair{mi, slot.sampler}, gpuScene.samplers.size());
            if (sfresh) gpuScene.samplers.push_back(createSampler(ctx, model.samplers[slot.sampler]));
            sampler = *gpuScene.samplers[sit->second];
        }
        return {*gpuScene.textures[it->second].view, sampler};
    };

    std::vector<vk::DescriptorSetLayout> layouts(setCount, *pipelines.materialLayout);
    gpuScene.materialSets = ctx.device().allocateDescriptorSets(
        {.descriptorPool = *gpuScene.pool, .descriptorSetCount = setCount, .pSetLayouts = layouts.data()});
    for (size_t i = 0; i < materialList.size(); ++i) {
        const auto& [key, material] = materialList[i];
        const shader::MaterialUniforms u = materialUniforms(*material, key.tangents);
        std::memcpy(static_cast<std::byte*>(uniforms.mapped) + i * stride, &u, sizeof u);
        const TextureSlot* slots[] = {&material->baseColor, &material->metallicRoughness, &material->normal,
                                      &material->occlusion, &material->emissive};
        const bool srgb[] = {true, false, false, false, true};
        std::array<vk::DescriptorImageInfo, Bindings::kTextureSlots> images;
        for (int s = 0; s < 5; ++s) {
            auto [view, sampler] = textureFor(key.model, *slots[s], srgb[s]);
            images[s] = {.sampler = sampler, .imageView = view, .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
        }
        const vk::DescriptorBufferInfo bufferInfo{.buffer = *uniforms.buffer, .offset = i * stride,
                                                  .range = sizeof(shader::MaterialUniforms)};
        const std::array writes = {
            vk::WriteDescriptorSet{.dstSet = *gpuScene.materialSets[i], .dstBinding = Bindings::kMaterialUniforms,
                                   .descriptorCount = 1, .descriptorType = vk::DescriptorType::eUniformBuffer,
                                   .pBufferInfo = &bufferInfo},
            vk::WriteDescriptorSet{.dstSet = *gpuScene.materialSets[i], .dstBinding = Bindings::kMaterialTextures,
                                   .descriptorCount = Bindings::kTextureSlots,
                                   .descriptorType = vk::DescriptorType::eCombinedImageSampler,
                                   .pImageInfo = images.data()}};
        ctx.device().updateDescriptorSets(writes, {});
    }

    // Geometry: one vertex and index buffer per primitive, shared by its instances.
    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        const PlacedModel& placed = scene.models[mi];
        if (!placed.visible) continue;
        std::vector<std::vector<std::pair<size_t, size_t>>> meshBuffers(placed.model.meshes.size());
        for (const MeshInstance& inst : placed.model.instances) {
            const Mesh& mesh = placed.model.meshes[inst.mesh];
            auto& bufs = meshBuffers[inst.mesh];
            if (bufs.empty()) {
                for (const Primitive& prim : mesh.primitives) {
                    gpuScene.buffers.push_back(gpu::createHostBuffer(ctx, bytesOf(prim.vertices), vk::BufferUsageFlagBits::eVertexBuffer));
                    gpuScene.buffers.push_back(gpu::createHostBuffer(ctx, bytesOf(prim.indices), vk::BufferUsageFlagBits::eIndexBuffer));
                    bufs.emplace_back(gpuScene.buffers.size() - 2, gpuScene.buffers.size() - 1);
                }
            }
            const glm::mat4 world = placed.transform * inst.world;
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                const Primitive& prim = mesh.primitives[p];
                if (prim.indices.empty()) continue;
                const Material& mat = prim.material >= 0 ? placed.model.materials[prim.material] : defaultMaterial;
                Draw draw;
                draw.vertices = *gpuScene.buffers[bufs[p].first].buffer;
                draw.indices = *gpuScene.buffers[bufs[p].second].buffer;
                draw.indexCount = uint32_t(prim.indices.size());
                draw.material = *gpuScene.materialSets[setIndex.at({mi, prim.material, prim.hasTangents})];
                draw.constants = {world, normalMatrixFor(world)};
                draw.blend = mat.alphaMode == AlphaMode::Blend;
                draw.doubleSided = mat.doubleSided;
                draw.mirrored = draw.constants.normalMatrix[3][3] < 0.0f;
                draw.center = glm::vec3(world * glm::vec4((prim.boundsMin + prim.boundsMax) * 0.5f, 1.0f));
                gpuScene.draws.push_back(draw);
                gpuScene.triangles += prim.indices.size() / 3;
            }
        }
    }
    std::stable_partition(gpuScene.draws.begin(), gpuScene.draws.end(), [](const Draw& d) { return !d.blend; });
    return gpuScene;
}

}  // namespace pbr
