// Every public header compiles on its own (the D3D ones without the Windows SDK) and the RHI
// context interfaces share the common one.
#include <gtest/gtest.h>
#include <hbao/D3D11.h>
#include <hbao/D3D12.h>
#include <hbao/GL.h>
#include <hbao/HBAO.h>
#include <hbao/Vulkan.h>

#include <type_traits>

namespace hbao {
namespace {

TEST(PublicHeaders, EveryRhiContextIsAContextBase) {
    static_assert(std::is_base_of_v<ContextBase, vk::Context>);
    static_assert(std::is_base_of_v<ContextBase, gl::Context>);
    static_assert(std::is_base_of_v<ContextBase, d3d11::Context>);
    static_assert(std::is_base_of_v<ContextBase, d3d12::Context>);
    static_assert(std::is_abstract_v<vk::Context>);
    // Contexts are released, never deleted by the application.
    static_assert(!std::is_destructible_v<vk::Context>);
    EXPECT_EQ(vk::ContextCreateInfo{}.headerVersion.minor, kHeaderVersion.minor);
}

// The defaults are the original's, as ALGORITHM.md lists them.
TEST(PublicHeaders, ParameterDefaultsAreTheOriginals) {
    const Parameters p;
    EXPECT_EQ(p.radius, 1.0f);
    EXPECT_EQ(p.bias, 0.1f);
    EXPECT_EQ(p.smallScaleAO, 1.0f);
    EXPECT_EQ(p.largeScaleAO, 1.0f);
    EXPECT_EQ(p.powerExponent, 2.0f);
    EXPECT_FALSE(p.foregroundAO.enable);
    EXPECT_FALSE(p.backgroundAO.enable);
    EXPECT_EQ(p.depthStorage, DepthStorage::FP16);
    EXPECT_EQ(p.depthClampMode, DepthClampMode::ClampToEdge);
    EXPECT_FALSE(p.depthThreshold.enable);
    EXPECT_EQ(p.depthThreshold.sharpness, 100.0f);
    EXPECT_TRUE(p.blur.enable);
    EXPECT_EQ(p.blur.radius, BlurRadius::Four);
    EXPECT_EQ(p.blur.sharpness, 16.0f);
    EXPECT_FALSE(p.blur.sharpnessProfile.enable);
    EXPECT_EQ(p.blur.sharpnessProfile.foregroundSharpnessScale, 4.0f);
    EXPECT_EQ(p.blur.sharpnessProfile.backgroundViewDepth, 1.0f);
    EXPECT_EQ(p.stepCount, StepCount::Four);
    EXPECT_FALSE(p.enableDualLayerAO);
    EXPECT_TRUE(ValidateParameters(p).Ok());
    const DepthDesc d;
    EXPECT_EQ(d.metersToViewSpaceUnits, 1.0f);
    const NormalDesc n;
    EXPECT_EQ(n.decodeScale, 1.0f);
    EXPECT_EQ(n.decodeBias, 0.0f);
}

}  // namespace
}  // namespace hbao
