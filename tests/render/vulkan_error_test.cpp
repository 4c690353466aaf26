// Vulkan failures are explained: the failing call, what the error means and what to do.
#include "gpu/vulkan_error.h"

#include <gtest/gtest.h>

namespace {

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(VulkanError, OutOfDeviceMemoryNamesTheCallAndTheRemedy) {
    const std::string m =
        pbr::gpu::describeVulkanError(vk::OutOfDeviceMemoryError("vk::Image::bindMemory"));
    EXPECT_TRUE(contains(m, "out of device memory")) << m;
    EXPECT_TRUE(contains(m, "vk::Image::bindMemory")) << m;
    EXPECT_TRUE(contains(m, "smaller size")) << m;
}

TEST(VulkanError, DeviceLostSaysTheProcessCannotGoOn) {
    const std::string m = pbr::gpu::describeVulkanError(vk::DeviceLostError("vk::Queue::submit2"));
    EXPECT_TRUE(contains(m, "device was lost")) << m;
    EXPECT_TRUE(contains(m, "vk::Queue::submit2")) << m;
}

TEST(VulkanError, WrapperTurnsVulkanErrorsIntoRenderErrors) {
    EXPECT_THROW(pbr::gpu::withVulkanErrorsExplained(
                     []() -> int { throw vk::OutOfHostMemoryError("vk::f"); }),
                 pbr::RenderError);
    EXPECT_EQ(pbr::gpu::withVulkanErrorsExplained([] { return 7; }), 7);
}

}  // namespace
