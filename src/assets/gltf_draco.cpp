#include "assets/gltf_draco.h"

#include <draco/compression/decode.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <set>
#include <vector>

#include "assets/gltf_context.h"
#include "core/error.h"

namespace pbr::gltf {
namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";
constexpr const char* kHiddenIndices = "indices";  // where rewriteForTinygltf moved them

[[noreturn]] void dracoFail(const std::string& file, const std::string& where,
                            const std::string& what) {
    throw InputError(file + ": " + where + ": " + kDraco, what);
}

// Appends `bytes` as a new buffer with one bufferView over all of it; returns the view's index.
int addBufferView(tinygltf::Model& doc, std::vector<unsigned char> bytes) {
    tinygltf::BufferView view;
    view.buffer = int(doc.buffers.size());
    view.byteLength = bytes.size();
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    doc.buffers.push_back(std::move(buffer));
    doc.bufferViews.push_back(view);
    return int(doc.bufferViews.size() - 1);
}

// Points accessor `index` at decoded data. An accessor that an earlier Draco primitive already
// claimed is copied instead, so primitives that share accessor numbers keep their own data.
int pointAccessor(tinygltf::Model& doc, int index, int view, size_t count, int componentType,
                  std::set<int>& claimed) {
    if (!claimed.insert(index).second) {
        doc.accessors.push_back(doc.accessors[size_t(index)]);
        index = int(doc.accessors.size() - 1);
    }
    tinygltf::Accessor& a = doc.accessors[size_t(index)];
    a.bufferView = view;
    a.byteOffset = 0;
    a.count = count;
    a.componentType = componentType;
    a.sparse = {};
    a.sparse.isSparse = false;
    return index;
}

template <class T>
bool copyValues(const draco::Mesh& mesh, const draco::PointAttribute& attr, int components,
                std::vector<unsigned char>& out) {
    out.resize(size_t(mesh.num_points()) * size_t(components) * sizeof(T));
    T values[4] = {};
    unsigned char* p = out.data();
    for (draco::PointIndex i(0); i < mesh.num_points(); ++i, p += components * sizeof(T)) {
        if (!attr.ConvertValue<T>(attr.mapped_index(i), int8_t(components), values)) return false;
        std::memcpy(p, values, components * sizeof(T));
    }
    return true;
}

// The attribute's values for every point, in the accessor's component type (normalized
// integers stay integers: the accessor's `normalized` applies to them as to plain data).
bool decodeAttribute(const draco::Mesh& mesh, const draco::PointAttribute& attr, int componentType,
                     int components, std::vector<unsigned char>& out) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return copyValues<int8_t>(mesh, attr, components, out);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return copyValues<uint8_t>(mesh, attr, components, out);
        case TINYGLTF_COMPONENT_TYPE_SHORT:
            return copyValues<int16_t>(mesh, attr, components, out);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return copyValues<uint16_t>(mesh, attr, components, out);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return copyValues<uint32_t>(mesh, attr, components, out);
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return copyValues<float>(mesh, attr, components, out);
        default:
            return false;
    }
}

std::unique_ptr<draco::Mesh> decodeBufferView(const tinygltf::Model& doc,
                                              const tinygltf::Value& ext, const std::string& file,
                                              const std::string& where) {
    const tinygltf::Value& viewValue = ext.Get("bufferView");
    if (!viewValue.IsInt() || !inRange(viewValue.Get<int>(), doc.bufferViews.size()))
        dracoFail(file, where,
                  "bufferView must be the index of one of the " +
                      std::to_string(doc.bufferViews.size()) + " bufferViews");
    const int viewIndex = viewValue.Get<int>();
    const tinygltf::BufferView& view = doc.bufferViews[size_t(viewIndex)];
    const std::string name = "bufferView " + std::to_string(viewIndex);
    if (!inRange(view.buffer, doc.buffers.size()))
        dracoFail(file, where, name + ": buffer out of range");
    const size_t size = doc.buffers[size_t(view.buffer)].data.size();
    if (view.byteOffset > size || view.byteLength > size - view.byteOffset)
        dracoFail(file, where,
                  name + " (" + std::to_string(view.byteLength) + " bytes at offset " +
                      std::to_string(view.byteOffset) + ") exceeds buffer " +
                      std::to_string(view.buffer) + " of " + std::to_string(size) + " bytes");
    draco::DecoderBuffer input;
    input.Init(reinterpret_cast<const char*>(doc.buffers[size_t(view.buffer)].data.data() +
                                             view.byteOffset),
               view.byteLength);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&input);
    if (!decoded.ok())
        dracoFail(
            file, where,
            name + " is not a decodable Draco mesh (" + decoded.status().error_msg_string() + ")");
    return std::move(decoded).value();
}

