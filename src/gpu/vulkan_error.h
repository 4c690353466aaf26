// Vulkan failures as messages a user can act on: which call failed, what the error means and what
// to do, instead of Vulkan-Hpp's bare "vk::Image::bindMemory: ErrorOutOfDeviceMemory".
#pragma once

#include <string>
#include <utility>

#include "core/error.h"
#include "gpu/vulkan.h"

namespace pbr::gpu {

std::string describeVulkanError(const vk::SystemError& error);

// Runs `work`, turning a vk::SystemError into a RenderError with describeVulkanError's message.
template <class Work>
decltype(auto) withVulkanErrorsExplained(Work&& work) {
    try {
        return std::forward<Work>(work)();
    } catch (const vk::SystemError& e) {
        throw RenderError(describeVulkanError(e));
    }
}

}  // namespace pbr::gpu
