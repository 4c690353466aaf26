// Skins and morph targets evaluated on the CPU: the joint matrices and morph weights a pose gives
// each mesh instance (which the renderer uploads; the vertex shader deforms with them), the
// deformed vertex itself (the oracle the GPU result is tested against, and the posed bounds).
#pragma once

#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "assets/model.h"

namespace pbr {

// World matrix of every node: parent world × locals[n].
std::vector<glm::mat4> nodeWorlds(const std::vector<Node>& nodes,
                                  std::span<const glm::mat4> locals);

// jointMatrix[j] = world(skin.joints[j]) · skin.inverseBind[j] (glTF 2.0 §3.7.3.3).
std::vector<glm::mat4> jointMatrices(const Skin& skin, std::span<const glm::mat4> worlds);

struct DeformedVertex {
    glm::vec3 position, normal, tangent;  // normal and tangent not normalised (the shader does)
};

// Vertex `v` of `prim` with morph `weights` (missing weights count as 0) and, when the primitive
// is skinned and `joints` is not empty, the skin: p' = Σ w_i J[j_i] · (p + Σ_t w_t Δp_t); the
// normal goes through the inverse transpose of that blend, the tangent through the blend itself.
// The loader has made each vertex's weights sum to 1; a vertex whose weights are all 0 is not
// skinned (its rest position), as in shaders/shared/deform.glsl.
DeformedVertex deformVertex(const Primitive& prim, size_t v, std::span<const glm::mat4> joints,
                            std::span<const float> weights);

// The morph weights node `n` draws its mesh with: `animated` when a channel set them, else the
// node's, else the mesh's defaults (empty when the mesh has no targets).
std::vector<float> morphWeights(const Model& model, int node, const std::vector<float>* animated);

// Re-poses every instance from node world matrices (and per-node animated weights, indexed by
// node, may be null): world = node world · local for rigid instances, identity for skinned ones;
// their joint matrices, morph weights and, for deformed ones, the bounds of the deformed mesh.
void poseInstances(Model& model, std::span<const glm::mat4> worlds,
                   const std::vector<std::vector<float>>* animatedWeights);

}  // namespace pbr
