#include "render/gpu_scene.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <set>

#include "assets/normal_map_texels.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "image/mip_chain.h"
#include "render/material_uniforms.h"
#include "shared/gpu_types.h"

namespace pbr {
namespace {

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

// Scratch memory for texture uploads, reused from one texture to the next: on a CPU driver every
// fresh allocation's pages are faulted in again, which costs more than building the mips. The mips
// are built in the staging buffer itself where its memory is cached for reads (a CPU driver; the
// whole chain is then written once), else in ordinary memory and copied: a GPU's host-visible
// memory may be write-combined, and building mips reads the level above.
class UploadScratchPool {
  public:
    struct Scratch {
        std::vector<uint8_t> chain;  // empty when the staging buffer is read-cached
        gpu::Buffer staging;
        std::span<uint8_t> buildArea(size_t bytes) {
            return chain.empty() ? std::span(static_cast<uint8_t*>(staging.mapped), bytes) : std::span(chain).first(bytes);
        }
    };
    explicit UploadScratchPool(gpu::Context& ctx) : ctx_(ctx) {}
    Scratch acquire(size_t bytes) {
        std::lock_guard lock(mutex_);
        Scratch s;
        if (!free_.empty()) {
            s = std::move(free_.back());
            free_.pop_back();
        }
        if (s.staging.size < bytes) s.staging = gpu::createHostBuffer(ctx_, bytes, vk::BufferUsageFlagBits::eTransferSrc);
        if (!s.staging.hostCached) s.chain.resize(bytes);
        return s;
    }
    void release(Scratch s) {
        std::lock_guard lock(mutex_);
        free_.push_back(std::move(s));
    }

  private:
    gpu::Context& ctx_;
    std::mutex mutex_;
    std::vector<Scratch> free_;
};

// Builds the texture's mip chain on the CPU (image/mip_chain.h) and fills its staging buffer.
// Normal maps are renormalised first: their mips average unit vectors, so the shortening measures
// the normals' spread.
std::vector<vk::DeviceSize> stageTexture(const ImageData& data, TexelEncoding encoding, UploadScratchPool::Scratch& s) {
    const std::vector<size_t> offsets = rgba8MipOffsets(data.width, data.height);
    const std::span<uint8_t> chain = s.buildArea(offsets.back());
    std::copy(data.rgba.begin(), data.rgba.end(), chain.begin());
    if (encoding == TexelEncoding::UnitVector) renormalizeNormalTexels(chain.first(data.rgba.size()));
    buildRgba8Mips(chain, data.width, data.height, encoding == TexelEncoding::Srgb);
    if (!s.chain.empty()) std::memcpy(s.staging.mapped, chain.data(), offsets.back());
    return {offsets.begin(), offsets.end()};
}

gpu::Image createTexture(gpu::Context& ctx, const ImageData& data, TexelEncoding encoding) {
    return gpu::createImage(
        ctx, {.format = encoding == TexelEncoding::Srgb ? vk::Format::eR8G8B8A8Srgb : vk::Format::eR8G8B8A8Unorm,
              .extent = {uint32_t(data.width), uint32_t(data.height)},
              .mipLevels = uint32_t(rgba8MipOffsets(data.width, data.height).size() - 1),
              .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst});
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
    const std::array levels = {std::as_bytes(std::span(pixel))};
    gpu::uploadLevels(ctx, white, levels);
    sampler = createSampler(ctx, Sampler{});
    clampSampler = createSampler(ctx, Sampler{.mipmaps = false, .wrapS = Wrap::ClampToEdge, .wrapT = Wrap::ClampToEdge});
}

std::string gpuModelKey(const ModelDesc& desc) {
    std::string key = desc.builtin.empty() ? "file:" + desc.path.string() : "builtin:" + desc.builtin;
    for (const MaterialOverride& m : desc.materials) {
        std::string part;
        for (const auto& [slotKey, t] : MaterialOverride::textureOverrides(m)) part += "|" + (*t ? (*t)->string() : std::string());
        if (part.find_first_not_of('|') == std::string::npos) continue;  // factors only: same device data
        key += "\n" + (m.name ? "name:" + *m.name : "index:" + std::to_string(m.index.value_or(-1))) + part;
    }
    if (!desc.parallax) key += "\nparallax:off";  // height maps dropped, no tangents made for them
    return key;
}

namespace {

std::shared_ptr<GpuModel> uploadGeometry(gpu::Context& ctx, const Model& model) {
    auto gpuModel = std::make_shared<GpuModel>();
    for (const Mesh& mesh : model.meshes) {
        auto& prims = gpuModel->meshes.emplace_back();
        auto& deform = gpuModel->deform.emplace_back();
        for (const Primitive& prim : mesh.primitives) {
            deform.push_back(prim.indices.empty() ? DeformBuffers{} : uploadDeformBuffers(ctx, prim));
            if (prim.indices.empty()) {
                prims.emplace_back();
                continue;
            }
            prims.emplace_back(gpu::createHostBuffer(ctx, std::as_bytes(std::span(prim.vertices)), vk::BufferUsageFlagBits::eVertexBuffer),
                               gpu::createHostBuffer(ctx, std::as_bytes(std::span(prim.indices)), vk::BufferUsageFlagBits::eIndexBuffer));
        }
    }
    return gpuModel;
}

const Material& materialOf(const Model& model, int index) {
    static const Material defaultMaterial;  // glTF default: white, metallic 1, roughness 1
    return index >= 0 ? model.materials[size_t(index)] : defaultMaterial;
}

}  // namespace

GpuScene uploadScene(gpu::Context& ctx, const Pipelines& pipelines, const DefaultTextures& defaults,
                     const LoadedScene& scene,
                     std::map<std::string, std::shared_ptr<GpuModel>>& modelCache,
                     bool releaseTexels, const BakedOcclusion* occlusion) {
    GpuScene gpuScene;
    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        const std::string key = gpuModelKey(scene.scene.models[mi]);
        auto it = modelCache.find(key);
        if (it == modelCache.end()) it = modelCache.emplace(key, uploadGeometry(ctx, scene.models[mi].model)).first;
        gpuScene.models.push_back(it->second);
    }

