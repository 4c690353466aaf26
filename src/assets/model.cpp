#include "assets/model.h"

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace pbr {

glm::mat3 TextureTransform::matrix() const {
    const float c = std::cos(rotation), s = std::sin(rotation);
    // Column-major, as KHR_texture_transform specifies: T * R * S.
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
    const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * sc;
}

glm::mat4 trsMatrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translation);
    m *= glm::mat4_cast(rotation);
    return glm::scale(m, scale);
}

glm::mat4 localMatrix(const Node& node) {
    return node.matrix ? *node.matrix : trsMatrix(node.translation, node.rotation, node.scale);
}

namespace {
void worldBounds(const Model& model, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = glm::vec3(-std::numeric_limits<float>::max());
    for (const MeshInstance& inst : model.instances) {
        if (inst.posedBounds) {  // skinned or morphed: the deformed vertices' box (assets/deform.h)
            lo = glm::min(lo, inst.posedMin);
            hi = glm::max(hi, inst.posedMax);
            continue;
        }
        for (const Primitive& prim : model.meshes[inst.mesh].primitives) {
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 p((corner & 1) ? prim.boundsMax.x : prim.boundsMin.x,
                                  (corner & 2) ? prim.boundsMax.y : prim.boundsMin.y,
                                  (corner & 4) ? prim.boundsMax.z : prim.boundsMin.z);
                const glm::vec3 w = glm::vec3(inst.world * glm::vec4(p, 1.0f));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
        }
    }
}
}  // namespace

glm::vec3 Model::boundsMin() const {
    glm::vec3 lo, hi;
    worldBounds(*this, lo, hi);
    return lo;
}

glm::vec3 Model::boundsMax() const {
    glm::vec3 lo, hi;
    worldBounds(*this, lo, hi);
    return hi;
}

size_t Model::triangleCount() const {
    size_t count = 0;
    for (const MeshInstance& inst : instances)
        for (const Primitive& prim : meshes[inst.mesh].primitives)
            if (prim.topology == Topology::Triangles) count += prim.indices.size() / 3;
    return count;
}

}  // namespace pbr
