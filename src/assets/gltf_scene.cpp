#include "assets/gltf_scene.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "assets/gltf_instancing.h"

namespace pbr::gltf {
namespace {

PunctualLight toLight(const Context& ctx, int index, const glm::mat4& world) {
    const tinygltf::Light& src = ctx.doc.lights[size_t(index)];
    PunctualLight light;
    light.name = src.name;
    if (src.type == "point") light.type = LightType::Point;
    else if (src.type == "directional") light.type = LightType::Directional;
    else if (src.type == "spot") light.type = LightType::Spot;
    else fail(ctx, element("KHR_lights_punctual.lights", size_t(index), src.name),
              "unknown light type \"" + src.type + "\"");
    if (src.color.size() == 3) light.color = {float(src.color[0]), float(src.color[1]), float(src.color[2])};
    light.intensity = float(src.intensity);
    light.range = float(src.range);
    light.innerConeAngle = float(src.spot.innerConeAngle);
    light.outerConeAngle = float(src.spot.outerConeAngle);
    light.position = glm::vec3(world[3]);
    const glm::vec3 dir = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);  // lights shine down -Z
    const float len = glm::length(dir);
    light.direction = len > 0.0f && std::isfinite(len) ? dir / len : glm::vec3(0.0f, 0.0f, -1.0f);
    return light;
}

Camera toCamera(const tinygltf::Camera& src, const glm::mat4& world) {
    Camera cam;
    cam.name = src.name;
    cam.world = world;
    cam.perspective = src.type != "orthographic";
    if (cam.perspective) {
        cam.yfov = float(src.perspective.yfov);
        cam.aspectRatio = float(src.perspective.aspectRatio);
        cam.znear = float(src.perspective.znear);
        cam.zfar = float(src.perspective.zfar);
    } else {
        cam.xmag = float(src.orthographic.xmag);
        cam.ymag = float(src.orthographic.ymag);
        cam.znear = float(src.orthographic.znear);
        cam.zfar = float(src.orthographic.zfar);
    }
    return cam;
}

// The KHR_lights_punctual light a node carries, or -1.
int nodeLight(const Context& ctx, const tinygltf::Node& node, const std::string& where) {
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end() || !ext->second.Has("light")) return -1;
    const tinygltf::Value& v = ext->second.Get("light");
    const int index = v.IsNumber() ? v.GetNumberAsInt() : -1;
    if (!inRange(index, ctx.doc.lights.size()))
        fail(ctx, where, "KHR_lights_punctual light " + std::to_string(index) + " out of range (" +
                             std::to_string(ctx.doc.lights.size()) + " lights)");
    return index;
}

}  // namespace

