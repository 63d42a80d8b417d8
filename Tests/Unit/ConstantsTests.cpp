// The constant block: C++ and GLSL must agree on every offset, and the core must fill it from the
// frame setup.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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

#define HBAO_MEMBER(name)                         \
    Member {                                      \
#name, offsetof(HBAOFrameConstants, name) \
    }
const Member kMembers[] = {
    HBAO_MEMBER(fullResolution), HBAO_MEMBER(quarterResolution), HBAO_MEMBER(viewportOrigin),
    HBAO_MEMBER(depthLinearize), HBAO_MEMBER(depthSky),          HBAO_MEMBER(uvToView),
    HBAO_MEMBER(aoRadius),       HBAO_MEMBER(aoWeights),         HBAO_MEMBER(aoDepthScaling),
    HBAO_MEMBER(blur),           HBAO_MEMBER(blurProfile),       HBAO_MEMBER(normalMatrix0),
    HBAO_MEMBER(normalMatrix1),  HBAO_MEMBER(normalMatrix2),     HBAO_MEMBER(blendConstant),
    HBAO_MEMBER(tiles),          HBAO_MEMBER(sliceJitter),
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
        for (const Member& m : kMembers) {
            const bool array = std::string(m.name) == "sliceJitter";
            out << "  s += vec4(hbao." << m.name << (array ? "[15]" : "") << ");\n";
        }
        out << "  result = s;\n}\n";
    }
    const std::filesystem::path log = dir / "reflection.txt";
    const std::string command = std::string(HBAO_GLSLANG_VALIDATOR) + " -V -q -I" +
                                HBAO_SHADERS_DIR + " -o " + (dir / "layout.spv").string() + " " +
                                shader.string() + " > " + log.string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "glslangValidator failed; see " << log;

    // Lines look like "hbao.aoRadius: offset 96, type 8b52, ..." and
    // "HBAOConstantsBlock: offset -1, type ffffffff, size 528, ...".
    std::ifstream in(log);
    std::map<std::string, long> offsets;
    long blockSize = -1;
    std::string reflection, line;
    const auto numberAfter = [](const std::string& text, const std::string& key) {
        const size_t at = text.find(key);
        return at == std::string::npos ? -1L : std::stol(text.substr(at + key.size()));
    };
    while (std::getline(in, line)) {
        reflection += line + "\n";
        if (line.rfind("hbao.", 0) == 0) {
            offsets[line.substr(5, line.find(':') - 5)] = numberAfter(line, "offset ");
        } else if (line.rfind("HBAOConstantsBlock:", 0) == 0) {
            blockSize = numberAfter(line, "size ");
        }
    }
    for (const Member& m : kMembers) {
        ASSERT_TRUE(offsets.count(m.name)) << m.name << " missing from:\n" << reflection;
        EXPECT_EQ(offsets[m.name], static_cast<long>(m.offset)) << m.name;
    }
    EXPECT_EQ(blockSize, static_cast<long>(sizeof(HBAOFrameConstants))) << reflection;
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
