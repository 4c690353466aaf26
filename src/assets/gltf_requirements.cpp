#include "assets/gltf_requirements.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/input_file.h"

#include <nlohmann/json.hpp>

namespace pbr::gltf {
std::string documentJsonText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char header[20] = {};
    if (!in.read(header, 20) || std::memcmp(header, "glTF", 4) != 0)
        return readInputFile(path, kMaxModelFileBytes, "a glTF model");
    // GLB: 12-byte header, then chunk 0 = {uint32 length, uint32 type "JSON", data}.
    uint32_t length = 0;
    std::memcpy(&length, header + 12, 4);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (std::memcmp(header + 16, "JSON", 4) != 0 || ec || length > size - 20) return {};
    std::string text(length, '\0');
    if (!in.read(text.data(), length)) return {};
    return text;
}

std::vector<std::string> declaredRequiredExtensions(const std::filesystem::path& path) {
    const nlohmann::json doc = nlohmann::json::parse(documentJsonText(path), nullptr, false);
    std::vector<std::string> names;
    if (!doc.is_object() || !doc.contains("extensionsRequired")) return names;
    const nlohmann::json& list = doc["extensionsRequired"];
    if (!list.is_array()) return names;
    for (const nlohmann::json& name : list)
        if (name.is_string()) names.push_back(name.get<std::string>());
    return names;
}

}  // namespace pbr::gltf
