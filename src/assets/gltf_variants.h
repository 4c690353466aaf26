// KHR_materials_variants: the file's variant names and each primitive's variant → material
// mappings, validated. Internal to assets/ (choosing a variant: assets/material_variants.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "assets/gltf_context.h"

namespace pbr::gltf {

// The names of the document's variants (extensions.KHR_materials_variants.variants[].name).
std::vector<std::string> readVariantNames(const Context& ctx);

// The material of each of `variantCount` variants for primitive `src` (named `where`);
// nullopt where no mapping names the variant. `materialCount` bounds the material indices.
std::vector<std::optional<int>> readVariantMappings(const Context& ctx, const tinygltf::Primitive& src,
                                                    const std::string& where, size_t variantCount,
                                                    size_t materialCount);

}  // namespace pbr::gltf
