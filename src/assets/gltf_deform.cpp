#include "assets/gltf_deform.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "assets/deform.h"
#include "assets/gltf_accessor.h"

namespace pbr::gltf {
namespace {

int attributeIndex(const std::map<std::string, int>& attributes, const std::string& name) {
    const auto it = attributes.find(name);
    return it == attributes.end() ? -1 : it->second;
}

AccessorView viewCounted(const Context& ctx, int index, const std::string& where,
                         const std::string& use, unsigned allowed, size_t vertexCount) {
    const AccessorView view = viewAccessor(ctx, index, where, use, allowed);
    if (view.count != vertexCount)
        fail(ctx, where,
             "accessor " + std::to_string(index) + " (" + use + "): count " +
                 std::to_string(view.count) + " != POSITION count " + std::to_string(vertexCount));
    return view;
}

bool isShortOrByte(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

// The spec asks for weights that sum to 1, but quantized exports (UNSIGNED_BYTE weights) miss
// it slightly: each vertex's weights are divided by their sum, so the blend is affine. A vertex
// whose weights are all 0 keeps them and is drawn unskinned (deformVertex, shared/deform.glsl).
void normalizeSkinWeights(const Context& ctx, const std::string& where, SkinInfluences& skin) {
    const size_t sets = size_t(skin.sets);
    size_t unweighted = 0;
    for (size_t v = 0; v < skin.weights.size() / sets; ++v) {
        float sum = 0.0f;
        for (size_t s = 0; s < sets; ++s)
            sum += glm::dot(skin.weights[v * sets + s], glm::vec4(1.0f));
        if (sum == 0.0f) {
            ++unweighted;
        } else if (sum != 1.0f) {
            for (size_t s = 0; s < sets; ++s) skin.weights[v * sets + s] /= sum;
        }
    }
    if (unweighted > 0)
        ctx.warnings->push_back(
            ctx.file + ": " + where + ": " + std::to_string(unweighted) +
            " vertices have joint weights that sum to 0; they are drawn unskinned (rest position)");
}

}  // namespace

SkinInfluences readInfluences(const Context& ctx, const tinygltf::Primitive& src,
                              const std::string& where, size_t vertexCount) {
    SkinInfluences skin;
    const auto& attrs = src.attributes;
    while (skin.sets < 2 && attributeIndex(attrs, "JOINTS_" + std::to_string(skin.sets)) >= 0)
        ++skin.sets;
    for (int s = 0; s < 2; ++s) {
        const std::string n = std::to_string(s);
        if ((attributeIndex(attrs, "JOINTS_" + n) >= 0) !=
            (attributeIndex(attrs, "WEIGHTS_" + n) >= 0))
            fail(ctx, where, "JOINTS_" + n + " and WEIGHTS_" + n + " must come together");
    }
    if (attributeIndex(attrs, "JOINTS_2") >= 0)
        ctx.warnings->push_back(
            ctx.file + ": " + where +
            ": more than 8 joint influences; JOINTS_2/WEIGHTS_2 and above are ignored");
    if (skin.sets == 0 && attributeIndex(attrs, "JOINTS_1") >= 0)
        fail(ctx, where, "JOINTS_1 without JOINTS_0");
    if (skin.sets == 0) return skin;
    const size_t sets = size_t(skin.sets);
    skin.joints.assign(vertexCount * sets, glm::uvec4(0));
    skin.weights.assign(vertexCount * sets, glm::vec4(0.0f));
    for (size_t s = 0; s < sets; ++s) {
        const std::string jname = "JOINTS_" + std::to_string(s),
                          wname = "WEIGHTS_" + std::to_string(s);
        const int ji = attributeIndex(attrs, jname), wi = attributeIndex(attrs, wname);
        const AccessorView joints = viewCounted(ctx, ji, where, jname, kVec4, vertexCount);
        if (!isShortOrByte(joints.componentType) || joints.normalized)
            fail(ctx, where,
                 "accessor " + std::to_string(ji) + " (" + jname +
                     "): componentType must be UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized");
        const AccessorView weights = viewCounted(ctx, wi, where, wname, kVec4, vertexCount);
        const bool floatWeights = weights.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        if (!floatWeights && !(isShortOrByte(weights.componentType) && weights.normalized))
            fail(ctx, where,
                 "accessor " + std::to_string(wi) + " (" + wname +
                     "): componentType must be FLOAT, or UNSIGNED_BYTE/UNSIGNED_SHORT normalized");
        forEachElement(joints, [&](size_t i, const float* v) {
            skin.joints[i * sets + s] =
                glm::uvec4(uint32_t(v[0]), uint32_t(v[1]), uint32_t(v[2]), uint32_t(v[3]));
        });
        forEachElement(weights, [&](size_t i, const float* v) {
            const glm::vec4 w(v[0], v[1], v[2], v[3]);
            for (int c = 0; c < 4; ++c)
                if (!std::isfinite(w[c]) || w[c] < 0.0f)
                    fail(ctx, where,
                         "accessor " + std::to_string(wi) + " (" + wname + "): element " +
                             std::to_string(i) + " has a negative or non-finite weight");
            skin.weights[i * sets + s] = w;
        });
    }
    normalizeSkinWeights(ctx, where, skin);
    for (size_t k = 0; k < skin.joints.size(); ++k)
        for (int c = 0; c < 4; ++c) {
            if (skin.weights[k][c] == 0.0f)
                skin.joints[k][c] = 0;  // never read, but keep it in range
            skin.maxJoint = std::max(skin.maxJoint, skin.joints[k][c]);
        }
    return skin;
}

std::vector<MorphTarget> readTargets(const Context& ctx, const tinygltf::Primitive& src,
                                     const std::string& where, size_t vertexCount) {
    // Targets may share accessors, so a small file could ask for targets × vertices of deltas
    // far beyond its own size: cap them (3 × 2^26 vec3 is 2.25 GiB).
    constexpr size_t kMaxDeltas = size_t(1) << 26;
    if (!src.targets.empty() && vertexCount > kMaxDeltas / src.targets.size())
        fail(ctx, where,
             std::to_string(src.targets.size()) + " morph targets of " +
                 std::to_string(vertexCount) + " vertices exceed the limit of " +
                 std::to_string(kMaxDeltas) + " deltas per attribute");
    std::vector<MorphTarget> targets(src.targets.size());
    for (size_t t = 0; t < src.targets.size(); ++t) {
        const std::string at = where + " targets[" + std::to_string(t) + "]";
        auto read = [&](const char* name, std::vector<glm::vec3>& out) {
            const int index = attributeIndex(src.targets[t], name);
            if (index < 0) return;
            const AccessorView view = viewCounted(ctx, index, at, name, kVec3, vertexCount);
            out.resize(vertexCount);
            forEachElement(view, [&](size_t i, const float* v) {
                if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
                    fail(ctx, at,
                         "accessor " + std::to_string(index) + " (" + name + "): element " +
                             std::to_string(i) + " is not finite (NaN or infinity)");
                out[i] = {v[0], v[1], v[2]};
            });
        };
        read("POSITION", targets[t].position);
        read("NORMAL", targets[t].normal);
        read("TANGENT", targets[t].tangent);
    }
    return targets;
}

void convertSkins(const Context& ctx, Model& model) {
    const size_t nodeCount = ctx.doc.nodes.size();
    for (size_t i = 0; i < ctx.doc.skins.size(); ++i) {
        const tinygltf::Skin& src = ctx.doc.skins[i];
        const std::string where = element("skins", i, src.name);
        Skin skin;
        skin.name = src.name;
        if (src.joints.empty())
            fail(ctx, where, "joints is empty (a skin needs at least one joint)");
        std::set<int> seen;
        for (size_t j = 0; j < src.joints.size(); ++j) {
            const int node = src.joints[j];
            if (!inRange(node, nodeCount))
                fail(ctx, where,
                     "joints[" + std::to_string(j) + "] = node " + std::to_string(node) +
                         " out of range (" + std::to_string(nodeCount) + " nodes)");
            if (!seen.insert(node).second)
                fail(ctx, where,
                     "joints[" + std::to_string(j) + "]: node " + std::to_string(node) +
                         " is listed twice");
        }
        skin.joints = src.joints;
        if (src.skeleton != -1 && !inRange(src.skeleton, nodeCount))
            fail(ctx, where,
                 "skeleton " + std::to_string(src.skeleton) + " out of range (" +
                     std::to_string(nodeCount) + " nodes)");
        skin.skeleton = src.skeleton;
        skin.inverseBind.assign(src.joints.size(), glm::mat4(1.0f));
        if (src.inverseBindMatrices >= 0) {
            const AccessorView view =
                viewAccessor(ctx, src.inverseBindMatrices, where, "inverseBindMatrices", kMat4);
            const std::string what =
                "accessor " + std::to_string(src.inverseBindMatrices) + " (inverseBindMatrices)";
            if (view.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                fail(ctx, where, what + ": componentType must be FLOAT");
            if (view.count < src.joints.size())
                fail(ctx, where,
                     what + ": " + std::to_string(view.count) + " matrices for " +
                         std::to_string(src.joints.size()) + " joints");
            forEachElement(view, [&](size_t m, const float* v) {
                if (m >= skin.inverseBind.size()) return;
                for (int c = 0; c < 16; ++c) {
                    if (!std::isfinite(v[c]))
                        fail(ctx, where,
                             what + ": element " + std::to_string(m) + " is not finite");
                    skin.inverseBind[m][c / 4][c % 4] = v[c];  // column-major, as glTF stores them
                }
            });
        }
        model.skins.push_back(std::move(skin));
    }
}

void bindDeformers(const Context& ctx, Model& model) {
    std::set<int> warned;
    for (MeshInstance& inst : model.instances) {
        if (inst.node < 0) continue;
        const Node& node = model.nodes[size_t(inst.node)];
        const Mesh& mesh = model.meshes[size_t(inst.mesh)];
        const std::string where = element("nodes", size_t(inst.node), node.name);
        if (!node.weights.empty() && node.weights.size() != mesh.weights.size())
            fail(ctx, where,
                 "weights has " + std::to_string(node.weights.size()) + " numbers, mesh " +
                     std::to_string(node.mesh) + " has " + std::to_string(mesh.weights.size()) +
                     " morph targets");
        if (node.skin < 0) continue;
        if (!inRange(node.skin, model.skins.size()))
            fail(ctx, where,
                 "skin " + std::to_string(node.skin) + " out of range (" +
                     std::to_string(model.skins.size()) + " skins)");
        const Skin& skin = model.skins[size_t(node.skin)];
        const bool skinned = std::any_of(mesh.primitives.begin(), mesh.primitives.end(),
                                         [](const Primitive& p) { return p.skin.sets > 0; });
        if (!skinned) {
            if (warned.insert(inst.node).second)
                ctx.warnings->push_back(ctx.file + ": " + where + ": skin " +
                                        std::to_string(node.skin) +
                                        " on a mesh without JOINTS_0; drawn without skinning");
            continue;
        }
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const Primitive& prim = mesh.primitives[p];
            if (prim.skin.sets > 0 && prim.skin.maxJoint >= skin.joints.size())
                fail(ctx, where,
                     "mesh " + std::to_string(node.mesh) + " primitives[" + std::to_string(p) +
                         "]: JOINTS index " + std::to_string(prim.skin.maxJoint) +
                         " out of range of skin " + std::to_string(node.skin) + "'s " +
                         std::to_string(skin.joints.size()) + " joints");
        }
        inst.skin = node.skin;
    }
    for (size_t a = 0; a < model.animations.size(); ++a)
        for (size_t c = 0; c < model.animations[a].channels.size(); ++c) {
            const AnimationChannel& ch = model.animations[a].channels[c];
            if (ch.path != AnimationPath::Weights) continue;
            const Node& node = model.nodes[size_t(ch.node)];
            const size_t targets = inRange(node.mesh, model.meshes.size())
                                       ? model.meshes[size_t(node.mesh)].weights.size()
                                       : 0;
            if (size_t(ch.components) != targets)
                fail(ctx,
                     element("animations", a, model.animations[a].name) + ".channels[" +
                         std::to_string(c) + "]",
                     "animates " + std::to_string(ch.components) + " weights of node " +
                         std::to_string(ch.node) + ", whose mesh has " + std::to_string(targets) +
                         " morph targets");
        }
    std::vector<glm::mat4> locals;
    for (const Node& n : model.nodes) locals.push_back(localMatrix(n));
    poseInstances(model, nodeWorlds(model.nodes, locals), nullptr);
}

}  // namespace pbr::gltf
