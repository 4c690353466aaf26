#include "scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace pbr {

namespace {

glm::mat4 vulkanPerspective(float fovY, float aspect, float nearPlane, float farPlane) {
    glm::mat4 p = glm::perspectiveRH_ZO(fovY, aspect, nearPlane, farPlane);
    p[1][1] *= -1.0f;  // Vulkan clip space has +y down
    return p;
}

// Near/far planes that enclose the scene's bounding sphere as seen from `eye`.
void fitDepthRange(const LoadedScene& scene, glm::vec3 eye, float& nearPlane, float& farPlane) {
    glm::vec3 lo, hi;
    if (!sceneBounds(scene, lo, hi)) {
        nearPlane = 0.1f;
        farPlane = 100.0f;
        return;
    }
    const glm::vec3 center = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    const float distance = glm::length(center - eye);
    farPlane = distance + radius * 1.5f;
    nearPlane = std::max(distance - radius * 1.5f, farPlane * 1e-4f);
}

CameraMatrices fromGltfCamera(const LoadedScene& scene, float aspect) {
    const CameraDesc& desc = scene.scene.camera;
    if (desc.model < 0 || size_t(desc.model) >= scene.models.size())
        throw InputError("camera.model", "model " + std::to_string(desc.model) + " does not exist");
    const PlacedModel& placed = scene.models[desc.model];
    const std::vector<Camera>& cams = placed.model.cameras;
    const Camera* cam = nullptr;
    if (desc.gltfName) {
        for (const Camera& c : cams)
            if (c.name == *desc.gltfName) cam = &c;
    } else if (desc.gltfIndex && *desc.gltfIndex >= 0 && size_t(*desc.gltfIndex) < cams.size()) {
        cam = &cams[*desc.gltfIndex];
    }
    if (!cam) {
        std::string names;
        for (size_t i = 0; i < cams.size(); ++i) names += (i ? ", " : "") + std::to_string(i) + " '" + cams[i].name + "'";
        throw InputError("camera.gltf", "no such camera in " + placed.model.source.string() +
                                            (cams.empty() ? " (it has no cameras)" : "; cameras: " + names));
    }
    const glm::mat4 world = placed.transform * cam->world;
    CameraMatrices m;
    m.view = glm::inverse(world);
    m.position = glm::vec3(world[3]);
    m.nearPlane = std::max(cam->znear, 1e-4f);
    m.farPlane = cam->zfar > 0.0f ? cam->zfar : m.nearPlane * 1e5f;
    if (cam->perspective) {
        m.projection = vulkanPerspective(cam->yfov, aspect, m.nearPlane, m.farPlane);
    } else {
        m.projection = glm::orthoRH_ZO(-cam->ymag * aspect, cam->ymag * aspect, -cam->ymag, cam->ymag,
                                       m.nearPlane, m.farPlane);
        m.projection[1][1] *= -1.0f;
    }
    return m;
}

struct LookAt {
    glm::vec3 eye, target, up;
};

// Automatic framing: look at the bounding sphere from +Z, raised 15°, at the distance that fits
// it (or camera.fill of it, or camera.distance) — documented in docs/scene-format.md. The sphere
// is the scene's framing bounds when set (an animation's, over all its frames), else the visible
// models' bounds. camera.orbit turns the result about the target afterwards.
LookAt autoFraming(const LoadedScene& scene, const CameraDesc& desc, float aspect) {
    glm::vec3 lo, hi;
    if (scene.framing) lo = scene.framing->lo, hi = scene.framing->hi;
    else if (!sceneBounds(scene, lo, hi)) lo = hi = glm::vec3(0.0f);
    LookAt v;
    v.target = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    const float fovY = glm::radians(desc.fovDeg);
    const float fovMin = std::min(fovY, 2.0f * std::atan(std::tan(fovY * 0.5f) * aspect));
    const float fits = radius / std::sin(fovMin * 0.5f);  // the sphere touches the frame
    const float distance = desc.distance ? *desc.distance
                           : desc.fill   ? fits / *desc.fill
                                         : fits * 1.05f;
    const float elevation = glm::radians(15.0f);
    v.eye = v.target + distance * glm::vec3(0.0f, std::sin(elevation), std::cos(elevation));
    v.up = {0.0f, 1.0f, 0.0f};
    return v;
}

}  // namespace

CameraMatrices computeCamera(const LoadedScene& scene, float aspect) {
    const CameraDesc& desc = scene.scene.camera;
    if (desc.mode == CameraMode::Gltf) return fromGltfCamera(scene, aspect);

    CameraMatrices m;
    const float fovY = glm::radians(desc.fovDeg);
    glm::vec3 eye = desc.position, target = desc.target, up = desc.up;
    if (desc.mode == CameraMode::Auto) {
        const LookAt framing = autoFraming(scene, desc, aspect);
        eye = framing.eye, target = framing.target, up = framing.up;
    }
    if (desc.orbitDeg != 0.0f)  // about the target, around `up`: +90° takes an eye on +Z to +X
        eye = target + glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(desc.orbitDeg), glm::normalize(up)) *
                                 glm::vec4(eye - target, 0.0f));
    m.position = eye;
    m.view = glm::lookAtRH(eye, target, up);
    fitDepthRange(scene, eye, m.nearPlane, m.farPlane);
    if (desc.nearPlane > 0.0f) m.nearPlane = desc.nearPlane;
    if (desc.farPlane > 0.0f) m.farPlane = desc.farPlane;
    m.projection = vulkanPerspective(fovY, aspect, m.nearPlane, m.farPlane);
    return m;
}

std::optional<CameraDesc> resolvedLookAt(const LoadedScene& scene, float aspect) {
    const CameraDesc& desc = scene.scene.camera;
    CameraDesc out;
    out.mode = CameraMode::LookAt;
    if (desc.mode == CameraMode::LookAt) return desc;
    if (desc.mode == CameraMode::Auto) {
        const LookAt v = autoFraming(scene, desc, aspect);
        out.position = v.eye, out.target = v.target, out.up = v.up;
        out.fovDeg = desc.fovDeg, out.nearPlane = desc.nearPlane, out.farPlane = desc.farPlane;
        out.orbitDeg = desc.orbitDeg;  // stays a separate field, as for a look-at camera
        return out;
    }
    const CameraMatrices m = fromGltfCamera(scene, aspect);  // validates the camera reference
    const PlacedModel& placed = scene.models[size_t(desc.model)];
    const Camera* cam = nullptr;
    for (size_t i = 0; i < placed.model.cameras.size() && !cam; ++i)
        if (desc.gltfName ? placed.model.cameras[i].name == *desc.gltfName
                          : int(i) == desc.gltfIndex.value_or(0))
            cam = &placed.model.cameras[i];
    if (!cam || !cam->perspective) return std::nullopt;
    const glm::mat4 world = placed.transform * cam->world;
    const glm::vec3 forward = -glm::normalize(glm::vec3(world[2]));
    glm::vec3 lo, hi;
    float along = 1.0f;  // target distance: the scene centre's depth, when it is in front
    if (sceneBounds(scene, lo, hi))
        along = std::max(glm::dot((lo + hi) * 0.5f - m.position, forward), 1e-3f);
    out.position = m.position;
    out.target = m.position + forward * along;
    out.up = glm::normalize(glm::vec3(world[1]));
    out.fovDeg = glm::degrees(cam->yfov);
    out.nearPlane = m.nearPlane;
    out.farPlane = m.farPlane;
    return out;
}

}  // namespace pbr
