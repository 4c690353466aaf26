// Geometry steps every loader applies to a triangle-list Primitive once its vertices are read:
// flat normals for meshes without any, and object-space bounds. Shared by the glTF and the
// Assimp loaders so both fill a Model the same way.
#pragma once

#include <cstdint>
#include <vector>

#include "assets/model.h"

namespace pbr {

// Replaces the per-vertex data of `prim` (skin influences and morph deltas too) by that of
// vertices `source[i]`.
void remapPrimitiveVertices(Primitive& prim, const std::vector<uint32_t>& source);

// Gives every triangle corner its own vertex and the face's normal (glTF: missing normals mean
// flat shading); a degenerate triangle gets +Z. Indices become 0, 1, 2, ...
void makeFlatShaded(Primitive& prim);

// Primitive::boundsMin/Max over all vertices (left as is when there are none).
void computePrimitiveBounds(Primitive& prim);

}  // namespace pbr
