#include "scene/shadow_views.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace pbr {
namespace {

// Any up vector not parallel to the view direction.
glm::vec3 upFor(glm::vec3 dir) { return std::abs(dir.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1); }

shader::ShadowView perspectiveView(glm::vec3 eye, glm::vec3 dir, glm::vec3 up, float tanHalf, float nearPlane,
                                   float farPlane, int mapSize) {
    const glm::mat4 view = glm::lookAtRH(eye, eye + dir, up);
    const glm::mat4 proj = glm::perspectiveRH_ZO(2.0f * std::atan(tanHalf), 1.0f, nearPlane, farPlane);
    // A texel at view depth w spans 2·w·tanHalf / mapSize world units.
    return {proj * view, glm::vec4(float(shader::kShadowPerspective), 2.0f * tanHalf / float(mapSize), 0, 0)};
}

// Near and far planes of a light at `eye` that must see everything within the bounding sphere.
void depthRange(glm::vec3 eye, glm::vec3 centre, float radius, float& nearPlane, float& farPlane) {
    farPlane = glm::distance(eye, centre) + radius;
    nearPlane = std::max(farPlane * 1e-3f, 1e-4f);  // 32-bit float depth keeps ~1e-4 relative precision here
}

// True when the box lies wholly outside one plane of the clip volume (−w ≤ x, y ≤ w, 0 ≤ z ≤ w).
bool boxOutsideView(const glm::mat4& viewProj, glm::vec3 lo, glm::vec3 hi) {
    std::array<glm::vec4, 8> clip;
    for (int corner = 0; corner < 8; ++corner)
        clip[size_t(corner)] = viewProj * glm::vec4((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y,
                                                    (corner & 4) ? hi.z : lo.z, 1.0f);
    const auto allOutside = [&](auto outside) {
        return std::all_of(clip.begin(), clip.end(), outside);
    };
    return allOutside([](const glm::vec4& c) { return c.x < -c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.x > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y < -c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.y > c.w; }) ||
           allOutside([](const glm::vec4& c) { return c.z < 0.0f; }) ||
           allOutside([](const glm::vec4& c) { return c.z > c.w; });
}

}  // namespace

int shadowLayersOf(const shader::GpuLight& light) {
    if (light.cone.w < 0.0f) return 0;
    const int kind = int(light.positionType.w);
    if (kind == shader::kLightDirectional) return 1;
    if (kind == shader::kLightSpot && light.cone.y >= std::cos(glm::radians(kMaxSingleLayerSpotDeg))) return 1;
    return 6;
}

ShadowPlan planShadowViews(std::vector<shader::GpuLight>& lights, glm::vec3 lo, glm::vec3 hi, int mapSize,
                           float pcfRadius, int maxLayers) {
    ShadowPlan plan;
    const glm::vec3 centre = 0.5f * (lo + hi);
    // A little past the bounds, so that surfaces on the boundary are inside the depth range.
    const float radius = std::max(0.5f * glm::length(hi - lo) * 1.01f, 1e-3f);
    // The cube faces' widening: the PCF taps (radius + 1 texel for the bilinear footprint, + 1 to
    // spare) around a point on a face's edge must fall inside that face.
    const float faceTanHalf = 1.0f + 2.0f * (pcfRadius + 2.0f) / float(mapSize);
    for (shader::GpuLight& light : lights) {
        const int needed = shadowLayersOf(light);
        if (needed == 0) continue;
        if (int(plan.views.size()) + needed > maxLayers) {
            light.cone.w = -1.0f;
            ++plan.unshadowedLights;
            continue;
        }
        light.cone.w = float(plan.views.size());
        const glm::vec3 position(light.positionType);
        const int kind = int(light.positionType.w);
        if (kind == shader::kLightDirectional) {
            const glm::vec3 dir = glm::normalize(glm::vec3(light.directionRange));
            const glm::vec3 eye = centre - dir * (2.0f * radius);
            const glm::mat4 view = glm::lookAtRH(eye, centre, upFor(dir));
            const glm::mat4 proj = glm::orthoRH_ZO(-radius, radius, -radius, radius, radius, 3.0f * radius);
            plan.views.push_back(
                {proj * view, glm::vec4(float(shader::kShadowOrthographic), 2.0f * radius / float(mapSize), 0, 0)});
            continue;
        }
        float nearPlane = 0.0f, farPlane = 0.0f;
        depthRange(position, centre, radius, nearPlane, farPlane);
        if (needed == 1) {  // a spot light's cone, widened like a cube face
            const glm::vec3 dir = glm::normalize(glm::vec3(light.directionRange));
            const float tanOuter = std::tan(std::acos(std::clamp(light.cone.y, -1.0f, 1.0f)));
            const float tanHalf = tanOuter * faceTanHalf;
            plan.views.push_back(perspectiveView(position, dir, upFor(dir), tanHalf, nearPlane, farPlane, mapSize));
            continue;
        }
        static const std::array<glm::vec3, 6> kFaces = {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0),
                                                        glm::vec3(0, -1, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
        for (const glm::vec3& face : kFaces) {
            plan.views.push_back(perspectiveView(position, face, upFor(face), faceTanHalf, nearPlane, farPlane, mapSize));
            shader::ShadowView& view = plan.views.back();
            view.params.z = 1.0f;  // a cube face: the shader picks the face by direction
            // A face that sees none of the scene is never looked up: its depth pass is skipped.
            view.params.w = boxOutsideView(view.viewProj, lo, hi) ? 1.0f : 0.0f;
        }
    }
    return plan;
}

void disableShadows(std::vector<shader::GpuLight>& lights) {
    for (shader::GpuLight& light : lights) light.cone.w = -1.0f;
}

}  // namespace pbr
