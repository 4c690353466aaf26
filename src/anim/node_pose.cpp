#include "anim/node_pose.h"

#include <algorithm>
#include <cmath>

#include "assets/deform.h"
#include "core/error.h"

namespace pbr::anim {

NodePose restPose(const Model& model) {
    NodePose pose;
    for (const Node& n : model.nodes) {
        pose.translation.push_back(n.translation);
        pose.rotation.push_back(n.rotation);
        pose.scale.push_back(n.scale);
    }
    pose.weights.resize(model.nodes.size());
    pose.animated.assign(model.nodes.size(), false);
    return pose;
}

void sampleChannel(const AnimationChannel& ch, float time, float* out) {
    const size_t n = size_t(ch.components);
    const bool cubic = ch.interpolation == AnimationInterpolation::CubicSpline;
    const size_t stride = cubic ? 3 * n : n;   // floats per key
    const size_t valueOffset = cubic ? n : 0;  // the value inside a CUBICSPLINE triple
    auto value = [&](size_t key) { return ch.values.data() + key * stride + valueOffset; };
    const bool rotation = ch.path == AnimationPath::Rotation;
    auto finish = [&] {
        if (!rotation) return;
        const float len =
            std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
        if (len > 0.0f)
            for (int c = 0; c < 4; ++c) out[c] /= len;
    };
    const std::vector<float>& t = ch.times;
    if (time <= t.front() || t.size() == 1) {
        std::copy_n(value(0), n, out);
        return finish();
    }
    if (time >= t.back()) {
        std::copy_n(value(t.size() - 1), n, out);
        return finish();
    }
    const size_t k = size_t(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
    const float dt = t[k + 1] - t[k];
    const float s = (time - t[k]) / dt;
    const float* a = value(k);
    const float* b = value(k + 1);
    switch (ch.interpolation) {
        case AnimationInterpolation::Step:
            std::copy_n(a, n, out);
            break;
        case AnimationInterpolation::Linear:
            if (rotation) {
                const glm::quat q = glm::slerp(glm::quat(a[3], a[0], a[1], a[2]),
                                               glm::quat(b[3], b[0], b[1], b[2]), s);
                out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
            } else {
                for (size_t c = 0; c < n; ++c) out[c] = a[c] + (b[c] - a[c]) * s;
            }
            break;
        case AnimationInterpolation::CubicSpline: {
            const float* outTangentA = a + n;  // b_k
            const float* inTangentB = b - n;   // a_{k+1}
            const float s2 = s * s, s3 = s2 * s;
            const float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
                        h11 = s3 - s2;
            for (size_t c = 0; c < n; ++c)
                out[c] =
                    h00 * a[c] + h10 * dt * outTangentA[c] + h01 * b[c] + h11 * dt * inTangentB[c];
            break;
        }
    }
    finish();
}

void applyAnimation(const Animation& animation, float time, NodePose& pose) {
    std::vector<float> value;
    for (const AnimationChannel& ch : animation.channels) {
        const size_t node = size_t(ch.node);
        PBR_CHECK(node < pose.translation.size(), "animation channel node out of range");
        value.resize(size_t(ch.components));
        sampleChannel(ch, time, value.data());
        switch (ch.path) {
            case AnimationPath::Translation:
                pose.translation[node] = {value[0], value[1], value[2]};
                break;
            case AnimationPath::Rotation:
                pose.rotation[node] = glm::quat(value[3], value[0], value[1], value[2]);
                break;
            case AnimationPath::Scale:
                pose.scale[node] = {value[0], value[1], value[2]};
                break;
            case AnimationPath::Weights:
                pose.weights[node] = value;
                break;
        }
        if (ch.path != AnimationPath::Weights) pose.animated[node] = true;
    }
}

std::vector<glm::mat4> worldMatrices(const Model& model, const NodePose& pose) {
    std::vector<glm::mat4> locals(model.nodes.size());
    for (size_t n = 0; n < locals.size(); ++n) {
        const Node& node = model.nodes[n];
        locals[n] = node.matrix && !pose.animated[n]
                        ? *node.matrix
                        : trsMatrix(pose.translation[n], pose.rotation[n], pose.scale[n]);
    }
    return nodeWorlds(model.nodes, locals);
}

void placeByNodes(Model& model, const std::vector<glm::mat4>& worlds, const NodePose* pose) {
    poseInstances(model, worlds, pose ? &pose->weights : nullptr);
    for (Camera& cam : model.cameras)
        if (cam.node >= 0) cam.world = worlds[size_t(cam.node)];
    for (PunctualLight& light : model.lights) {
        if (light.node < 0) continue;
        const glm::mat4& w = worlds[size_t(light.node)];
        light.position = glm::vec3(w[3]);
        const glm::vec3 dir = glm::mat3(w) * glm::vec3(0.0f, 0.0f, -1.0f);  // lights shine down -Z
        const float len = glm::length(dir);
        light.direction =
            len > 0.0f && std::isfinite(len) ? dir / len : glm::vec3(0.0f, 0.0f, -1.0f);
    }
}

}  // namespace pbr::anim
