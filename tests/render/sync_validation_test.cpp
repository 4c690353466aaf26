// --validate includes synchronization validation: two copies into one buffer with no barrier
// between them (a write-after-write hazard) must be reported, and with the barrier they are not.
#include <gtest/gtest.h>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/resources.h"

namespace {

void copyTwice(pbr::gpu::Context& ctx, bool withBarrier) {
    using Usage = vk::BufferUsageFlagBits;
    const pbr::gpu::Buffer source = pbr::gpu::createHostBuffer(ctx, 256, Usage::eTransferSrc);
    const pbr::gpu::Buffer target = pbr::gpu::createHostBuffer(ctx, 256, Usage::eTransferDst);
    ctx.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
        const vk::BufferCopy region{.size = 256};
        cmd.copyBuffer(*source.buffer, *target.buffer, region);
        if (withBarrier) {
            const vk::MemoryBarrier2 barrier{.srcStageMask = vk::PipelineStageFlagBits2::eCopy,
                                             .srcAccessMask = vk::AccessFlagBits2::eTransferWrite,
                                             .dstStageMask = vk::PipelineStageFlagBits2::eCopy,
                                             .dstAccessMask = vk::AccessFlagBits2::eTransferWrite};
            cmd.pipelineBarrier2({.memoryBarrierCount = 1, .pMemoryBarriers = &barrier});
        }
        cmd.copyBuffer(*source.buffer, *target.buffer, region);
    });
}

TEST(SyncValidation, AMissingBarrierIsAValidationError) {
    pbr::gpu::Context ctx({.validate = true});
    EXPECT_NO_THROW(copyTwice(ctx, true));
    try {
        copyTwice(ctx, false);
        FAIL() << "a write-after-write hazard went unreported: synchronization validation is off";
    } catch (const pbr::RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("SYNC-HAZARD-WRITE-AFTER-WRITE"), std::string::npos)
            << e.what();
    }
}

}  // namespace
