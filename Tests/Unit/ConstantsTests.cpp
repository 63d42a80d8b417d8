// The constant block: C++ and GLSL must agree on every offset, and the core must fill it from the
// frame setup.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "Core/FrameConstants.h"
#include "ProceduralScene.h"

namespace hbao {
namespace {

using shader::HBAOFrameConstants;

struct Member {
    const char* name;
    size_t offset;
};

#define HBAO_MEMBER(name) Member{#name, offsetof(HBAOFrameConstants, name)}
const Member kMembers[] = {
    HBAO_MEMBER(fullResolution), HBAO_MEMBER(quarterResolution), HBAO_MEMBER(viewportOrigin),
    HBAO_MEMBER(depthLinearize), HBAO_MEMBER(depthSky),          HBAO_MEMBER(uvToView),
    HBAO_MEMBER(aoRadius),       HBAO_MEMBER(aoWeights),         HBAO_MEMBER(aoDepthScaling),
    HBAO_MEMBER(blur),           HBAO_MEMBER(blurProfile),       HBAO_MEMBER(normalMatrix0),
    HBAO_MEMBER(normalMatrix1),  HBAO_MEMBER(normalMatrix2),     HBAO_MEMBER(blendConstant),
    HBAO_MEMBER(sliceJitter),
};
#undef HBAO_MEMBER

TEST(Constants, GlslStd140LayoutMatchesCpp) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hbao_layout_test";
    std::filesystem::create_directories(dir);
    const std::filesystem::path shader = dir / "layout.comp";
    {
        std::ofstream out(shader);
        out << "#version 450\n#extension GL_GOOGLE_include_directive : require\n"
               "#include \"HBAOShared.h\"\n"
               "layout(std140, binding = 0) uniform HBAOConstantsBlock { HBAOFrameConstants "
               "hbao; };\n"
               "layout(std430, binding = 1) buffer Out { vec4 result; };\n"
               "layout(local_size_x = 1) in;\nvoid main() {\n  vec4 s = vec4(0);\n";
        // Reflection lists only the members a shader uses: use them all.
        for (const Member& m : kMembers) out << "  s += vec4(hbao." << m.name << (std::string(m.name) == "sliceJitter" ? "[15]" : "") << ");\n";
        out << "  result = s;\n}\n";
    }
    const std::filesystem::path log = dir / "reflection.txt";
    const std::string command = std::string(HBAO_GLSLANG_VALIDATOR) + " -V -q -I" +
                                HBAO_SHADERS_DIR + " -o " + (dir / "layout.spv").string() + " " +
                                shader.string() + " > " + log.string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "glslangValidator failed; see " << log;

    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    std::map<std::string, long> offsets;
    const std::regex member(R"(hbao\.(\w+): offset (\d+))");
    const std::string reflection = text.str();
    for (std::sregex_iterator it(reflection.begin(), reflection.end(), member), end; it != end; ++it)
        offsets[(*it)[1]] = std::stol((*it)[2]);
    for (const Member& m : kMembers) {
        ASSERT_TRUE(offsets.count(m.name)) << m.name << " missing from:\n" << reflection;
        EXPECT_EQ(offsets[m.name], static_cast<long>(m.offset)) << m.name;
    }
    std::smatch block;
    ASSERT_TRUE(std::regex_search(reflection, block,
                                  std::regex(R"(HBAOConstantsBlock: offset -?\d+, type \w+, size (\d+))")));
    EXPECT_EQ(std::stol(block[1]), static_cast<long>(sizeof(HBAOFrameConstants)));
}

TEST(Constants, AreFilledFromTheFrameSetup) {
    const scenes::Camera camera =
        scenes::LookAt(scenes::Convention::ReversedZ, {0, 2, -4}, {0, 0, 2}, 60, 1.5, 0.1, 100);
    core::FrameDesc frame;
    frame.depth.projection = scenes::ToProjection(camera);
    frame.depth.metersToViewSpaceUnits = 2.0f;
    frame.depth.viewport = Viewport{true, 4, 2, 90, 61, 0.0f, 1.0f};
    frame.depthTexture = frame.outputTexture = TextureInfo{96, 64, 1};
    Parameters p;
    p.radius = 1.5f;
    p.bias = 0.2f;
    p.stepCount = StepCount::Eight;
    core::FrameSetup setup;
    ASSERT_TRUE(core::PrepareFrame(frame, p, &setup).Ok());
    HBAOFrameConstants c{};
    core::BuildFrameConstants(setup, frame.output, &c);
    EXPECT_EQ(c.fullResolution.x, 90.0f);
    EXPECT_EQ(c.quarterResolution.y, 16.0f);
    EXPECT_EQ(c.viewportOrigin.x, 4u);
    EXPECT_EQ(c.viewportOrigin.w, 8u);
    EXPECT_FLOAT_EQ(c.aoRadius.x, 9.0f);  // (1.5 m * 2 units/m)^2
    EXPECT_FLOAT_EQ(c.aoRadius.w, 0.2f);
    EXPECT_FLOAT_EQ(c.aoWeights.x, 2.0f / 0.8f);
    EXPECT_FLOAT_EQ(c.aoWeights.w, 1.0f / 64.0f);
    EXPECT_FLOAT_EQ(c.depthLinearize.x, static_cast<float>(setup.projection.depthScale));
    EXPECT_EQ(c.depthSky.x, -1.0f) << "reversed: sky where d' <= 0";
    EXPECT_FLOAT_EQ(c.blur.y, 8.0f) << "blur sharpness 16 / 2 units per metre";
    EXPECT_FLOAT_EQ(c.sliceJitter[3].z, static_cast<float>(core::SliceJitters()[3].startOffset));
}

}  // namespace
}  // namespace hbao
