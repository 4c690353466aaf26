#include "gpu/format_requirements.h"

namespace pbr::gpu {

const std::vector<FormatNeed>& requiredFormatFeatures() {
    using F = vk::FormatFeatureFlagBits;
    static const std::vector<FormatNeed> needs = {
        {vk::Format::eR32G32B32A32Sfloat, F::eColorAttachment | F::eColorAttachmentBlend | F::eTransferSrc,
         "the colour render target"},
        {vk::Format::eD32Sfloat, F::eDepthStencilAttachment, "the depth buffer"},
        {vk::Format::eR8G8B8A8Unorm, F::eSampledImage | F::eSampledImageFilterLinear | F::eTransferDst,
         "linear textures"},
        {vk::Format::eR8G8B8A8Srgb, F::eSampledImage | F::eSampledImageFilterLinear | F::eTransferDst,
         "sRGB textures"},
        {vk::Format::eR32G32B32A32Sfloat,
         F::eSampledImage | F::eSampledImageFilterLinear | F::eStorageImage | F::eTransferSrc | F::eTransferDst,
         "environment cube maps and the split-sum prefilter"},
        {vk::Format::eR32G32Sfloat, F::eSampledImage | F::eSampledImageFilterLinear | F::eStorageImage,
         "the split-sum BRDF table"},
    };
    return needs;
}

std::vector<std::string> missingFormatFeatures(const std::function<vk::FormatFeatureFlags(vk::Format)>& optimalFeatures) {
    std::vector<std::string> missing;
    for (const FormatNeed& need : requiredFormatFeatures()) {
        const vk::FormatFeatureFlags lacking = need.features & ~optimalFeatures(need.format);
        if (lacking)
            missing.push_back(vk::to_string(need.format) + " for " + need.use + " lacks " + vk::to_string(lacking));
    }
    return missing;
}

}  // namespace pbr::gpu
