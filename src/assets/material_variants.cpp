#include "assets/material_variants.h"

#include <algorithm>

#include "core/error.h"

namespace pbr {

void selectMaterialVariant(Model& model, const std::string& name, const std::string& where) {
    const auto it = std::find(model.variants.begin(), model.variants.end(), name);
    if (it == model.variants.end()) {
        std::string list;
        for (const std::string& v : model.variants) list += (list.empty() ? "'" : ", '") + v + "'";
        throw InputError(where, "no material variant '" + name + "' in " + model.source.filename().string() +
                                    (list.empty() ? " (it defines none)" : "; its variants: " + list));
    }
    const size_t index = size_t(it - model.variants.begin());
    for (Mesh& mesh : model.meshes)
        for (Primitive& prim : mesh.primitives)
            if (index < prim.variantMaterials.size() && prim.variantMaterials[index])
                prim.material = *prim.variantMaterials[index];
}

}  // namespace pbr
