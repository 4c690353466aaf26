#include "assets/gltf_accessor.h"

namespace pbr::gltf {
namespace {

int componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not valid glTF 2.0 accessor component types
    }
}

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT4: return 16;  // inverseBindMatrices (float only: no column padding)
        default: return 0;  // MAT2/MAT3: never read here
    }
}

std::string typeName(int components) {
    if (components == 16) return "MAT4";
    return components == 1 ? "SCALAR" : "VEC" + std::to_string(components);
}

bool isIndexType(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

struct Checker {
    const Context& ctx;
    const std::string& where;
    std::string what;  // "accessor 3 (POSITION)"

    [[noreturn]] void error(const std::string& detail) const { fail(ctx, where, what + ": " + detail); }

    // The bytes of bufferView `viewIndex`, checked against its buffer.
    const tinygltf::BufferView& bufferView(int viewIndex, const char* role) const {
        const tinygltf::Model& doc = ctx.doc;
        if (!inRange(viewIndex, doc.bufferViews.size()))
            error(std::string(role) + "bufferView " + std::to_string(viewIndex) + " out of range (" +
                  std::to_string(doc.bufferViews.size()) + " bufferViews)");
        const tinygltf::BufferView& view = doc.bufferViews[size_t(viewIndex)];
        if (!inRange(view.buffer, doc.buffers.size()))
            error("bufferView " + std::to_string(viewIndex) + ": buffer " + std::to_string(view.buffer) +
                  " out of range (" + std::to_string(doc.buffers.size()) + " buffers)");
        const size_t have = doc.buffers[size_t(view.buffer)].data.size();
        if (view.byteOffset > have || view.byteLength > have - view.byteOffset)
            error("bufferView " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) +
                  ", length " + std::to_string(view.byteLength) + ") exceeds buffer " +
                  std::to_string(view.buffer) + " of " + std::to_string(have) + " bytes");
        return view;
    }

    const uint8_t* start(const tinygltf::BufferView& view) const {
        return ctx.doc.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
    }

    // `count` elements of `size` bytes, `stride` apart, from `offset` must fit in the view.
    void fits(const tinygltf::BufferView& view, int viewIndex, size_t offset, size_t count, size_t size,
              size_t stride, const char* role) const {
        if (count == 0) return;
        const size_t length = view.byteLength;
        const bool ok = offset <= length && size <= length - offset &&
                        (count - 1) <= (length - offset - size) / stride;
        if (!ok)
            error(std::string(role) + std::to_string(count) + " elements of " + std::to_string(size) +
                  " bytes (stride " + std::to_string(stride) + ") at offset " + std::to_string(offset) +
                  " exceed bufferView " + std::to_string(viewIndex) + " of " + std::to_string(length) +
                  " bytes");
    }
};

}  // namespace

AccessorView viewAccessor(const Context& ctx, int index, const std::string& where,
                          const std::string& use, unsigned allowedComponents) {
    const Checker check{ctx, where, "accessor " + std::to_string(index) + " (" + use + ")"};
    if (!inRange(index, ctx.doc.accessors.size()))
        check.error("out of range (" + std::to_string(ctx.doc.accessors.size()) + " accessors)");
    const tinygltf::Accessor& acc = ctx.doc.accessors[size_t(index)];

    AccessorView view;
    view.index = index;
    view.count = acc.count;
    view.components = componentCount(acc.type);
    view.componentType = acc.componentType;
    view.normalized = acc.normalized;
    const int csize = componentSize(acc.componentType);
    if (csize == 0) check.error("unsupported componentType " + std::to_string(acc.componentType));
    if (view.components == 0 || !(allowedComponents & (1u << view.components))) {
        std::string allowed;
        for (int c = 1; c <= 16; ++c)
            if (allowedComponents & (1u << c)) allowed += (allowed.empty() ? "" : " or ") + typeName(c);
        check.error("type must be " + allowed);
    }
    const size_t elementSize = size_t(csize) * size_t(view.components);

    if (acc.bufferView >= 0) {
        const tinygltf::BufferView& bv = check.bufferView(acc.bufferView, "");
        view.stride = bv.byteStride ? bv.byteStride : elementSize;
        if (view.stride < elementSize)
            check.error("byteStride " + std::to_string(bv.byteStride) + " is smaller than the " +
                        std::to_string(elementSize) + "-byte element");
        check.fits(bv, acc.bufferView, acc.byteOffset, acc.count, elementSize, view.stride, "");
        view.data = check.start(bv) + acc.byteOffset;
    }

    if (acc.sparse.isSparse) {
        const auto& sp = acc.sparse;
        if (sp.count < 1 || size_t(sp.count) > acc.count)
            check.error("sparse count " + std::to_string(sp.count) + " not in [1, " +
                        std::to_string(acc.count) + "]");
        if (!isIndexType(sp.indices.componentType))
            check.error("sparse indices componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) check.error("negative sparse byteOffset");
        const size_t count = size_t(sp.count);
        const size_t isize = size_t(componentSize(sp.indices.componentType));
        const tinygltf::BufferView& iv = check.bufferView(sp.indices.bufferView, "sparse indices ");
        check.fits(iv, sp.indices.bufferView, size_t(sp.indices.byteOffset), count, isize, isize,
                   "sparse indices: ");
        const tinygltf::BufferView& vv = check.bufferView(sp.values.bufferView, "sparse values ");
        check.fits(vv, sp.values.bufferView, size_t(sp.values.byteOffset), count, elementSize,
                   elementSize, "sparse values: ");
        view.sparseCount = count;
        view.sparseIndexType = sp.indices.componentType;
        view.sparseIndices = check.start(iv) + sp.indices.byteOffset;
        view.sparseValues = check.start(vv) + sp.values.byteOffset;
        for (size_t k = 0; k < count; ++k) {
            uint32_t target = 0;
            std::memcpy(&target, view.sparseIndices + k * isize, isize);  // little-endian, as glTF
            if (target >= acc.count)
                check.error("sparse index " + std::to_string(target) + " >= count " + std::to_string(acc.count));
        }
    }
    return view;
}

void readIndices(const Context& ctx, const AccessorView& view, const std::string& where,
                 std::vector<uint32_t>& out) {
    if (!isIndexType(view.componentType) || view.normalized)
        fail(ctx, where, "accessor " + std::to_string(view.index) +
                             " (indices): componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or "
                             "UNSIGNED_INT, not normalized");
    out.resize(view.count);
    const size_t size = size_t(componentSize(view.componentType));
    auto decode = [&](const uint8_t* p) {
        if (size == 1) return uint32_t(*p);
        if (size == 2) {
            uint16_t s;
            std::memcpy(&s, p, 2);
            return uint32_t(s);
        }
        uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
    };
    if (view.data) {
        const uint8_t* p = view.data;
        for (size_t i = 0; i < view.count; ++i, p += view.stride) out[i] = decode(p);
    } else {
        std::fill(out.begin(), out.end(), 0u);
    }
    const size_t isize = size_t(componentSize(view.sparseIndexType ? view.sparseIndexType : 5121));
    for (size_t k = 0; k < view.sparseCount; ++k) {
        uint32_t target = 0;
        std::memcpy(&target, view.sparseIndices + k * isize, isize);
        out[target] = decode(view.sparseValues + k * size);
    }
}

}  // namespace pbr::gltf
