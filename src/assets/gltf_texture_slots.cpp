#include "assets/gltf_texture_slots.h"

namespace pbr::gltf {
namespace {

glm::vec2 vec2Or(const tinygltf::Value& object, const char* key, glm::vec2 fallback) {
    if (!object.Has(key)) return fallback;
    const tinygltf::Value& a = object.Get(key);
    if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber())
        return fallback;
    return {float(a.Get(0).GetNumberAsDouble()), float(a.Get(1).GetNumberAsDouble())};
}

}  // namespace

TextureSlot TextureSlotBuilder::build(const tinygltf::Value& info, const std::string& where) {
    if (!info.IsObject()) return {};
    if (!info.Has("index") || !info.Get("index").IsInt())
        fail(ctx_, where, "a texture reference needs an integer \"index\"");
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject()) {
        const tinygltf::Value& ext = info.Get("extensions");
        for (const std::string& key : ext.Keys()) extensions[key] = ext.Get(key);
    }
    const int texCoord = info.Has("texCoord") && info.Get("texCoord").IsInt() ? info.Get("texCoord").GetNumberAsInt() : 0;
    return build(info.Get("index").GetNumberAsInt(), texCoord, extensions, where);
}

TextureSlot TextureSlotBuilder::build(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                                      const std::string& where) {
    TextureSlot slot;
    if (index < 0) return slot;  // slot not used
    const tinygltf::Model& doc = ctx_.doc;
    if (!inRange(index, doc.textures.size()))
        fail(ctx_, where, "texture " + std::to_string(index) + " out of range (" +
                              std::to_string(doc.textures.size()) + " textures)");
    const tinygltf::Texture& tex = doc.textures[size_t(index)];
    const std::string texWhere = element("textures", size_t(index), tex.name);
    if (tex.source < 0) {
        ctx_.warnings->push_back(ctx_.file + ": " + texWhere +
                                 " has no core image source (only an extension's); slot ignored");
        return slot;
    }
    if (!inRange(tex.source, doc.images.size())) fail(ctx_, texWhere, "image " + std::to_string(tex.source) + " out of range");
    if (tex.sampler != -1 && !inRange(tex.sampler, doc.samplers.size()))
        fail(ctx_, texWhere, "sampler " + std::to_string(tex.sampler) + " out of range");
    auto [it, added] = imageSlot_.emplace(tex.source, int(usedImages_.size()));
    if (added) usedImages_.push_back(tex.source);
    slot.image = it->second;
    slot.sampler = tex.sampler;
    slot.texCoord = texCoord;

    auto ext = extensions.find("KHR_texture_transform");
    if (ext != extensions.end() && ext->second.IsObject()) {
        const tinygltf::Value& t = ext->second;
        slot.transform.offset = vec2Or(t, "offset", glm::vec2(0.0f));
        slot.transform.scale = vec2Or(t, "scale", glm::vec2(1.0f));
        slot.transform.rotation = float(numberOr(t, "rotation", 0.0));
        if (t.Has("texCoord") && t.Get("texCoord").IsNumber()) {
            slot.transform.texCoord = t.Get("texCoord").GetNumberAsInt();
            slot.texCoord = *slot.transform.texCoord;
        }
    }
    if (slot.texCoord < 0 || slot.texCoord > 1) {
        ctx_.warnings->push_back(ctx_.file + ": " + where + ": TEXCOORD_" + std::to_string(slot.texCoord) +
                                 " not supported (only 0 and 1); using TEXCOORD_0");
        slot.texCoord = 0;
    }
    return slot;
}

}  // namespace pbr::gltf
