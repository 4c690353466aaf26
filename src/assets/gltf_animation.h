// glTF animations → Model::animations: each channel's sampler decoded to float keys, checked
// against the spec (increasing times, value counts, component counts per path).
#pragma once

#include "assets/gltf_context.h"
#include "assets/model.h"

namespace pbr::gltf {

// Appends every animation of the document to model.animations. Channels without a target node
// (allowed by glTF for extensions) are skipped. Throws InputError naming the element on bad data.
void convertAnimations(const Context& ctx, Model& model);

}  // namespace pbr::gltf
