// Fuzz target: the glTF loader after tinygltf (accessors, sparse data, node graphs, materials,
// textures in data URIs, animations, GLB chunks). Input: one .gltf (JSON) or .glb (by its "glTF"
// magic) file. It is written to a private folder, so the file-access policy confines every read
// (buffers, images) to that folder.
#include <string_view>

#include "assets/gltf_loader.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary =
        size >= 4 && std::string_view(reinterpret_cast<const char*>(data), 4) == "glTF";
    const auto file = pbr::fuzz::writeInput(binary ? "model.glb" : "model.gltf", data, size);
    pbr::fuzz::expectOnlyInputErrors([&] { pbr::loadGltf(file); });
    return 0;
}
