// glTF skins and morph targets → SkinInfluences / MorphTarget per primitive and Model::skins,
// validated (accessor types, counts, joint indices against the skin that draws them).
#pragma once

#include <string>
#include <vector>

#include "assets/gltf_context.h"
#include "assets/model.h"

namespace pbr::gltf {

// JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1 of `src` (up to 8 influences; JOINTS_2 and above are
// ignored with a warning). JOINTS must be UNSIGNED_BYTE/SHORT VEC4, WEIGHTS FLOAT or normalized
// UNSIGNED_BYTE/SHORT VEC4, each with `vertexCount` elements. Zero-weight joints become 0.
SkinInfluences readInfluences(const Context& ctx, const tinygltf::Primitive& src,
                              const std::string& where, size_t vertexCount);

// The POSITION/NORMAL/TANGENT deltas of each of src.targets (VEC3, `vertexCount` elements; other
// target attributes are ignored).
std::vector<MorphTarget> readTargets(const Context& ctx, const tinygltf::Primitive& src,
                                     const std::string& where, size_t vertexCount);

// doc.skins → model.skins: joints range-checked and unique, inverseBindMatrices a float MAT4
// accessor with at least one element per joint (identity when absent), skeleton range-checked.
void convertSkins(const Context& ctx, Model& model);

// After flattenScene and convertSkins: gives each instance its node's skin (a node whose mesh
// has no JOINTS_0 is drawn rigidly, with a warning), checks every primitive's joint indices
// against that skin and node/mesh weight counts against the targets, checks `weights` animation
// channels against their node's targets, and poses the instances at the file's rest pose.
void bindDeformers(const Context& ctx, Model& model);

}  // namespace pbr::gltf
