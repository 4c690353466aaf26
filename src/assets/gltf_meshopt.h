// EXT_meshopt_compression: bufferViews whose bytes are meshoptimizer-encoded in another buffer.
// They are decoded (Debian libmeshoptimizer-dev) into the bufferView's own range of its
// (fallback) buffer before anything reads them, so accessors over them are plain accessors.
#pragma once

#include <tiny_gltf.h>

#include <string>

namespace pbr::gltf {

// Restores the fallback buffers rewriteForTinygltf stubbed (zero-filled at their real
// byteLength), then decodes every bufferView with the extension: modes ATTRIBUTES, TRIANGLES and
// INDICES, filters NONE, OCTAHEDRAL, QUATERNION and EXPONENTIAL. Throws InputError
// "<file>: bufferViews[i]: EXT_meshopt_compression: ..." for a buffer or range out of bounds, a
// byteStride or count the mode does not allow, an unknown mode or filter, or data that does not
// decode.
void decodeMeshoptBufferViews(tinygltf::Model& doc, const std::string& file);

}  // namespace pbr::gltf