    // One material set per (model, material, tangent presence, lit).
    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        if (!scene.models[mi].visible) continue;
        for (const Mesh& mesh : scene.models[mi].model.meshes)
            for (const Primitive& prim : mesh.primitives) {
                const GpuScene::MaterialKey key{mi, prim.material, prim.hasTangents, prim.lit};
                if (gpuScene.materialIndex.emplace(key, gpuScene.materials.size()).second)
                    gpuScene.materials.push_back(key);
            }
    }
    const uint32_t setCount = uint32_t(std::max<size_t>(gpuScene.materials.size(), 1));
    const std::array poolSizes = {
        vk::DescriptorPoolSize{vk::DescriptorType::eUniformBuffer, setCount},
        vk::DescriptorPoolSize{vk::DescriptorType::eCombinedImageSampler, setCount * Bindings::kTextureSlots}};
    gpuScene.pool = ctx.device().createDescriptorPool({.flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet,
                                                       .maxSets = setCount,
                                                       .poolSizeCount = uint32_t(poolSizes.size()),
                                                       .pPoolSizes = poolSizes.data()});

    // Material uniforms, one aligned slice each, rewritten every frame by refreshScene.
    const vk::DeviceSize align = ctx.physicalDevice().getProperties().limits.minUniformBufferOffsetAlignment;
    gpuScene.materialStride = (sizeof(shader::MaterialUniforms) + align - 1) / align * align;
    gpuScene.materialUniforms =
        gpu::createHostBuffer(ctx, gpuScene.materialStride * setCount, vk::BufferUsageFlagBits::eUniformBuffer);

