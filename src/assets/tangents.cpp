#include "assets/tangents.h"

#include <algorithm>
#include <cmath>

namespace pbr {
namespace {

// The part of v orthogonal to the unit vector n, normalised; zero if nothing is left.
glm::vec3 orthoNormalised(glm::vec3 v, glm::vec3 n) {
    const glm::vec3 p = v - n * glm::dot(n, v);
    const float len = glm::length(p);
    return len > 1e-20f && std::isfinite(len) ? p / len : glm::vec3(0.0f);
}

glm::vec3 anyPerpendicular(glm::vec3 n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = orthoNormalised(axis, n);
    return glm::dot(t, t) > 0.0f ? t : glm::vec3(1, 0, 0);  // n itself was zero or NaN
}

// Interior angle of the triangle at corner p (MikkTSpace weights each face by it).
float cornerAngle(glm::vec3 p, glm::vec3 next, glm::vec3 prev) {
    const glm::vec3 a = next - p, b = prev - p;
    const float la = glm::length(a), lb = glm::length(b);
    if (la <= 0.0f || lb <= 0.0f) return 0.0f;
    return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
}

}  // namespace

void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices, int uvSet) {
    const size_t n = vertices.size();
    std::vector<glm::vec3> tSum(n, glm::vec3(0.0f)), bSum(n, glm::vec3(0.0f));
    auto uvOf = [uvSet](const Vertex& v) { return uvSet == 1 ? v.uv1 : v.uv0; };

    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t idx[3] = {indices[t], indices[t + 1], indices[t + 2]};
        const Vertex &v0 = vertices[idx[0]], &v1 = vertices[idx[1]], &v2 = vertices[idx[2]];
        const glm::vec3 e1 = v1.position - v0.position, e2 = v2.position - v0.position;
        const glm::vec2 d1 = uvOf(v1) - uvOf(v0), d2 = uvOf(v2) - uvOf(v0);
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;  // degenerate UVs
        const float r = 1.0f / det;
        const glm::vec3 dpdu = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 dpdv = (e2 * d1.x - e1 * d2.x) * r;
        for (int c = 0; c < 3; ++c) {
            const uint32_t i = idx[c];
            const glm::vec3 nrm = vertices[i].normal;
            const float angle = cornerAngle(vertices[i].position, vertices[idx[(c + 1) % 3]].position,
                                            vertices[idx[(c + 2) % 3]].position);
            tSum[i] += orthoNormalised(dpdu, nrm) * angle;
            bSum[i] += orthoNormalised(dpdv, nrm) * angle;
        }
    }

    for (size_t i = 0; i < n; ++i) {
        const glm::vec3 nrm = vertices[i].normal;
        glm::vec3 tan = orthoNormalised(tSum[i], nrm);  // Gram-Schmidt against the normal
        if (glm::dot(tan, tan) == 0.0f) tan = anyPerpendicular(nrm);
        // glTF's V runs down the image, so the bitangent the shader rebuilds, cross(n, t) * w,
        // must point along -dP/dv.
        const float w = glm::dot(glm::cross(nrm, tan), bSum[i]) > 0.0f ? -1.0f : 1.0f;
        vertices[i].tangent = glm::vec4(tan, w);
    }
}

const TextureSlot* tangentSpaceMap(const Material& m) {
    static const TextureSlot kUvSet0;
    if (m.normal.present()) return &m.normal;
    if (m.clearcoat.normalTexture.present()) return &m.clearcoat.normalTexture;
    if (m.anisotropy.texture.present()) return &m.anisotropy.texture;
    if (m.height.texture.present()) return &m.height.texture;
    return m.anisotropy.strength > 0.0f ? &kUvSet0 : nullptr;
}

const TextureSlot* tangentSpaceMap(const Primitive& prim, const std::vector<Material>& materials) {
    if (prim.material >= 0)
        if (const TextureSlot* map = tangentSpaceMap(materials[size_t(prim.material)])) return map;
    for (const std::optional<int>& m : prim.variantMaterials)
        if (m)
            if (const TextureSlot* map = tangentSpaceMap(materials[size_t(*m)])) return map;
    return nullptr;
}

void generateMissingTangents(Model& model) {
    for (Mesh& mesh : model.meshes)
        for (Primitive& prim : mesh.primitives) {
            if (prim.hasTangents || prim.topology != Topology::Triangles) continue;
            if (const TextureSlot* map = tangentSpaceMap(prim, model.materials)) {
                generateTangents(prim.vertices, prim.indices, map->texCoord);
                prim.hasTangents = true;
                for (MorphTarget& t : prim.targets) t.tangent.clear();  // no base for their deltas
            }
        }
}

}  // namespace pbr
