// What loading a glTF that must fail says, for tests of the loader's error messages.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "assets/gltf_loader.h"
#include "core/error.h"

namespace pbr::test {

// The InputError message of loadGltf(path), or "(no InputError)" when it loads.
inline std::string loadError(const std::filesystem::path& path) {
    try {
        loadGltf(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

// A GLB holding only a JSON chunk (padded with spaces to 4 bytes).
inline std::string glbWithJson(std::string json) {
    while (json.size() % 4) json += ' ';
    std::string glb = "glTF";
    auto u32 = [&glb](uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
    u32(2);
    u32(uint32_t(12 + 8 + json.size()));
    u32(uint32_t(json.size()));
    return glb + "JSON" + json;
}

}  // namespace pbr::test
