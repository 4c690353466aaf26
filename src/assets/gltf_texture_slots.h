// glTF texture references (core textureInfo objects and those inside material extensions) →
// pbr::TextureSlot, with KHR_texture_transform. Internal to assets/.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "assets/gltf_context.h"
#include "assets/model.h"

namespace pbr::gltf {

// Builds texture slots for a document's materials, remapping document images to the list of
// images some slot uses (Model::images holds only those, in order of first use).
class TextureSlotBuilder {
public:
    explicit TextureSlotBuilder(const Context& ctx) : ctx_(ctx) {}

    // A core textureInfo / normalTextureInfo / occlusionTextureInfo.
    template <class Info>
    TextureSlot build(const Info& info, const std::string& where) {
        return build(info.index, info.texCoord, info.extensions, where);
    }
    // A textureInfo object inside an extension (`{"index": 2, "texCoord": 1, ...}`); an absent
    // or non-object value is an unused slot.
    TextureSlot build(const tinygltf::Value& info, const std::string& where);

    const std::vector<int>& usedImages() const { return usedImages_; }  // doc image per Model::images

private:
    TextureSlot build(int index, int texCoord, const tinygltf::ExtensionMap& extensions, const std::string& where);

    const Context& ctx_;
    std::map<int, int> imageSlot_;  // doc image → Model::images index
    std::vector<int> usedImages_;
};

}  // namespace pbr::gltf
