#include "assets/builtin_models.h"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace pbr {

Primitive makeUvSphere(int segments, int rings) {
    Primitive prim;
    const float pi = glm::pi<float>();
    for (int r = 0; r <= rings; ++r) {
        const float v = float(r) / float(rings);
        const float theta = v * pi;  // 0 at +Y (north pole)
        for (int s = 0; s <= segments; ++s) {
            const float u = float(s) / float(segments);
            const float phi = u * 2.0f * pi;
            Vertex vert;
            vert.normal = {std::sin(theta) * std::sin(phi), std::cos(theta),
                           std::sin(theta) * std::cos(phi)};
            vert.position = vert.normal;
            vert.uv0 = {u, v};
            vert.uv1 = vert.uv0;
            // d(position)/d(u), normalised; at the poles fall back to the azimuthal direction.
            vert.tangent = glm::vec4(std::cos(phi), 0.0f, -std::sin(phi), 1.0f);
            prim.vertices.push_back(vert);
        }
    }
    const int stride = segments + 1;
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = r * stride + s, b = a + stride, c = a + 1, d = b + 1;
            if (r != 0) prim.indices.insert(prim.indices.end(), {a, b, c});
            if (r != rings - 1) prim.indices.insert(prim.indices.end(), {c, b, d});
        }
    }
    prim.hasTangents = true;
    prim.boundsMin = glm::vec3(-1.0f);
    prim.boundsMax = glm::vec3(1.0f);
    return prim;
}

Model makeSphereGrid(int rows, int cols, glm::vec3 baseColor, int segments) {
    Model model;
    model.source = "builtin:sphere-grid";
    Mesh mesh;
    mesh.name = "sphere";
    mesh.primitives.push_back(makeUvSphere(segments, segments / 2));
    constexpr float kSpacing = 2.5f;
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
            Material mat;
            mat.name = "m" + std::to_string(row) + "_r" + std::to_string(col);
            mat.baseColorFactor = glm::vec4(baseColor, 1.0f);
            mat.metallicFactor = rows > 1 ? float(row) / float(rows - 1) : 0.0f;
            mat.roughnessFactor = cols > 1 ? float(col) / float(cols - 1) : 0.5f;
            Mesh instanceMesh = mesh;  // one mesh per material keeps the Model simple
            instanceMesh.primitives[0].material = int(model.materials.size());
            model.materials.push_back(mat);
            model.meshes.push_back(std::move(instanceMesh));
            MeshInstance inst;
            inst.mesh = int(model.meshes.size()) - 1;
            inst.nodeName = mat.name;
            inst.world = glm::translate(glm::mat4(1.0f),
                                        glm::vec3((col - (cols - 1) * 0.5f) * kSpacing,
                                                  (row - (rows - 1) * 0.5f) * kSpacing, 0.0f));
            model.instances.push_back(inst);
        }
    }
    return model;
}

Model makeGroundPlane(int cells) {
    Model model;
    model.source = "builtin:plane";
    Primitive prim;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            Vertex vert;
            vert.uv0 = {float(i) / float(cells), float(j) / float(cells)};
            vert.uv1 = vert.uv0;
            vert.position = {vert.uv0.x * 2.0f - 1.0f, 0.0f, vert.uv0.y * 2.0f - 1.0f};
            vert.normal = {0.0f, 1.0f, 0.0f};
            vert.tangent = {1.0f, 0.0f, 0.0f, 1.0f};
            prim.vertices.push_back(vert);
        }
    const uint32_t stride = uint32_t(cells) + 1;
    for (uint32_t j = 0; j < uint32_t(cells); ++j)
        for (uint32_t i = 0; i < uint32_t(cells); ++i) {
            const uint32_t a = j * stride + i, b = a + 1, c = a + stride, d = c + 1;
            prim.indices.insert(prim.indices.end(), {a, c, d, a, d, b});  // counter-clockwise seen from +Y
        }
    prim.hasTangents = true;
    prim.boundsMin = {-1.0f, 0.0f, -1.0f};
    prim.boundsMax = {1.0f, 0.0f, 1.0f};
    prim.material = 0;
    Material mat;
    mat.name = "plane";
    mat.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    mat.metallicFactor = 0.0f;
    mat.roughnessFactor = 0.7f;
    model.materials.push_back(mat);
    Mesh mesh;
    mesh.name = "plane";
    mesh.primitives.push_back(std::move(prim));
    model.meshes.push_back(std::move(mesh));
    MeshInstance inst;
    inst.mesh = 0;
    inst.nodeName = "plane";
    model.instances.push_back(inst);
    return model;
}

std::vector<std::string> builtinModelNames() { return {"sphere-grid", "sphere", "plane"}; }

Model makeBuiltinModel(std::string_view name) {
    if (name == "sphere-grid") return makeSphereGrid(5, 5, glm::vec3(0.8f, 0.1f, 0.1f));
    if (name == "sphere") {
        // Finely tessellated: the GPU-versus-CPU test compares it with the exact sphere.
        Model model = makeSphereGrid(1, 1, glm::vec3(1.0f), 128);
        model.source = "builtin:sphere";
        model.materials[0].metallicFactor = 0.0f;
        model.materials[0].roughnessFactor = 0.5f;
        return model;
    }
    if (name == "plane") return makeGroundPlane(32);
    throw InputError("unknown builtin model '" + std::string(name) + "'");
}

}  // namespace pbr
