#include "occlusion/ambient_occlusion_bake.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "core/parallel_for.h"
#include "occlusion/occlusion_tracer.h"

namespace pbr {

namespace {

const Material* bakeMaterialOf(const Model& model, int index) {
    return index >= 0 && size_t(index) < model.materials.size() ? &model.materials[size_t(index)]
                                                                : nullptr;
}

bool bakeStaticTriangles(const MeshInstance& instance, const Primitive& primitive) {
    return primitive.topology == Topology::Triangles && primitive.indices.size() >= 3 &&
           !(instance.deformed() && primitive.deformable());
}

// FNV-1a over raw bytes: the bake key only needs to change when its inputs do.
void bakeKeyMix(uint64_t& h, const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
}

}  // namespace

bool receivesBakedOcclusion(const Model& model, const MeshInstance& instance,
                            const Primitive& primitive) {
    const Material* material = bakeMaterialOf(model, primitive.material);
    return bakeStaticTriangles(instance, primitive) && !(material && material->occlusion.present());
}

BakedOcclusion bakeAmbientOcclusion(const LoadedScene& scene, int samples, float relativeDistance) {
    const auto started = std::chrono::steady_clock::now();
    BakedOcclusion baked;
    baked.first.resize(scene.models.size());
    glm::vec3 lo, hi;
    if (!sceneBounds(scene, lo, hi)) return baked;
    const float diagonal = glm::length(hi - lo);
    const float start = 1e-4f * diagonal;
    const float maxDistance = relativeDistance * diagonal;

    // Occluders in world space; receivers as (world position, world normal, seed) per vertex.
    std::vector<OccluderMesh> occluders;
    struct Receiver {
        glm::vec3 position, normal;
        uint64_t seed;
    };
    std::vector<Receiver> receivers;
    for (size_t mi = 0; mi < scene.models.size(); ++mi) {
        const PlacedModel& placed = scene.models[mi];
        baked.first[mi].resize(placed.model.instances.size());
        if (!placed.visible) continue;
        for (size_t ii = 0; ii < placed.model.instances.size(); ++ii) {
            const MeshInstance& inst = placed.model.instances[ii];
            const Mesh& mesh = placed.model.meshes[size_t(inst.mesh)];
            const glm::mat4 world = placed.transform * inst.world;
            const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
            baked.first[mi][ii].assign(mesh.primitives.size(), -1);
            for (size_t p = 0; p < mesh.primitives.size(); ++p) {
                const Primitive& prim = mesh.primitives[p];
                if (!bakeStaticTriangles(inst, prim)) continue;
                const Material* material = bakeMaterialOf(placed.model, prim.material);
                if (!material || material->alphaMode != AlphaMode::Blend) {
                    OccluderMesh& occ = occluders.emplace_back();
                    occ.positions.reserve(prim.vertices.size());
                    for (const Vertex& v : prim.vertices)
                        occ.positions.push_back(glm::vec3(world * glm::vec4(v.position, 1.0f)));
                    occ.indices = prim.indices;
                }
                if (!receivesBakedOcclusion(placed.model, inst, prim)) continue;
                baked.first[mi][ii][p] = int64_t(receivers.size());
                uint64_t primitiveSeed = 0xcbf29ce484222325ull;
                const uint64_t ids[3] = {mi, ii, p};
                bakeKeyMix(primitiveSeed, ids, sizeof ids);
                for (size_t vi = 0; vi < prim.vertices.size(); ++vi) {
                    const Vertex& v = prim.vertices[vi];
                    glm::vec3 n = normalMatrix * v.normal;
                    const float length = glm::length(n);
                    n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
                    receivers.push_back(
                        {glm::vec3(world * glm::vec4(v.position, 1.0f)), n, primitiveSeed + vi});
                }
            }
        }
    }
    if (receivers.empty()) return baked;
    const OcclusionTracer tracer(occluders);
    baked.values.resize(receivers.size());
    // Chunks of vertices per task; every vertex's value depends only on its own seed.
    constexpr size_t kChunk = 256;
    parallelFor((receivers.size() + kChunk - 1) / kChunk, [&](size_t chunk) {
        const size_t end = std::min(receivers.size(), (chunk + 1) * kChunk);
        for (size_t i = chunk * kChunk; i < end; ++i) {
            const Receiver& r = receivers[i];
            baked.values[i] = tracer.visibility(r.position + r.normal * start, r.normal, samples,
                                                start, maxDistance, r.seed);
        }
    });
    baked.rays = receivers.size() * size_t(samples);
    baked.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    return baked;
}

uint64_t ambientOcclusionBakeKey(const LoadedScene& scene) {
    uint64_t h = 0xcbf29ce484222325ull;
    bakeKeyMix(h, &scene.contentId, sizeof scene.contentId);
    const RenderSettings& r = scene.scene.render;
    bakeKeyMix(h, &r.ambientOcclusionSamples, sizeof r.ambientOcclusionSamples);
    bakeKeyMix(h, &r.ambientOcclusionDistance, sizeof r.ambientOcclusionDistance);
    for (const PlacedModel& placed : scene.models) {
        bakeKeyMix(h, &placed.visible, sizeof placed.visible);
        bakeKeyMix(h, &placed.transform, sizeof placed.transform);
        for (const MeshInstance& inst : placed.model.instances)
            bakeKeyMix(h, &inst.world, sizeof inst.world);
    }
    return h;
}

}  // namespace pbr
