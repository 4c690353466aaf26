// Choosing a KHR_materials_variants variant of a loaded model: every primitive that maps the
// variant to a material uses it, the others keep their default material.
#pragma once

#include <string>

#include "assets/model.h"

namespace pbr {

// Throws InputError(where, ...) naming the model's variants when it has no variant `name`.
void selectMaterialVariant(Model& model, const std::string& name, const std::string& where);

}  // namespace pbr
