// The mini-engine's own limits on large frames: a frame whose readback buffer exceeds the device's
// largest allocation is refused before anything is made, naming the size, the bytes and the
// limit, and the engine renders on afterwards; the wait for a frame grows with its pixels, so that
// a large frame on a CPU device is not taken for a hung GPU.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <hbao_plugin/ConsoleCommands.h>

#include "CommandLine.h"
#include "RenderDevice.h"
#include "SceneRenderer.h"

namespace hbao::mini {
namespace {

constexpr uint64_t kLavapipeMaxAllocation = uint64_t{1} << 31;  // its maxMemoryAllocationSize

TEST(MiniEngineLimits, ReadbackOfTheLargestSquareThatFitsIsAccepted) {
    EXPECT_EQ(ReadbackBytes(8192, 8192), uint64_t{8192} * 8192 * 24);
    EXPECT_EQ(ReadbackRefusal(8192, 8192, kLavapipeMaxAllocation), "");
    // 9459^2 texels of 24 bytes are 2147344344 bytes, 9460^2 are 2147798400.
    EXPECT_EQ(ReadbackRefusal(9459, 9459, kLavapipeMaxAllocation), "");
    EXPECT_EQ(ReadbackRefusal(16384, 1, kLavapipeMaxAllocation), "");
}

TEST(MiniEngineLimits, ReadbackPastTheLargestAllocationIsRefusedNamingSizeBytesAndLimit) {
    const std::string refused = ReadbackRefusal(9460, 9460, kLavapipeMaxAllocation);
    EXPECT_NE(refused.find("a 9460x9460 frame"), std::string::npos) << refused;
    EXPECT_NE(refused.find("needs 2147798400 bytes (2.00 GiB)"), std::string::npos) << refused;
    EXPECT_NE(refused.find("maxMemoryAllocationSize, 2147483648 bytes"), std::string::npos)
        << refused;
    EXPECT_NE(refused.find("the largest square frame that fits is 9459x9459"), std::string::npos)
        << refused;
    EXPECT_NE(ReadbackRefusal(16384, 16384, kLavapipeMaxAllocation), "");
    EXPECT_NE(ReadbackRefusal(16384, 16384, 0), "");
}

// The engine asks the device it runs on: the first square past its limit is refused at the first
// frame of that size, and the engine keeps rendering the size it had.
TEST(MiniEngineLimits, AFrameTooLargeToReadBackIsRefusedAndTheEngineRendersOn) {
    GltfScene scene;
    const auto engine = StartEngineWithScene(BundledScenePath(), &scene, true);
    const uint64_t limit = engine->Device().maxAllocationBytes();
    const auto side = static_cast<uint32_t>(std::sqrt(double(limit / 24))) + 1;
    const uint32_t largest = engine->Device().properties().limits.maxImageDimension2D;
    if (side > largest) {
        // A device whose largest allocation holds the readback of its largest image (GPUs with
        // several GiB a block) has no square to refuse: there the check must refuse nothing.
        EXPECT_EQ(ReadbackRefusal(largest, largest, limit), "");
        return;
    }

    FrameRequest request;
    std::string why;
    ASSERT_TRUE(ChooseCamera(scene, "overview", 16.0 / 9.0, &request.camera, &why)) << why;
    request.width = 64;
    request.height = 36;
    request.readBack = true;
    ASSERT_TRUE(engine->RenderFrame(request).status.Ok());

    // Should the refusal go, the frame costs only the scene's targets: no AO, no readback.
    FrameRequest large = request;
    large.width = large.height = side;
    large.readBack = false;
    ASSERT_TRUE(plugin::ExecuteCommand(engine->Plugin().Console(), "r.HBAO.Enable 0",
                                       plugin::SetBy::Console)
                    .ok);
    try {
        engine->RenderFrame(large);
        ADD_FAILURE() << side << "x" << side << " was accepted";
    } catch (const VulkanError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(std::to_string(side) + "x" + std::to_string(side)),
                  std::string::npos)
            << message;
        EXPECT_NE(message.find("maxMemoryAllocationSize, " + std::to_string(limit) + " bytes"),
                  std::string::npos)
            << message;
    }

    ASSERT_TRUE(plugin::ExecuteCommand(engine->Plugin().Console(), "r.HBAO.Enable 1",
                                       plugin::SetBy::Console)
                    .ok);
    const FrameResult after = engine->RenderFrame(request);
    ASSERT_TRUE(after.status.Ok());
    EXPECT_EQ(after.images.ao.width, 64u);
    EXPECT_EQ(after.images.ao.height, 36u);
    EXPECT_TRUE(engine->DriverMessages().empty()) << engine->DriverMessages().front();
}

// lavapipe on two cores kept the queue busy for over a minute with the main job's 8192x8192
// frame on a busy machine: its wait must leave several times that.
TEST(MiniEngineLimits, TheWaitForAFrameGrowsWithItsPixels) {
    EXPECT_EQ(DefaultGpuTimeoutSeconds({}), 60.0);
    EXPECT_LT(DefaultGpuTimeoutSeconds({640, 360}), 62.0);
    EXPECT_GE(DefaultGpuTimeoutSeconds({8192, 8192}), 5 * 60.0);
    EXPECT_GT(DefaultGpuTimeoutSeconds({16384, 16384}), DefaultGpuTimeoutSeconds({8192, 8192}));
}

}  // namespace
}  // namespace hbao::mini
