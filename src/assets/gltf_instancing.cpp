#include "assets/gltf_instancing.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <optional>

#include "assets/gltf_accessor.h"
#include "assets/model.h"

namespace pbr::gltf {
namespace {

constexpr const char* kInstancing = "EXT_mesh_gpu_instancing";

struct Attribute {
    const char* name;
    unsigned components;
    bool integerAllowed;  // normalized BYTE / SHORT (ROTATION only)
};

}  // namespace

std::vector<glm::mat4> instanceTransforms(const Context& ctx, size_t index) {
    const tinygltf::Node& node = ctx.doc.nodes[index];
    const auto ext = node.extensions.find(kInstancing);
    if (ext == node.extensions.end()) return {};
    const std::string where = element("nodes", index, node.name) + ": " + kInstancing;
    const tinygltf::Value& attributes = ext->second.Get("attributes");
    if (!attributes.IsObject()) fail(ctx, where, "attributes must be an object");

    std::optional<size_t> count;
    std::string countFrom;
    std::vector<glm::vec3> translation, scale;
    std::vector<glm::quat> rotation;
    for (const Attribute& a :
         {Attribute{"TRANSLATION", kVec3, false}, Attribute{"ROTATION", kVec4, true},
          Attribute{"SCALE", kVec3, false}}) {
        if (!attributes.Has(a.name)) continue;
        const tinygltf::Value& v = attributes.Get(a.name);
        const int accessor = v.IsInt() ? v.Get<int>() : -1;
        const AccessorView view = viewAccessor(ctx, accessor, where, a.name, a.components);
        const std::string what = "accessor " + std::to_string(accessor) + " (" + a.name + ")";
        const bool isFloat = view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
        const bool normalizedInteger = (view.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                                        view.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) &&
                                       view.normalized;
        if (!isFloat && !(a.integerAllowed && normalizedInteger))
            fail(ctx, where,
                 what + ": component type " + std::to_string(view.componentType) +
                     ", expected FLOAT" + (a.integerAllowed ? " or normalized BYTE/SHORT" : ""));
        if (count && view.count != *count)
            fail(ctx, where,
                 what + ": count " + std::to_string(view.count) + " != " + countFrom + " count " +
                     std::to_string(*count) + " (one element per instance)");
        count = view.count;
        countFrom = a.name;
        bool finite = true;
        forEachElement(view, [&](size_t i, const float* e) {
            for (unsigned c = 0; c < (a.components == kVec4 ? 4u : 3u); ++c)
                finite = finite && std::isfinite(e[c]);
            if (a.components == kVec4) {
                rotation.resize(view.count, glm::quat(1, 0, 0, 0));
                rotation[i] = glm::quat(e[3], e[0], e[1], e[2]);  // glTF stores x, y, z, w
            } else {
                std::vector<glm::vec3>& out = std::string(a.name) == "SCALE" ? scale : translation;
                out.resize(view.count, glm::vec3(std::string(a.name) == "SCALE" ? 1.0f : 0.0f));
                out[i] = {e[0], e[1], e[2]};
            }
        });
        if (!finite) fail(ctx, where, what + ": a value is not finite (NaN or infinity)");
    }
    if (!count) fail(ctx, where, "no TRANSLATION, ROTATION or SCALE attribute");
    std::vector<glm::mat4> transforms(*count);
    for (size_t i = 0; i < *count; ++i) {
        Node trs;  // the same T·R·S composition as a node's
        if (!translation.empty()) trs.translation = translation[i];
        if (!rotation.empty()) {
            if (glm::length(rotation[i]) == 0.0f)
                fail(ctx, where,
                     "ROTATION element " + std::to_string(i) + " is (0, 0, 0, 0), not a rotation");
            trs.rotation = glm::normalize(rotation[i]);
        }
        if (!scale.empty()) trs.scale = scale[i];
        transforms[i] = localMatrix(trs);
    }
    return transforms;
}

}  // namespace pbr::gltf