void decodePrimitive(tinygltf::Model& doc, tinygltf::Primitive& prim, const std::string& file,
                     const std::string& where, std::set<int>& claimed) {
    const tinygltf::Value& ext = prim.extensions.at(kDraco);
    if (!ext.IsObject()) dracoFail(file, where, "must be an object");
    if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES)
        dracoFail(
            file, where,
            "mode " + std::to_string(prim.mode) + ": pbrender decodes Draco meshes as TRIANGLES");
    const tinygltf::Value& attributes = ext.Get("attributes");
    if (!attributes.IsObject()) dracoFail(file, where, "attributes must be an object");
    const std::unique_ptr<draco::Mesh> mesh = decodeBufferView(doc, ext, file, where);
    const size_t points = mesh->num_points();

    // Decode everything first, then add buffers, so no reference into doc is held across a push.
    struct Decoded {
        std::string name;
        int accessor;
        int componentType;
        std::vector<unsigned char> bytes;
    };
    std::vector<Decoded> decoded;
    for (const std::string& name : attributes.Keys()) {
        const tinygltf::Value& id = attributes.Get(name);
        const auto it = prim.attributes.find(name);
        if (it == prim.attributes.end())
            dracoFail(file, where,
                      "attribute " + name + " is not among the primitive's attributes");
        if (!id.IsInt()) dracoFail(file, where, "attributes." + name + " must be an integer id");
        if (!inRange(it->second, doc.accessors.size()))
            dracoFail(file, where,
                      "accessor " + std::to_string(it->second) + " (" + name + ") out of range");
        const draco::PointAttribute* attr = mesh->GetAttributeByUniqueId(uint32_t(id.Get<int>()));
        if (!attr || id.Get<int>() < 0)
            dracoFail(file, where,
                      "attributes." + name + " = " + std::to_string(id.Get<int>()) +
                          ": the Draco mesh has no attribute with that id");
        const tinygltf::Accessor& accessor = doc.accessors[size_t(it->second)];
        const int components = tinygltf::GetNumComponentsInType(uint32_t(accessor.type));
        const std::string use = "accessor " + std::to_string(it->second) + " (" + name + ")";
        if (components < 1 || components > 4 || attr->num_components() != components)
            dracoFail(file, where,
                      use + " has " + std::to_string(components) +
                          " components, the Draco attribute " +
                          std::to_string(int(attr->num_components())));
        if (accessor.count != points)
            dracoFail(file, where,
                      use + ": count " + std::to_string(accessor.count) +
                          " != " + std::to_string(points) + " decoded points");
        Decoded d{name, it->second, accessor.componentType, {}};
        if (!decodeAttribute(*mesh, *attr, accessor.componentType, components, d.bytes))
            dracoFail(file, where,
                      use + ": cannot convert the Draco attribute to component type " +
                          std::to_string(accessor.componentType));
        decoded.push_back(std::move(d));
    }

    std::vector<unsigned char> indexBytes(size_t(mesh->num_faces()) * 3 * sizeof(uint32_t));
    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f)
        for (int c = 0; c < 3; ++c) {
            const uint32_t index = mesh->face(f)[c].value();
            std::memcpy(indexBytes.data() + (size_t(f.value()) * 3 + size_t(c)) * 4, &index, 4);
        }
    int indices = -1;
    if (ext.Has(kHiddenIndices)) {
        const tinygltf::Value& hidden = ext.Get(kHiddenIndices);
        if (!hidden.IsInt() || !inRange(hidden.Get<int>(), doc.accessors.size()))
            dracoFail(file, where, "indices accessor out of range");
        indices = hidden.Get<int>();
        const size_t count = doc.accessors[size_t(indices)].count;
        if (count != size_t(mesh->num_faces()) * 3)
            dracoFail(file, where,
                      "accessor " + std::to_string(indices) + " (indices): count " +
                          std::to_string(count) + " != " + std::to_string(mesh->num_faces() * 3) +
                          " decoded indices");
    } else {  // glTF leaves indices optional; the decoded mesh is indexed either way
        tinygltf::Accessor a;
        a.type = TINYGLTF_TYPE_SCALAR;
        doc.accessors.push_back(a);
        indices = int(doc.accessors.size() - 1);
    }
    const size_t indexCount = indexBytes.size() / 4;
    prim.indices = pointAccessor(doc, indices, addBufferView(doc, std::move(indexBytes)),
                                 indexCount, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, claimed);
    for (Decoded& d : decoded)
        prim.attributes[d.name] =
            pointAccessor(doc, d.accessor, addBufferView(doc, std::move(d.bytes)), points,
                          d.componentType, claimed);
}

}  // namespace

void decodeDracoPrimitives(tinygltf::Model& doc, const std::string& file) {
    std::set<int> claimed;
    for (size_t m = 0; m < doc.meshes.size(); ++m) {
        for (size_t p = 0; p < doc.meshes[m].primitives.size(); ++p) {
            tinygltf::Primitive& prim = doc.meshes[m].primitives[p];
            if (prim.extensions.count(kDraco) == 0) continue;
            decodePrimitive(
                doc, prim, file,
                element("meshes", m, doc.meshes[m].name) + " " + element("primitives", p), claimed);
        }
    }
}

}  // namespace pbr::gltf