    // Textures per (image, encoding) and samplers per glTF sampler, in the model's shared GpuModel.
    // Missing textures get their mip chains built on all cores; each is uploaded (one submission at
    // a time) as soon as it is built, so that at most one chain per core is held at once.
    struct PendingTexture {
        size_t model;
        int image;
        TexelEncoding encoding;
    };
    std::vector<PendingTexture> pending;
    std::set<std::tuple<const GpuModel*, int, TexelEncoding>> seen;
    for (const GpuScene::MaterialKey& key : gpuScene.materials) {
        for (const auto [slot, encoding] : materialTextures(materialOf(scene.models[key.model].model, key.material))) {
            const GpuModel* gm = gpuScene.models[key.model].get();
            if (slot->present() && !gm->textures.contains({slot->image, encoding}) &&
                seen.insert({gm, slot->image, encoding}).second)
                pending.push_back({key.model, slot->image, encoding});
        }
    }
    auto imageOf = [&](const PendingTexture& t) -> const ImageData& {
        return scene.models[t.model].model.images[size_t(t.image)];
    };
    // Largest first, so that the first scratch buffers fit every later texture.
    std::stable_sort(pending.begin(), pending.end(), [&](const PendingTexture& a, const PendingTexture& b) {
        return imageOf(a).rgba.size() > imageOf(b).rgba.size();
    });
    // Textures still to stage per image (an image may be decoded in two ways): at zero its texels
    // can go, which keeps them from adding to the upload's peak memory.
    std::map<const ImageData*, int> stagesLeft;
    for (const PendingTexture& t : pending) ++stagesLeft[&imageOf(t)];
    UploadScratchPool scratchPool(ctx);
    std::mutex uploading;
    parallelFor(pending.size(), [&](size_t i) {
        const PendingTexture& t = pending[i];
        const ImageData& data = imageOf(t);
        PBR_CHECK(
            data.rgba.size() == size_t(data.width) * size_t(data.height) * 4,
            "uploadScene: the texels of " + data.name + " were released after an earlier upload");
        UploadScratchPool::Scratch scratch = scratchPool.acquire(rgba8MipOffsets(data.width, data.height).back());
        const std::vector<vk::DeviceSize> offsets = stageTexture(data, t.encoding, scratch);
        {
            std::lock_guard lock(uploading);
            if (releaseTexels && --stagesLeft[&data] == 0) std::vector<uint8_t>().swap(data.rgba);
            gpu::Image image = createTexture(ctx, data, t.encoding);
            gpu::copyLevelsToImage(ctx, image, scratch.staging, offsets);
            gpuScene.models[t.model]->textures.emplace(std::pair{t.image, t.encoding}, std::move(image));
            ++gpuScene.textureUploads;
        }
        scratchPool.release(std::move(scratch));
    });
    if (releaseTexels)  // also images whose textures a shared device model already had
        for (size_t mi = 0; mi < scene.models.size(); ++mi) {
            const std::vector<ImageData>& images = scene.models[mi].model.images;
            for (const auto& [key, texture] : gpuScene.models[mi]->textures)
                if (scene.models[mi].visible)
                    std::vector<uint8_t>().swap(images[size_t(key.first)].rgba);
        }
    std::map<const GpuModel*, std::set<std::pair<int, TexelEncoding>>> used;
    auto textureFor = [&](size_t mi, const TextureSlot& slot,
                          TexelEncoding encoding) -> std::pair<vk::ImageView, vk::Sampler> {
        if (!slot.present()) return {*defaults.white.view, *defaults.sampler};
        const Model& model = scene.models[mi].model;
        GpuModel& gm = *gpuScene.models[mi];
        const auto it = gm.textures.find({slot.image, encoding});
        PBR_CHECK(it != gm.textures.end(), "uploadScene: a texture was not uploaded");
        used[&gm].insert({slot.image, encoding});
        vk::Sampler sampler = *defaults.sampler;
        if (slot.sampler >= 0) {
            auto sit = gm.samplers.find(slot.sampler);
            if (sit == gm.samplers.end())
                sit = gm.samplers.emplace(slot.sampler, createSampler(ctx, model.samplers[size_t(slot.sampler)])).first;
            sampler = *sit->second;
        }
        return {*it->second.view, sampler};
    };

