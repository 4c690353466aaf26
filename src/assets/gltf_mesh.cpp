#include "assets/gltf_mesh.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "assets/gltf_accessor.h"
#include "assets/gltf_deform.h"
#include "assets/gltf_variants.h"
#include "assets/primitive_geometry.h"
#include "assets/tangents.h"

namespace pbr::gltf {
namespace {

std::optional<Primitive> convertPrimitive(const Context& ctx, const tinygltf::Primitive& src, const std::string& where,
                                          const std::vector<Material>& materials, size_t variantCount) {
    const int mode = src.mode == -1 ? TINYGLTF_MODE_TRIANGLES : src.mode;
    if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN)
        fail(ctx, where,
             "unknown primitive mode " + std::to_string(mode) +
                 "; expected 0 (POINTS) to 6 (TRIANGLE_FAN)");
    if (src.material != -1 && !inRange(src.material, materials.size()))
        fail(ctx, where, "material " + std::to_string(src.material) + " out of range (" +
                             std::to_string(materials.size()) + " materials)");
    auto attr = [&](const char* name) {
        auto it = src.attributes.find(name);
        return it == src.attributes.end() ? -1 : it->second;
    };
    if (attr("POSITION") < 0) {
        ctx.warnings->push_back(ctx.file + ": " + where + ": no POSITION attribute, primitive skipped");
        return std::nullopt;
    }

    Primitive prim;
    prim.material = src.material;
    prim.variantMaterials = readVariantMappings(ctx, src, where, variantCount, materials.size());
    const AccessorView pos = viewAccessor(ctx, attr("POSITION"), where, "POSITION", kVec3);
    const size_t vertexCount = pos.count;
    if (vertexCount > std::numeric_limits<uint32_t>::max())
        fail(ctx, where, "more than 2^32 vertices");
    prim.vertices.resize(vertexCount);
    std::vector<Vertex>& verts = prim.vertices;
    forEachElement(pos, [&](size_t i, const float* v) { verts[i].position = {v[0], v[1], v[2]}; });
    // NaN or infinite geometry would render as nothing (or everything) without a word.
    auto requireFinite = [&](int accessor, const char* name, auto value) {
        for (size_t i = 0; i < vertexCount; ++i) {
            const glm::vec3 v = value(verts[i]);
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                fail(ctx, where, "accessor " + std::to_string(accessor) + " (" + name + "): element " +
                                     std::to_string(i) + " is not finite (NaN or infinity)");
        }
    };
    requireFinite(attr("POSITION"), "POSITION", [](const Vertex& vx) { return vx.position; });

    // Reads an optional attribute with `apply(vertex, values, components)`; false when absent.
    auto readAttribute = [&](const char* name, unsigned allowed, auto apply) {
        const int index = attr(name);
        if (index < 0) return false;
        const AccessorView view = viewAccessor(ctx, index, where, name, allowed);
        if (view.count != vertexCount)
            fail(ctx, where, "accessor " + std::to_string(index) + " (" + name + "): count " +
                                 std::to_string(view.count) + " != POSITION count " + std::to_string(vertexCount));
        forEachElement(view, [&](size_t i, const float* v) { apply(verts[i], v, view.components); });
        return true;
    };
    const bool hasNormals = readAttribute("NORMAL", kVec3, [](Vertex& vx, const float* v, int) {
        vx.normal = {v[0], v[1], v[2]};
    });
    if (hasNormals) requireFinite(attr("NORMAL"), "NORMAL", [](const Vertex& vx) { return vx.normal; });
    const bool hasTangents = readAttribute("TANGENT", kVec4, [](Vertex& vx, const float* v, int) {
        vx.tangent = {v[0], v[1], v[2], v[3] < 0.0f ? -1.0f : 1.0f};
    });
    const bool hasUv[2] = {
        readAttribute("TEXCOORD_0", kVec2, [](Vertex& vx, const float* v, int) { vx.uv0 = {v[0], v[1]}; }),
        readAttribute("TEXCOORD_1", kVec2, [](Vertex& vx, const float* v, int) { vx.uv1 = {v[0], v[1]}; })};
    readAttribute("COLOR_0", kVec3 | kVec4, [](Vertex& vx, const float* v, int n) {
        vx.color = {v[0], v[1], v[2], n == 4 ? v[3] : 1.0f};
    });

