// The format features pbrender relies on, checked per device instead of assumed: lavapipe has
// them all, but a GPU may lack e.g. linear filtering of RGBA32F or transfers into sRGB textures. A
// device that lacks one is reported unusable (with the reason) rather than used with undefined
// results.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gpu/vulkan.h"

namespace pbr::gpu {

struct FormatNeed {
    vk::Format format;
    vk::FormatFeatureFlags features;  // optimal tiling
    const char* use;                  // for the message
};

// Every (format, features) pbrender's passes use: render targets, textures,
// environment cubes, the split-sum prefilter and BRDF table.
const std::vector<FormatNeed>& requiredFormatFeatures();

// One line per unmet need ("R32G32B32A32Sfloat for environment cube maps lacks SampledImageFilterLinear"),
// given the device's optimal-tiling features per format; empty when all are met.
std::vector<std::string> missingFormatFeatures(const std::function<vk::FormatFeatureFlags(vk::Format)>& optimalFeatures);

}  // namespace pbr::gpu
