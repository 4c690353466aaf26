#include "assets/deform.h"

#include <limits>

namespace pbr {

std::vector<glm::mat4> nodeWorlds(const std::vector<Node>& nodes,
                                  std::span<const glm::mat4> locals) {
    const size_t count = nodes.size();
    std::vector<glm::mat4> world(count);
    std::vector<char> done(count, 0);
    std::vector<size_t> chain;
    for (size_t i = 0; i < count; ++i) {
        // Walk up to the first finished ancestor (or a root), then down again. The loader has
        // already rejected cycles; the bound keeps a hand-made cyclic model from looping.
        chain.clear();
        for (size_t n = i; !done[n] && chain.size() <= count;) {
            chain.push_back(n);
            const int parent = nodes[n].parent;
            if (parent < 0) break;
            n = size_t(parent);
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const size_t n = *it;
            world[n] = nodes[n].parent < 0 ? locals[n] : world[size_t(nodes[n].parent)] * locals[n];
            done[n] = 1;
        }
    }
    return world;
}

std::vector<glm::mat4> jointMatrices(const Skin& skin, std::span<const glm::mat4> worlds) {
    std::vector<glm::mat4> out(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j)
        out[j] = worlds[size_t(skin.joints[j])] * skin.inverseBind[j];
    return out;
}

DeformedVertex deformVertex(const Primitive& prim, size_t v, std::span<const glm::mat4> joints,
                            std::span<const float> weights) {
    const Vertex& base = prim.vertices[v];
    DeformedVertex out{base.position, base.normal, glm::vec3(base.tangent)};
    for (size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
        const MorphTarget& target = prim.targets[t];
        const float w = weights[t];
        if (!target.position.empty()) out.position += w * target.position[v];
        if (!target.normal.empty()) out.normal += w * target.normal[v];
        if (!target.tangent.empty()) out.tangent += w * target.tangent[v];
    }
    if (prim.skin.sets == 0 || joints.empty()) return out;
    glm::mat4 blend(0.0f);
    bool weighted = false;
    for (int s = 0; s < prim.skin.sets; ++s) {
        const size_t k = v * size_t(prim.skin.sets) + size_t(s);
        for (int c = 0; c < 4; ++c)
            if (prim.skin.weights[k][c] != 0.0f) {
                blend += prim.skin.weights[k][c] * joints[prim.skin.joints[k][c]];
                weighted = true;
            }
    }
    if (!weighted) return out;  // all weights 0: the rest position (the loader warned)
    out.position = glm::vec3(blend * glm::vec4(out.position, 1.0f));
    out.normal = glm::transpose(glm::inverse(glm::mat3(blend))) * out.normal;
    out.tangent = glm::mat3(blend) * out.tangent;
    return out;
}

std::vector<float> morphWeights(const Model& model, int node, const std::vector<float>* animated) {
    const Node& n = model.nodes[size_t(node)];
    if (n.mesh < 0 || model.meshes[size_t(n.mesh)].weights.empty()) return {};
    if (animated && !animated->empty()) return *animated;
    return n.weights.empty() ? model.meshes[size_t(n.mesh)].weights : n.weights;
}

void poseInstances(Model& model, std::span<const glm::mat4> worlds,
                   const std::vector<std::vector<float>>* animatedWeights) {
    for (MeshInstance& inst : model.instances) {
        if (inst.node < 0) continue;
        const size_t node = size_t(inst.node);
        inst.weights =
            morphWeights(model, inst.node, animatedWeights ? &(*animatedWeights)[node] : nullptr);
        if (inst.skin >= 0) {
            inst.world = glm::mat4(1.0f);
            inst.joints = jointMatrices(model.skins[size_t(inst.skin)], worlds);
        } else {
            inst.world = worlds[node] * inst.local;
        }
        inst.posedBounds = false;
        if (!inst.deformed()) continue;
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (const Primitive& prim : model.meshes[size_t(inst.mesh)].primitives)
            for (size_t v = 0; v < prim.vertices.size(); ++v) {
                const glm::vec3 p = glm::vec3(
                    inst.world *
                    glm::vec4(deformVertex(prim, v, inst.joints, inst.weights).position, 1.0f));
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        if (lo.x > hi.x) continue;
        inst.posedBounds = true;
        inst.posedMin = lo;
        inst.posedMax = hi;
    }
}

}  // namespace pbr
