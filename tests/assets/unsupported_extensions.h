// Required glTF extensions pbrender does not support yet. A shared model that requires one must
// fail to load with an InputError (exit 2) naming the extension; remove an entry when its support
// lands, and the model-walking tests then demand that the model loads and renders.
#pragma once

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace pbr::test {

inline const std::set<std::string> kNotYetSupportedExtensions = {};  // every required extension of the shared models loads

// The first extension of a .gltf's extensionsRequired that is in kNotYetSupportedExtensions, read
// with nlohmann::json rather than the loader under test; empty when there is none (and for GLBs).
inline std::string notYetSupportedRequirement(const std::filesystem::path& gltf) {
    if (gltf.extension() != ".gltf") return {};
    std::ifstream in(gltf);
    const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
    if (!doc.is_object() || !doc.contains("extensionsRequired")) return {};
    for (const auto& name : doc["extensionsRequired"])
        if (name.is_string() && kNotYetSupportedExtensions.count(name.get<std::string>())) return name;
    return {};
}

}  // namespace pbr::test
