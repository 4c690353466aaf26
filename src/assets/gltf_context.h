// Shared state of one glTF load: the parsed tinygltf document, the file name used in error
// messages, and helpers that turn glTF element paths into InputErrors. Internal to assets/.
#pragma once

#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "assets/decoded_image_cache.h"
#include "core/error.h"

namespace pbr::gltf {

struct Context {
    const tinygltf::Model& doc;
    std::string file;                    // as given by the caller, prefixes every message
    std::vector<std::string>* warnings;  // Model::warnings
    const DecodedImageCache* imageCache = nullptr;  // decoded texels kept across processes; may be null
};

// "meshes[0] \"helmet\"" style element names (the name part only when the element has one).
std::string element(const char* array, size_t index, const std::string& name = {});

// Throws InputError("<file>: <where>", what).
[[noreturn]] void fail(const Context& ctx, const std::string& where, const std::string& what);

// True when `index` addresses an element of an array of `size`.
inline bool inRange(int index, size_t size) { return index >= 0 && size_t(index) < size; }

// Numbers of a tinygltf JSON value with a fallback when absent or of the wrong type.
double numberOr(const tinygltf::Value& object, const char* key, double fallback);

}  // namespace pbr::gltf
