// `pbrender info --model FILE`: what a glTF file holds as pbrender loads it — meshes, materials
// with the extensions they use, KHR_materials_variants, animations, cameras and lights.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "assets/model.h"

namespace pbr::cli {

nlohmann::json modelSummary(const Model& model);

// The summary as the indented text `info` prints.
std::string modelSummaryText(const nlohmann::json& summary);

}  // namespace pbr::cli
