// In steady state a GL RenderAO call creates no GL object and makes no C++ allocation: programs
// and targets are made on the first call of a configuration and size, then reused. Checked on
// the path under test (HBAO_GL_TEST_PATH=fragment forces the fragment path), for an AO view and a
// custom-blend view (the composite draw), alternating.
#include <gtest/gtest.h>
#include <hbao/GL.h>

#include <cstdlib>
#include <cstring>

#include "AllocationCounter.h"
#include "GLTestDevice.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

TEST(GLSteadyState, RenderAOCreatesAndAllocatesNothing) {
    GLTestDevice d;
    ASSERT_TRUE(d.ok()) << d.error();
    constexpr uint32_t kWidth = 96, kHeight = 64;
    const scenes::Camera camera = scenes::LookAt(scenes::Convention::GL, {-2, 3, -6}, {0, 1, 4}, 60,
                                                 double(kWidth) / kHeight, 0.1, 100);
    const scenes::RenderedScene scene =
        scenes::Render(scenes::Courtyard(), camera, {kWidth, kHeight, 1, 0.0f, 1.0f});
    const GLuint depth = d.CreateTexture2D(GL_DEPTH_COMPONENT32F, kWidth, kHeight,
                                           scene.hardwareDepth.texels.data(), 1);
    const GLuint out = d.CreateTexture2D(GL_RGBA16F, kWidth, kHeight);
    const GLuint framebuffer = d.CreateFramebuffer(out);

    gl::ContextCreateInfo info;
    info.getProcAddress = &GLTestDevice::GetProcAddress;
    info.enableTimestamps = true;
    const char* path = std::getenv("HBAO_GL_TEST_PATH");
    info.forceFragmentPath = path != nullptr && std::strcmp(path, "fragment") == 0;
    gl::Context* context = nullptr;
    ASSERT_TRUE(gl::CreateContext(info, &context).Ok());
    gl::InputData input;
    input.depth.projection = scenes::ToProjection(camera);
    input.depthTexture = {GL_TEXTURE_2D, depth, {kWidth, kHeight, 1}};
    gl::OutputData ao, custom;
    ao.target.framebuffer = custom.target.framebuffer = framebuffer;
    ao.target.info = custom.target.info = {kWidth, kHeight, 1};
    custom.desc.blendMode = BlendMode::Custom;
    Parameters parameters;
    parameters.radius = 2.0f;

    // Warm-up: each configuration once.
    ASSERT_TRUE(context->RenderAO(input, parameters, ao).Ok());
    ASSERT_TRUE(context->RenderAO(input, parameters, custom).Ok());
    d.Finish();
    const ContextStatistics before = context->GetStatistics();
    PassTimings timings;
    StartCountingAllocations();
    bool ok = true;
    for (int i = 0; i < 20 && ok; ++i) {
        ok = context->RenderAO(input, parameters, i % 2 == 0 ? ao : custom).Ok();
        ok = ok && context->GetTimings(&timings).Ok();
    }
    const size_t allocations = StopCountingAllocations();
    ASSERT_TRUE(ok);
    const ContextStatistics after = context->GetStatistics();
    EXPECT_EQ(allocations, 0u) << "C++ allocations in 20 steady-state RenderAO calls";
    EXPECT_EQ(after.pipelinesCreated, before.pipelinesCreated);
    EXPECT_EQ(after.imagesCreated, before.imagesCreated);
    EXPECT_EQ(after.memoryAllocations, before.memoryAllocations);
    EXPECT_EQ(after.renderCalls, before.renderCalls + 20);
    std::printf("  %s path: %llu programs, %llu targets after warm-up; 0 new in 20 calls\n",
                info.forceFragmentPath ? "fragment" : "compute",
                static_cast<unsigned long long>(after.pipelinesCreated),
                static_cast<unsigned long long>(after.imagesCreated));
    context->Release();
    d.DeleteFramebuffer(framebuffer);
    d.DeleteTexture(depth);
    d.DeleteTexture(out);
    EXPECT_TRUE(d.messages().empty());
}

}  // namespace
}  // namespace hbao::testing
