// The KHR_materials_* extensions pbrender renders (emissive_strength, unlit, ior, specular,
// clearcoat, sheen, anisotropy, iridescence) → the layers of pbr::Material, validated against each
// extension's schema.
#pragma once

#include "assets/gltf_context.h"
#include "assets/gltf_texture_slots.h"
#include "assets/model.h"

namespace pbr::gltf {

// Reads the extensions of material `m` (named `where` in messages) into `out`; a value outside
// its schema's range is an InputError naming the material, the extension and the property.
void readMaterialExtensions(const Context& ctx, const tinygltf::Material& m, const std::string& where,
                            TextureSlotBuilder& slots, Material& out);

}  // namespace pbr::gltf
