#include "assets/gltf_variants.h"

namespace pbr::gltf {
namespace {

constexpr const char* kExtension = "KHR_materials_variants";

}  // namespace

std::vector<std::string> readVariantNames(const Context& ctx) {
    std::vector<std::string> names;
    const auto ext = ctx.doc.extensions.find(kExtension);
    if (ext == ctx.doc.extensions.end()) return names;
    const std::string where = std::string("extensions.") + kExtension;
    const tinygltf::Value& variants = ext->second.Get("variants");
    if (!ext->second.IsObject() || !variants.IsArray()) fail(ctx, where, "expected an object with a \"variants\" array");
    for (size_t i = 0; i < variants.ArrayLen(); ++i) {
        const tinygltf::Value& v = variants.Get(int(i));
        if (!v.IsObject() || !v.Get("name").IsString())
            fail(ctx, where + ".variants[" + std::to_string(i) + "]", "needs a string \"name\"");
        names.push_back(v.Get("name").Get<std::string>());
    }
    return names;
}

std::vector<std::optional<int>> readVariantMappings(const Context& ctx, const tinygltf::Primitive& src,
                                                    const std::string& where, size_t variantCount,
                                                    size_t materialCount) {
    const auto ext = src.extensions.find(kExtension);
    if (ext == src.extensions.end()) return {};
    const std::string at = where + ": " + kExtension;
    const tinygltf::Value& mappings = ext->second.Get("mappings");
    if (!ext->second.IsObject() || !mappings.IsArray()) fail(ctx, at, "expected an object with a \"mappings\" array");
    std::vector<std::optional<int>> out(variantCount);
    for (size_t i = 0; i < mappings.ArrayLen(); ++i) {
        const std::string mappingAt = at + " mappings[" + std::to_string(i) + "]";
        const tinygltf::Value& m = mappings.Get(int(i));
        if (!m.IsObject() || !m.Get("material").IsInt() || !m.Get("variants").IsArray())
            fail(ctx, mappingAt, "needs an integer \"material\" and a \"variants\" array");
        const int material = m.Get("material").GetNumberAsInt();
        if (!inRange(material, materialCount))
            fail(ctx, mappingAt, "material " + std::to_string(material) + " out of range (" +
                                     std::to_string(materialCount) + " materials)");
        const tinygltf::Value& variants = m.Get("variants");
        for (size_t j = 0; j < variants.ArrayLen(); ++j) {
            const tinygltf::Value& v = variants.Get(int(j));
            if (!v.IsInt() || !inRange(v.GetNumberAsInt(), variantCount))
                fail(ctx, mappingAt, "variant " + (v.IsInt() ? std::to_string(v.GetNumberAsInt()) : std::string("?")) +
                                         " out of range (the file defines " + std::to_string(variantCount) + ")");
            out[size_t(v.GetNumberAsInt())] = material;
        }
    }
    return out;
}

}  // namespace pbr::gltf
