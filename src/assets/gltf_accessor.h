// Bounds-checked reading of glTF accessors: every byte an accessor reads is checked against its
// bufferView and buffer once, up front, so the decode loops below need no checks of their own.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "assets/gltf_context.h"

namespace pbr::gltf {

// A validated accessor: raw pointers into the buffer plus what is needed to decode them.
struct AccessorView {
    int index = -1;
    const uint8_t* data = nullptr;  // first element; null when there is no bufferView (zeros)
    size_t stride = 0;
    size_t count = 0;
    int components = 0;     // 1 (SCALAR) .. 4 (VEC4), 16 (MAT4)
    int componentType = 0;  // TINYGLTF_COMPONENT_TYPE_*
    bool normalized = false;
    size_t sparseCount = 0;  // sparse substitution, applied after the base data
    const uint8_t* sparseIndices = nullptr;
    int sparseIndexType = 0;
    const uint8_t* sparseValues = nullptr;  // tightly packed elements
};

// Bit for a component count in `allowedComponents` (kScalar | kVec3 ...).
constexpr unsigned kScalar = 1u << 1, kVec2 = 1u << 2, kVec3 = 1u << 3, kVec4 = 1u << 4, kMat4 = 1u << 16;

// Validates accessor `index`, used as `use` ("POSITION", "indices") by glTF element `where`.
// Throws InputError "<file>: <where>: accessor N (<use>): ..." for a bad index, type, component
// type, or any read beyond its bufferView or buffer (sparse parts included).
AccessorView viewAccessor(const Context& ctx, int index, const std::string& where,
                          const std::string& use, unsigned allowedComponents);

// Reads a SCALAR u8/u16/u32 accessor (indices) exactly.
void readIndices(const Context& ctx, const AccessorView& view, const std::string& where,
                 std::vector<uint32_t>& out);

namespace detail {

template <class T>
float toFloat(const uint8_t* p, bool normalized) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    if constexpr (std::is_floating_point_v<T>) {
        return v;
    } else {
        if (!normalized) return float(v);
        // glTF 2.0 §3.11: unsigned c / max; signed max(c / max, -1).
        const float f = float(v) / float(std::numeric_limits<T>::max());
        if constexpr (std::is_signed_v<T>) return std::max(f, -1.0f);
        return f;
    }
}

template <class T, class Sink>
void decodeAll(const AccessorView& view, Sink&& sink) {
    float v[16] = {};
    const int n = view.components;
    if (view.data) {
        const uint8_t* p = view.data;
        for (size_t i = 0; i < view.count; ++i, p += view.stride) {
            for (int c = 0; c < n; ++c) v[c] = toFloat<T>(p + c * sizeof(T), view.normalized);
            sink(i, v);
        }
    } else {
        for (size_t i = 0; i < view.count; ++i) sink(i, v);
    }
    for (size_t k = 0; k < view.sparseCount; ++k) {
        uint32_t target = 0;
        const uint8_t* ip = view.sparseIndices;
        switch (view.sparseIndexType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: target = ip[k]; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t s;
                std::memcpy(&s, ip + 2 * k, 2);
                target = s;
                break;
            }
            default: std::memcpy(&target, ip + 4 * k, 4); break;
        }
        const uint8_t* p = view.sparseValues + k * n * sizeof(T);
        for (int c = 0; c < n; ++c) v[c] = toFloat<T>(p + c * sizeof(T), view.normalized);
        sink(size_t(target), v);  // viewAccessor checked target < count
    }
}

}  // namespace detail

// Calls sink(elementIndex, const float* values) for every element, converted to float
// (normalized integers per the glTF spec); sparse elements are delivered again, after the base
// data, so the sink must assign rather than accumulate.
template <class Sink>
void forEachElement(const AccessorView& view, Sink&& sink) {
    switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return detail::decodeAll<int8_t>(view, sink);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return detail::decodeAll<uint8_t>(view, sink);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return detail::decodeAll<int16_t>(view, sink);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return detail::decodeAll<uint16_t>(view, sink);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return detail::decodeAll<uint32_t>(view, sink);
        default: return detail::decodeAll<float>(view, sink);  // viewAccessor allowed only these
    }
}

}  // namespace pbr::gltf
