// Small glTF documents as JSON, for tests that write broken or hostile models: a valid
// one-triangle glTF (positions and uint16 indices in a base64 data URI) that tests then edit.
#pragma once

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

inline std::string base64(const std::string& bytes) {
    static const char* kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 2]));
        out += kAlphabet[(n >> 18) & 63];
        out += kAlphabet[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
    }
    return out;
}

inline std::string floatBytes(std::initializer_list<float> values) {
    std::string out;
    for (float v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
    return out;
}

inline std::string uint16Bytes(std::initializer_list<uint16_t> values) {
    std::string out;
    for (uint16_t v : values) out.append(reinterpret_cast<const char*>(&v), sizeof v);
    return out;
}

inline std::string dataUri(const std::string& bytes) {
    return "data:application/octet-stream;base64," + base64(bytes);
}

// Buffer 0: three positions (36 bytes) then the indices 0, 1, 2 (6 bytes, padded to 8).
inline std::string triangleBytes(std::initializer_list<float> positions = {0, 0, 0, 1, 0, 0, 0, 1,
                                                                           0}) {
    return floatBytes(positions) + uint16Bytes({0, 1, 2, 0});
}

inline nlohmann::json triangleGltf() {
    using nlohmann::json;
    return json{
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"nodes", json::array({{{"mesh", 0}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}},
                                                              {"indices", 1}}})}}})},
        {"buffers", json::array({{{"byteLength", 44}, {"uri", dataUri(triangleBytes())}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                                     {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}})},
        {"accessors",
         json::array(
             {{{"bufferView", 0},
               {"componentType", 5126},
               {"count", 3},
               {"type", "VEC3"},
               {"min", {0, 0, 0}},
               {"max", {1, 1, 0}}},
              {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}})}};
}