Node readNode(const Context& ctx, size_t index) {
    const tinygltf::Node& n = ctx.doc.nodes[index];
    const std::string where = element("nodes", index, n.name);
    auto lengthOk = [&](const std::vector<double>& v, size_t want, const char* what) {
        if (!v.empty() && v.size() != want)
            fail(ctx, where, std::string(what) + " must have " + std::to_string(want) + " numbers, has " +
                                 std::to_string(v.size()));
        for (size_t i = 0; i < v.size(); ++i)  // 1e39 is valid JSON, but infinite as a float
            if (!std::isfinite(float(v[i])))
                fail(ctx, where, std::string(what) + "[" + std::to_string(i) + "] = " + std::to_string(v[i]) +
                                     " is not a finite 32-bit float");
        return !v.empty();
    };
    Node node;
    node.name = n.name;
    node.children = n.children;
    node.mesh = n.mesh;
    node.skin = n.skin;
    for (size_t i = 0; i < n.weights.size(); ++i) {
        if (!std::isfinite(float(n.weights[i])))
            fail(ctx, where, "weights[" + std::to_string(i) + "] is not a finite 32-bit float");
        node.weights.push_back(float(n.weights[i]));
    }
    if (lengthOk(n.matrix, 16, "matrix")) {
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = float(n.matrix[size_t(i)]);  // column-major
        node.matrix = m;
        return node;
    }
    if (lengthOk(n.translation, 3, "translation"))
        node.translation = glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
    if (lengthOk(n.rotation, 4, "rotation"))
        node.rotation = glm::normalize(
            glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
    if (lengthOk(n.scale, 3, "scale")) node.scale = glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
    return node;
}

int pickScene(const Context& ctx, const GltfLoadOptions& options) {
    const std::vector<tinygltf::Scene>& scenes = ctx.doc.scenes;
    auto listed = [&] {
        std::string s;
        for (size_t i = 0; i < scenes.size(); ++i) s += (i ? ", " : "") + element("scenes", i, scenes[i].name);
        return scenes.empty() ? std::string("the file has no scenes") : "the file has " + s;
    };
    const std::string asked = " (asked for by the scene file's models[].scene)";
    if (options.sceneIndex) {
        if (*options.sceneIndex >= scenes.size())
            fail(ctx, "scenes", "no scene " + std::to_string(*options.sceneIndex) + ": " + listed() + asked);
        return int(*options.sceneIndex);
    }
    if (!options.sceneName.empty()) {
        for (size_t i = 0; i < scenes.size(); ++i)
            if (scenes[i].name == options.sceneName) return int(i);
        fail(ctx, "scenes", "no scene named \"" + options.sceneName + "\": " + listed() + asked);
    }
    if (ctx.doc.defaultScene >= 0 || !scenes.empty()) {
        const int scene = ctx.doc.defaultScene >= 0 ? ctx.doc.defaultScene : 0;
        if (!inRange(scene, scenes.size()))
            fail(ctx, "scene",
                 "scene " + std::to_string(scene) + " out of range (" + std::to_string(scenes.size()) + " scenes)");
        return scene;
    }
    return -1;
}

void flattenScene(const Context& ctx, int scene, Model& model) {
    const tinygltf::Model& doc = ctx.doc;
    const size_t nodeCount = doc.nodes.size();
    for (size_t i = 0; i < nodeCount; ++i)
        for (int child : doc.nodes[i].children)
            if (!inRange(child, nodeCount))
                fail(ctx, element("nodes", i, doc.nodes[i].name),
                     "child " + std::to_string(child) + " out of range (" + std::to_string(nodeCount) + " nodes)");

    model.nodes.clear();
    for (size_t i = 0; i < nodeCount; ++i) model.nodes.push_back(readNode(ctx, i));
    for (size_t i = 0; i < nodeCount; ++i)
        for (int child : model.nodes[i].children)
            if (model.nodes[size_t(child)].parent < 0) model.nodes[size_t(child)].parent = int(i);

    std::vector<int> roots;
    std::string rootsWhere;
    if (scene >= 0) {
        roots = doc.scenes[size_t(scene)].nodes;
        rootsWhere = element("scenes", size_t(scene), doc.scenes[size_t(scene)].name);
        for (int r : roots)
            if (!inRange(r, nodeCount))
                fail(ctx, rootsWhere, "node " + std::to_string(r) + " out of range (" +
                                          std::to_string(nodeCount) + " nodes)");
    } else {
        std::vector<char> isChild(nodeCount, 0);
        for (const tinygltf::Node& n : doc.nodes)
            for (int child : n.children) isChild[size_t(child)] = 1;
        for (size_t i = 0; i < nodeCount; ++i)
            if (!isChild[i]) roots.push_back(int(i));
        rootsWhere = "root nodes";
    }

    // Iterative depth-first walk: state 0 = unvisited, 1 = on the current path, 2 = done.
    std::vector<char> state(nodeCount, 0);
    struct Frame {
        int node;
        glm::mat4 world;
        size_t nextChild;
    };
    std::vector<Frame> stack;
    for (int root : roots) {
        auto enter = [&](int node, const glm::mat4& parent, const std::string& from) {
            const tinygltf::Node& n = doc.nodes[size_t(node)];
            const std::string where = element("nodes", size_t(node), n.name);
            if (state[size_t(node)] == 1) fail(ctx, from, "node cycle: reaches its ancestor " + where);
            if (state[size_t(node)] == 2) fail(ctx, from, where + " is reached twice (glTF nodes have one parent)");
            state[size_t(node)] = 1;
            const glm::mat4 world = parent * localMatrix(model.nodes[size_t(node)]);
            if (n.mesh >= 0 || n.mesh < -1) {
                if (!inRange(n.mesh, doc.meshes.size()))
                    fail(ctx, where, "mesh " + std::to_string(n.mesh) + " out of range (" +
                                         std::to_string(doc.meshes.size()) + " meshes)");
                // A mirroring world (negative determinant) stays as it is; the renderer flips winding.
                const std::vector<glm::mat4> perInstance = instanceTransforms(ctx, size_t(node));
                if (perInstance.empty()) model.instances.push_back({n.mesh, world, n.name, node});
                for (const glm::mat4& local : perInstance)
                    model.instances.push_back({n.mesh, world * local, n.name, node, local});
            } else if (n.extensions.count("EXT_mesh_gpu_instancing")) {
                ctx.warnings->push_back(ctx.file + ": " + where + ": EXT_mesh_gpu_instancing on a node without a mesh; ignored");
            }
            if (n.camera >= 0 || n.camera < -1) {
                if (!inRange(n.camera, doc.cameras.size()))
                    fail(ctx, where, "camera " + std::to_string(n.camera) + " out of range");
                model.cameras.push_back(toCamera(doc.cameras[size_t(n.camera)], world));
                model.cameras.back().node = node;
            }
            const int light = nodeLight(ctx, n, where);
            if (light >= 0) {
                model.lights.push_back(toLight(ctx, light, world));
                model.lights.back().node = node;
            }
            stack.push_back({node, world, 0});
        };
        enter(root, glm::mat4(1.0f), rootsWhere);
        while (!stack.empty()) {
            Frame& top = stack.back();
            const tinygltf::Node& n = doc.nodes[size_t(top.node)];
            if (top.nextChild == n.children.size()) {
                state[size_t(top.node)] = 2;
                stack.pop_back();
                continue;
            }
            const int child = n.children[top.nextChild++];
            const glm::mat4 parentWorld = top.world;  // enter() may reallocate the stack
            enter(child, parentWorld, element("nodes", size_t(top.node), n.name));
        }
    }
}

}  // namespace pbr::gltf