    if (src.indices >= 0) {
        const AccessorView iv = viewAccessor(ctx, src.indices, where, "indices", kScalar);
        readIndices(ctx, iv, where, prim.indices);
        for (uint32_t i : prim.indices)
            if (i >= vertexCount)
                fail(ctx, where, "accessor " + std::to_string(src.indices) + " (indices): index " +
                                     std::to_string(i) + " >= vertex count " + std::to_string(vertexCount));
    } else {
        prim.indices.resize(vertexCount);
        std::iota(prim.indices.begin(), prim.indices.end(), 0u);
    }
    prim.topology = mode == TINYGLTF_MODE_POINTS       ? Topology::Points
                    : mode <= TINYGLTF_MODE_LINE_STRIP ? Topology::Lines
                                                       : Topology::Triangles;
    if (mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_LINE) {
        const size_t per = mode == TINYGLTF_MODE_LINE ? 2 : 3;
        if (prim.indices.size() % per != 0) {
            ctx.warnings->push_back(
                ctx.file + ": " + where + ": " + std::to_string(prim.indices.size()) +
                (per == 2 ? " LINES" : " TRIANGLES") + " indices is not a multiple of " +
                std::to_string(per) + "; the rest is dropped");
            prim.indices.resize(prim.indices.size() / per * per);
        }
    } else if (mode == TINYGLTF_MODE_LINE_STRIP || mode == TINYGLTF_MODE_LINE_LOOP) {
        prim.indices = expandToLineList(prim.indices, mode);
    } else if (mode != TINYGLTF_MODE_POINTS) {
        prim.indices = expandToTriangleList(prim.indices, mode);
    }

    prim.skin = readInfluences(ctx, src, where, vertexCount);
    prim.targets = readTargets(ctx, src, where, vertexCount);
    const bool triangles = prim.topology == Topology::Triangles;
    // Points and lines without normals are drawn unlit (glTF's "Point and Line Materials");
    // without tangents their normal maps are ignored rather than given generated tangents.
    if (!hasNormals && triangles) makeFlatShaded(prim);
    prim.lit = hasNormals || triangles;
    prim.hasTangents = hasTangents;
    const TextureSlot* map = triangles ? tangentSpaceMap(prim, materials) : nullptr;
    if (!hasTangents && map) {
        const int uvSet = map->texCoord;
        if (!hasUv[uvSet])
            ctx.warnings->push_back(ctx.file + ": " + where + ": normal map uses TEXCOORD_" +
                                    std::to_string(uvSet) + ", which is missing; tangents are arbitrary");
        generateTangents(prim.vertices, prim.indices, uvSet);
        prim.hasTangents = true;
    }
    if (!hasTangents)  // generated (or no) tangents: a target's TANGENT deltas have no base
        for (MorphTarget& t : prim.targets) t.tangent.clear();
    computePrimitiveBounds(prim);
    return prim;
}

}  // namespace

std::vector<uint32_t> expandToTriangleList(const std::vector<uint32_t>& in, int mode) {
    std::vector<uint32_t> out;
    if (in.size() < 3) return out;
    out.reserve((in.size() - 2) * 3);
    for (size_t i = 0; i + 2 < in.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
            out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
        } else if (i % 2 == 0) {
            out.insert(out.end(), {in[i], in[i + 1], in[i + 2]});
        } else {
            out.insert(out.end(), {in[i], in[i + 2], in[i + 1]});  // odd triangles swap to keep winding
        }
    }
    return out;
}

std::vector<uint32_t> expandToLineList(const std::vector<uint32_t>& in, int mode) {
    std::vector<uint32_t> out;
    if (in.size() < 2) return out;
    out.reserve(in.size() * 2);
    for (size_t i = 0; i + 1 < in.size(); ++i) out.insert(out.end(), {in[i], in[i + 1]});
    if (mode == TINYGLTF_MODE_LINE_LOOP) out.insert(out.end(), {in.back(), in.front()});
    return out;
}

Mesh convertMesh(const Context& ctx, size_t index, const std::vector<Material>& materials, size_t variantCount) {
    const tinygltf::Mesh& src = ctx.doc.meshes[index];
    const std::string where = element("meshes", index, src.name);
    Mesh mesh;
    mesh.name = src.name;
    for (size_t p = 0; p < src.primitives.size(); ++p) {
        const std::string at = where + " " + element("primitives", p);
        if (src.primitives[p].targets.size() != src.primitives[0].targets.size())
            fail(ctx, at, std::to_string(src.primitives[p].targets.size()) + " morph targets, primitives[0] has " +
                              std::to_string(src.primitives[0].targets.size()) + " (all primitives of a mesh have the same)");
        std::optional<Primitive> prim = convertPrimitive(ctx, src.primitives[p], at, materials, variantCount);
        if (prim) mesh.primitives.push_back(std::move(*prim));
    }
    const size_t targets = src.primitives.empty() ? 0 : src.primitives[0].targets.size();
    if (!src.weights.empty() && src.weights.size() != targets)
        fail(ctx, where, "weights has " + std::to_string(src.weights.size()) + " numbers for " +
                             std::to_string(targets) + " morph targets");
    mesh.weights.assign(targets, 0.0f);
    for (size_t t = 0; t < src.weights.size(); ++t) {
        mesh.weights[t] = float(src.weights[t]);
        if (!std::isfinite(mesh.weights[t]))
            fail(ctx, where, "weights[" + std::to_string(t) + "] is not a finite 32-bit float");
    }
    return mesh;
}

}  // namespace pbr::gltf
