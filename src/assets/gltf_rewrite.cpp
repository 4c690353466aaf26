#include "assets/gltf_rewrite.h"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

namespace pbr::gltf {
namespace {

using nlohmann::json;

// The object `object[key]` when both are objects, else null.
json* objectMember(json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    return it != object.end() && it->is_object() ? &*it : nullptr;
}

json* extension(json& element, const char* name) {
    json* extensions = objectMember(element, "extensions");
    return extensions ? objectMember(*extensions, name) : nullptr;
}

bool hideDracoIndices(json& doc) {
    bool changed = false;
    if (!doc.contains("meshes") || !doc["meshes"].is_array()) return false;
    for (json& mesh : doc["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array())
            continue;
        for (json& prim : mesh["primitives"]) {
            json* draco = extension(prim, "KHR_draco_mesh_compression");
            if (!draco || !prim.contains("indices")) continue;
            (*draco)["indices"] = prim["indices"];
            prim.erase("indices");
            changed = true;
        }
    }
    return changed;
}

bool stubMeshoptFallbackBuffers(json& doc) {
    bool changed = false;
    if (!doc.contains("buffers") || !doc["buffers"].is_array()) return false;
    for (json& buffer : doc["buffers"]) {
        json* meshopt = extension(buffer, "EXT_meshopt_compression");
        if (!meshopt || buffer.contains("uri") || !buffer.contains("byteLength")) continue;
        (*meshopt)["byteLength"] = buffer["byteLength"];
        buffer["byteLength"] = 1;
        buffer["uri"] = "data:application/octet-stream;base64,AA==";
        changed = true;
    }
    return changed;
}

}  // namespace

std::string rewriteForTinygltf(const std::string& text) {
    json doc = json::parse(text, nullptr, false);
    if (!doc.is_object()) return {};
    const bool draco = hideDracoIndices(doc);
    const bool meshopt = stubMeshoptFallbackBuffers(doc);
    if (!draco && !meshopt) return {};
    return doc.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string replaceGlbJson(const std::string& glb, const std::string& json) {
    uint32_t version = 0, oldLength = 0;
    std::memcpy(&version, glb.data() + 4, 4);
    std::memcpy(&oldLength, glb.data() + 12, 4);
    std::string padded = json;
    while (padded.size() % 4)
        padded += ' ';  // GLB chunks are 4-byte aligned, JSON padded with spaces
    const std::string rest = glb.substr(20 + size_t(oldLength));
    std::string out = "glTF";
    auto u32 = [&out](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    u32(version);
    u32(uint32_t(20 + padded.size() + rest.size()));
    u32(uint32_t(padded.size()));
    out += "JSON" + padded + rest;
    return out;
}

}  // namespace pbr::gltf
