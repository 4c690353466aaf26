// A glTF model's node graph evaluated at a time: local TRS per node (rest pose, then animation
// channels), world matrices, and the model's instances, cameras and lights placed by them.
// Skinned and morphed instances get their joint matrices and morph weights from the same pose.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "assets/model.h"

namespace pbr::anim {

struct NodePose {
    std::vector<glm::vec3> translation;
    std::vector<glm::quat> rotation;
    std::vector<glm::vec3> scale;
    std::vector<std::vector<float>> weights;  // morph-target weights, when a channel sets them
    std::vector<bool> animated;  // TRS changed from the file's (matrix nodes never are)
};

// The file's own pose.
NodePose restPose(const Model& model);

// Samples `channel` at `time` (seconds, clamped to its keys) into `out` (channel.components
// floats): STEP, LINEAR (rotations by shortest-path slerp) or CUBICSPLINE (Hermite with the file's
// tangents scaled by the key interval); rotations come out normalised.
void sampleChannel(const AnimationChannel& channel, float time, float* out);

// Applies every channel of `animation` at `time` to `pose`.
void applyAnimation(const Animation& animation, float time, NodePose& pose);

// World matrix of every node: parent world × local (matrix nodes keep their matrix).
std::vector<glm::mat4> worldMatrices(const Model& model, const NodePose& pose);

// Re-places the model's mesh instances, cameras and KHR lights by their nodes' world matrices,
// and re-poses skinned and morphed instances (joint matrices, weights: `pose`'s animated weights
// when given, else the node's or mesh's; assets/deform.h).
void placeByNodes(Model& model, const std::vector<glm::mat4>& worlds, const NodePose* pose = nullptr);

}  // namespace pbr::anim
