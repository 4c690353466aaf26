#include "assets/gltf_requirements.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

namespace pbr::gltf {
namespace {

// The JSON text of a .gltf, or of the first (JSON) chunk of a GLB; empty when there is none.
std::string documentText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return bytes;
    // GLB: 12-byte header, then chunk 0 = {uint32 length, uint32 type "JSON", data}.
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (bytes.compare(16, 4, "JSON") != 0 || length > bytes.size() - 20) return {};
    return bytes.substr(20, length);
}

}  // namespace

std::vector<std::string> declaredRequiredExtensions(const std::filesystem::path& path) {
    const nlohmann::json doc = nlohmann::json::parse(documentText(path), nullptr, false);
    std::vector<std::string> names;
    if (!doc.is_object() || !doc.contains("extensionsRequired")) return names;
    const nlohmann::json& list = doc["extensionsRequired"];
    if (!list.is_array()) return names;
    for (const nlohmann::json& name : list)
        if (name.is_string()) names.push_back(name.get<std::string>());
    return names;
}

}  // namespace pbr::gltf
