// glTF meshes → triangle-, line- and point-list Primitives: attribute decoding, strip/fan/loop
// expansion, flat normals when a triangle mesh lacks NORMAL, tangents when a normal map needs
// them, object-space bounds.
#pragma once

#include <vector>

#include "assets/gltf_context.h"
#include "assets/model.h"

namespace pbr::gltf {

// Converts doc.meshes[index]. `materials` are the converted materials (for normal-map checks);
// `variantCount` the file's KHR_materials_variants (each primitive's mappings are read).
// Primitives without POSITION are left out with a line in ctx.warnings; anything malformed
// throws InputError.
Mesh convertMesh(const Context& ctx, size_t index, const std::vector<Material>& materials, size_t variantCount = 0);

// Expands a TRIANGLE_STRIP (mode 5) or TRIANGLE_FAN (mode 6) index sequence to a triangle list,
// in the glTF spec's vertex order (which keeps every strip triangle's winding consistent).
std::vector<uint32_t> expandToTriangleList(const std::vector<uint32_t>& indices, int mode);

// Expands a LINE_STRIP (mode 3) or LINE_LOOP (mode 2) index sequence to a list of segments (index
// pairs): a strip of n indices gives n − 1 segments, a loop also the closing one (last, first).
std::vector<uint32_t> expandToLineList(const std::vector<uint32_t>& indices, int mode);

}  // namespace pbr::gltf
