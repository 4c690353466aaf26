#include "assets/gltf_meshopt.h"

#include <meshoptimizer.h>

#include "assets/gltf_context.h"
#include "core/error.h"
#include "core/input_file.h"

namespace pbr::gltf {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";
constexpr const char* kStubUri = "data:application/octet-stream;base64,AA==";  // gltf_rewrite.cpp

[[noreturn]] void meshoptFail(const std::string& file, const std::string& where,
                              const std::string& what) {
    throw InputError(file + ": " + where + ": " + kMeshopt, what);
}

std::string stringOr(const tinygltf::Value& object, const char* key, const std::string& fallback) {
    if (!object.Has(key)) return fallback;
    const tinygltf::Value& v = object.Get(key);
    return v.IsString() ? v.Get<std::string>() : std::string();
}

// A non-negative integer member; `required` ones must be present.
size_t sizeMember(const tinygltf::Value& ext, const char* key, bool required,
                  const std::string& file, const std::string& where) {
    if (!ext.Has(key)) {
        if (required) meshoptFail(file, where, std::string(key) + " is missing");
        return 0;
    }
    const tinygltf::Value& v = ext.Get(key);
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
    if (d < 0.0 || d > double(kMaxModelFileBytes) || d != double(size_t(d)))
        meshoptFail(file, where, std::string(key) + " must be an integer from 0 to 2^31");
    return size_t(d);
}

void restoreFallbackBuffers(tinygltf::Model& doc, const std::string& file) {
    for (size_t i = 0; i < doc.buffers.size(); ++i) {
        tinygltf::Buffer& buffer = doc.buffers[i];
        const auto ext = buffer.extensions.find(kMeshopt);
        if (ext == buffer.extensions.end() || buffer.uri != kStubUri ||
            !ext->second.Has("byteLength"))
            continue;
        buffer.data.assign(sizeMember(ext->second, "byteLength", true, file, element("buffers", i)),
                           0);
    }
}

void decodeView(tinygltf::Model& doc, size_t index, const std::string& file) {
    const std::string where = element("bufferViews", index);
    const tinygltf::BufferView& view = doc.bufferViews[index];
    const tinygltf::Value& ext = view.extensions.at(kMeshopt);
    if (!ext.IsObject()) meshoptFail(file, where, "must be an object");
    const tinygltf::Value& sourceValue = ext.Get("buffer");
    if (!sourceValue.IsInt() || !inRange(sourceValue.Get<int>(), doc.buffers.size()))
        meshoptFail(file, where,
                    "buffer must be the index of one of the " + std::to_string(doc.buffers.size()) +
                        " buffers");
    const size_t offset = sizeMember(ext, "byteOffset", false, file, where);
    const size_t length = sizeMember(ext, "byteLength", true, file, where);
    const size_t stride = sizeMember(ext, "byteStride", true, file, where);
    const size_t count = sizeMember(ext, "count", true, file, where);
    const std::string mode = stringOr(ext, "mode", "");
    const std::string filter = stringOr(ext, "filter", "NONE");
    const std::vector<unsigned char>& source = doc.buffers[size_t(sourceValue.Get<int>())].data;
    if (offset > source.size() || length > source.size() - offset)
        meshoptFail(file, where,
                    std::to_string(length) + " bytes at offset " + std::to_string(offset) +
                        " exceed buffer " + std::to_string(sourceValue.Get<int>()) + " of " +
                        std::to_string(source.size()) + " bytes");
    if (mode == "ATTRIBUTES") {
        if (stride == 0 || stride % 4 != 0 || stride > 256)
            meshoptFail(file, where,
                        "byteStride " + std::to_string(stride) +
                            ": ATTRIBUTES need a multiple of 4 up to 256");
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4)
            meshoptFail(file, where,
                        "byteStride " + std::to_string(stride) + ": " + mode + " need 2 or 4");
        if (mode == "TRIANGLES" && count % 3 != 0)
            meshoptFail(file, where,
                        "count " + std::to_string(count) + ": TRIANGLES need a multiple of 3");
    } else {
        meshoptFail(file, where, "mode '" + mode + "': expected ATTRIBUTES, TRIANGLES or INDICES");
    }
    const bool filterFits =
        filter == "NONE" || (mode == "ATTRIBUTES" &&
                             ((filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) ||
                              (filter == "QUATERNION" && stride == 8) || filter == "EXPONENTIAL"));
    if (!filterFits)
        meshoptFail(file, where,
                    "filter '" + filter + "' with mode " + mode + " and byteStride " +
                        std::to_string(stride) +
                        ": expected NONE, or for ATTRIBUTES OCTAHEDRAL (stride 4 or 8), QUATERNION "
                        "(8) or EXPONENTIAL");
    if (!inRange(view.buffer, doc.buffers.size())) meshoptFail(file, where, "buffer out of range");
    std::vector<unsigned char>& target = doc.buffers[size_t(view.buffer)].data;
    if (count > (size_t(1) << 31) / stride || count * stride > view.byteLength ||
        view.byteOffset > target.size() || view.byteLength > target.size() - view.byteOffset)
        meshoptFail(file, where,
                    std::to_string(count) + " elements of " + std::to_string(stride) +
                        " bytes do not fit the bufferView (" + std::to_string(view.byteLength) +
                        " bytes at offset " + std::to_string(view.byteOffset) + " of buffer " +
                        std::to_string(view.buffer) + ", " + std::to_string(target.size()) +
                        " bytes)");
    unsigned char* out = target.data() + view.byteOffset;
    const unsigned char* in = source.data() + offset;
    const int status =
        mode == "ATTRIBUTES"  ? meshopt_decodeVertexBuffer(out, count, stride, in, length)
        : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out, count, stride, in, length)
                              : meshopt_decodeIndexSequence(out, count, stride, in, length);
    if (status != 0)
        meshoptFail(file, where,
                    "the " + std::to_string(length) + " bytes at offset " + std::to_string(offset) +
                        " of buffer " + std::to_string(sourceValue.Get<int>()) +
                        " do not decode as " + mode + " (meshoptimizer error " +
                        std::to_string(status) + ")");
    if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out, count, stride);
    if (filter == "QUATERNION") meshopt_decodeFilterQuat(out, count, stride);
    if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(out, count, stride);
}

}  // namespace

void decodeMeshoptBufferViews(tinygltf::Model& doc, const std::string& file) {
    restoreFallbackBuffers(doc, file);
    for (size_t i = 0; i < doc.bufferViews.size(); ++i)
        if (doc.bufferViews[i].extensions.count(kMeshopt)) decodeView(doc, i, file);
}

}  // namespace pbr::gltf