    std::vector<vk::DescriptorSetLayout> layouts(setCount, *pipelines.materialLayout);
    gpuScene.materialSets = ctx.device().allocateDescriptorSets(
        {.descriptorPool = *gpuScene.pool, .descriptorSetCount = setCount, .pSetLayouts = layouts.data()});
    for (size_t i = 0; i < gpuScene.materials.size(); ++i) {
        const GpuScene::MaterialKey& key = gpuScene.materials[i];
        const Material& material = materialOf(scene.models[key.model].model, key.material);
        const auto textures = materialTextures(material);
        std::array<vk::DescriptorImageInfo, Bindings::kTextureSlots> images;
        for (size_t s = 0; s < textures.size(); ++s) {
            auto [view, sampler] = textureFor(key.model, *textures[s].slot, textures[s].encoding);
            images[s] = {.sampler = sampler, .imageView = view, .imageLayout = vk::ImageLayout::eShaderReadOnlyOptimal};
        }
        const vk::DescriptorBufferInfo bufferInfo{.buffer = *gpuScene.materialUniforms.buffer,
                                                  .offset = i * gpuScene.materialStride,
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
    for (const auto& [model, textures] : used) gpuScene.textures += textures.size();
    gpuScene.deform.prepare(ctx, pipelines, scene, [&](size_t mi, size_t mesh, size_t prim) -> const DeformBuffers& {
        return gpuScene.models[mi]->deform[mesh][prim];
    });
    size_t maxInstances = 0;  // every visible instance of every primitive, the most a frame draws
    for (const PlacedModel& placed : scene.models)
        for (const MeshInstance& inst : placed.model.instances)
            maxInstances += placed.model.meshes[size_t(inst.mesh)].primitives.size();
    gpuScene.instances = gpu::createHostBuffer(ctx, std::max<size_t>(maxInstances, 1) * sizeof(DrawConstants),
                                               vk::BufferUsageFlagBits::eVertexBuffer);
    refreshScene(gpuScene, scene, occlusion);
    return gpuScene;
}

namespace {

// Whether `next` can be one more instance of the instanced draw `d`: the same primitive, material
// and state, drawn rigidly and not blended (blended draws are sorted one by one each frame).
bool sameInstancedDraw(const Draw& d, const Draw& next) {
    return !d.blend && !next.blend && !d.deformed && !next.deformed && d.vertices == next.vertices &&
           d.indices == next.indices && d.indexCount == next.indexCount && d.material == next.material &&
           d.masked == next.masked && d.doubleSided == next.doubleSided && d.mirrored == next.mirrored &&
           d.topology == next.topology && !d.facingPerVertex && !next.facingPerVertex;
}

// Writes every draw's DrawConstants into the instance buffer and folds runs of draws that differ
// only in them into instanced draws (the order of what is drawn is unchanged).
void mergeInstancedDraws(GpuScene& gpuScene) {
    auto* out = static_cast<DrawConstants*>(gpuScene.instances.mapped);
    PBR_CHECK(gpuScene.draws.size() * sizeof(DrawConstants) <= gpuScene.instances.size,
              "refreshScene: more draws than the instance buffer holds");
    std::vector<Draw> merged;
    for (size_t i = 0; i < gpuScene.draws.size(); ++i) {
        Draw d = gpuScene.draws[i];
        out[i] = d.constants;
        d.instances = *gpuScene.instances.buffer;
        d.firstInstance = uint32_t(i);
        if (!merged.empty() && sameInstancedDraw(merged.back(), d))
            ++merged.back().instanceCount;
        else
            merged.push_back(d);
    }
    for (Draw& d : merged) d.instanceConstants = {out + d.firstInstance, d.instanceCount};
    gpuScene.draws = std::move(merged);
}

}  // namespace

void refreshScene(GpuScene& gpuScene, const LoadedScene& scene, const BakedOcclusion* occlusion) {
    for (size_t i = 0; i < gpuScene.materials.size(); ++i) {
        const GpuScene::MaterialKey& key = gpuScene.materials[i];
        const shader::MaterialUniforms u = materialUniforms(
            materialOf(scene.models[key.model].model, key.material), key.tangents, key.lit);
        std::memcpy(static_cast<std::byte*>(gpuScene.materialUniforms.mapped) + i * gpuScene.materialStride, &u, sizeof u);
    }
    gpuScene.draws.clear();
    gpuScene.deform.begin();
    gpuScene.triangles = 0;
    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        const PlacedModel& placed = scene.models[mi];
        if (!placed.visible) continue;
        const GpuModel& gm = *gpuScene.models[mi];
        for (size_t ii = 0; ii < placed.model.instances.size(); ++ii) {
            const MeshInstance& inst = placed.model.instances[ii];
            const Mesh& mesh = placed.model.meshes[size_t(inst.mesh)];
            const glm::mat4 world = placed.transform * inst.world;
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                const Primitive& prim = mesh.primitives[p];
                if (prim.indices.empty()) continue;
                const Material& mat = materialOf(placed.model, prim.material);
                const auto& buffers = gm.meshes[size_t(inst.mesh)][p];
                Draw draw;
                draw.vertices = *buffers.first.buffer;
                draw.indices = *buffers.second.buffer;
                draw.indexCount = uint32_t(prim.indices.size());
                draw.material = *gpuScene.materialSets[gpuScene.materialIndex.at(
                    {mi, prim.material, prim.hasTangents, prim.lit})];
                draw.constants = {world, normalMatrixFor(world)};
                draw.blend = mat.alphaMode == AlphaMode::Blend;
                draw.materialFeatures = materialFeatures(mat, prim.topology);
                draw.masked = mat.alphaMode == AlphaMode::Mask;
                draw.doubleSided = mat.doubleSided;
                draw.mirrored = draw.constants.normalMatrix[3][3] < 0.0f;
                draw.center = inst.posedBounds  // a deformed mesh's undeformed bounds may be far off
                                  ? glm::vec3(placed.transform * glm::vec4((inst.posedMin + inst.posedMax) * 0.5f, 1.0f))
                                  : glm::vec3(world * glm::vec4((prim.boundsMin + prim.boundsMax) * 0.5f, 1.0f));
                draw.topology = prim.topology;
                draw.deformed = GpuDeform::deforms(inst, prim);
                if (draw.deformed) draw.deform = gpuScene.deform.write({mi, size_t(inst.mesh), p}, inst, prim);
                draw.facingPerVertex =
                    draw.deformed && prim.skin.sets > 0 && prim.topology == Topology::Triangles &&
                    std::any_of(inst.joints.begin(), inst.joints.end(), [](const glm::mat4& j) {
                        return glm::determinant(glm::mat3(j)) < 0.0f;
                    });
                if (draw.facingPerVertex) draw.constants.normalMatrix[3][0] = 1.0f;
                // Baked ambient occlusion: 1 + the instance's first value (exact in a float below
                // 2^24).
                if (const int64_t first = occlusion ? occlusion->firstOf(mi, ii, p) : -1;
                    first >= 0 && first < (1 << 24))
                    draw.constants.normalMatrix[3][1] = float(first + 1);
                gpuScene.draws.push_back(draw);
                if (prim.topology == Topology::Triangles)
                    gpuScene.triangles += prim.indices.size() / 3;
            }
        }
    }
    // Opaque, then transmissive (they see the opaque scene through the backdrop), then blended.
    std::stable_sort(gpuScene.draws.begin(), gpuScene.draws.end(), [](const Draw& a, const Draw& b) {
        const auto rank = [](const Draw& d) { return d.blend ? 2 : d.transmissive() ? 1 : 0; };
        return rank(a) < rank(b);
    });
    mergeInstancedDraws(gpuScene);
}

}  // namespace pbr
