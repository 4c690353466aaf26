#include "gpu/vulkan_error.h"

namespace pbr::gpu {

std::string describeVulkanError(const vk::SystemError& error) {
    const std::string call = error.what();  // "vk::Image::bindMemory: ErrorOutOfDeviceMemory"
    switch (vk::Result(error.code().value())) {
        case vk::Result::eErrorOutOfDeviceMemory:
            return "out of device memory (" + call +
                   "): the frame and the scene need more than the device has; use a smaller size "
                   "or "
                   "--msaa 1, smaller textures or fewer models";
        case vk::Result::eErrorOutOfHostMemory:
            return "out of host memory (" + call +
                   "): free memory or render a smaller frame or scene";
        case vk::Result::eErrorDeviceLost:
            return "the Vulkan device was lost (" + call +
                   "): the driver crashed, the GPU was reset or a frame took too long; nothing "
                   "more "
                   "can be rendered in this process (outputs already written are complete)";
        default:
            return "Vulkan error (" + call + ")";
    }
}

}  // namespace pbr::gpu
