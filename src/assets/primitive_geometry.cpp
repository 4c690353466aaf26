#include "assets/primitive_geometry.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>

namespace pbr {

void remapPrimitiveVertices(Primitive& prim, const std::vector<uint32_t>& source) {
    auto remap = [&](auto& values, size_t per) {
        if (values.empty()) return;
        std::remove_reference_t<decltype(values)> out(source.size() * per);
        for (size_t i = 0; i < source.size(); ++i)
            for (size_t k = 0; k < per; ++k) out[i * per + k] = values[source[i] * per + k];
        values = std::move(out);
    };
    remap(prim.vertices, 1);
    remap(prim.skin.joints, size_t(prim.skin.sets));
    remap(prim.skin.weights, size_t(prim.skin.sets));
    for (MorphTarget& t : prim.targets) {
        remap(t.position, 1);
        remap(t.normal, 1);
        remap(t.tangent, 1);
    }
}

void makeFlatShaded(Primitive& prim) {
    prim.indices.resize(prim.indices.size() / 3 * 3);
    remapPrimitiveVertices(prim, prim.indices);
    for (size_t t = 0; t < prim.vertices.size(); t += 3) {
        Vertex* v = &prim.vertices[t];
        glm::vec3 n = glm::cross(v[1].position - v[0].position, v[2].position - v[0].position);
        const float len = glm::length(n);
        n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
        for (int c = 0; c < 3; ++c) v[c].normal = n;
    }
    std::iota(prim.indices.begin(), prim.indices.end(), 0u);
}

void computePrimitiveBounds(Primitive& prim) {
    if (prim.vertices.empty()) return;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Vertex& v : prim.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    prim.boundsMin = lo;
    prim.boundsMax = hi;
}

}  // namespace pbr
