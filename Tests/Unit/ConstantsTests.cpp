// The constant block: C++ and GLSL must agree on every offset, and the core must fill it from the
// frame setup.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>

#include "Core/FrameConstants.h"
#include "ProceduralScene.h"

namespace hbao {
namespace {

using shader::HBAOFrameConstants;

// How the test shader reads a member, so that reflection lists it.
enum class Kind { Scalar, Vec2, Vec3, Vec4 };

struct Member {
    const char* name;
    size_t offset;
    Kind kind;
};

#define HBAO_MEMBER(name, kind)                         \
    Member {                                            \
#name, offsetof(HBAOFrameConstants, name), kind \
    }
const Member kMembers[] = {
    HBAO_MEMBER(fullSize, Kind::Vec2),
    HBAO_MEMBER(invFullSize, Kind::Vec2),
    HBAO_MEMBER(quarterSize, Kind::Vec2),
    HBAO_MEMBER(invQuarterSize, Kind::Vec2),
    HBAO_MEMBER(viewportOrigin, Kind::Vec2),
    HBAO_MEMBER(outputSampleCount, Kind::Scalar),
    HBAO_MEMBER(stepCount, Kind::Scalar),
    HBAO_MEMBER(depthScale, Kind::Scalar),
    HBAO_MEMBER(depthAtSky, Kind::Scalar),
    HBAO_MEMBER(depthRangeMin, Kind::Scalar),
    HBAO_MEMBER(invDepthRangeSpan, Kind::Scalar),
    HBAO_MEMBER(skySign, Kind::Scalar),
    HBAO_MEMBER(skyThreshold, Kind::Scalar),
    HBAO_MEMBER(farViewDepth, Kind::Scalar),
    HBAO_MEMBER(minViewDepth, Kind::Scalar),
    HBAO_MEMBER(uvToViewScale, Kind::Vec2),
    HBAO_MEMBER(uvToViewOffset, Kind::Vec2),
    HBAO_MEMBER(radiusSquared, Kind::Scalar),
    HBAO_MEMBER(invRadiusSquared, Kind::Scalar),
    HBAO_MEMBER(radiusToScreen, Kind::Scalar),
    HBAO_MEMBER(bias, Kind::Scalar),
    HBAO_MEMBER(smallScaleWeight, Kind::Scalar),
    HBAO_MEMBER(largeScaleWeight, Kind::Scalar),
    HBAO_MEMBER(powerExponent, Kind::Scalar),
    HBAO_MEMBER(sampleWeight, Kind::Scalar),
    HBAO_MEMBER(backgroundRadiusPixels, Kind::Scalar),
    HBAO_MEMBER(foregroundRadiusPixels, Kind::Scalar),
    HBAO_MEMBER(thresholdMaxViewDepth, Kind::Scalar),
    HBAO_MEMBER(thresholdSharpness, Kind::Scalar),
    HBAO_MEMBER(blurFalloff, Kind::Scalar),
    HBAO_MEMBER(blurSharpness, Kind::Scalar),
    HBAO_MEMBER(blurForegroundSharpness, Kind::Scalar),
    HBAO_MEMBER(blurRadius, Kind::Scalar),
    HBAO_MEMBER(profileForegroundDepth, Kind::Scalar),
    HBAO_MEMBER(profileBackgroundDepth, Kind::Scalar),
    HBAO_MEMBER(profileInvSpan, Kind::Scalar),
    HBAO_MEMBER(padding0, Kind::Scalar),
    HBAO_MEMBER(normalRow0, Kind::Vec3),
    HBAO_MEMBER(normalDecodeScale, Kind::Scalar),
    HBAO_MEMBER(normalRow1, Kind::Vec3),
    HBAO_MEMBER(normalDecodeBias, Kind::Scalar),
    HBAO_MEMBER(normalRow2, Kind::Vec3),
    HBAO_MEMBER(padding1, Kind::Scalar),
    HBAO_MEMBER(blendConstant, Kind::Vec4),
    HBAO_MEMBER(tileGrid, Kind::Vec2),
    HBAO_MEMBER(tileCount, Kind::Scalar),
    HBAO_MEMBER(padding2, Kind::Scalar),
};
#undef HBAO_MEMBER

// The slice jitter array's members, at element 0 (directionPairs: its first row).
const Member kJitterMembers[] = {
    {"directionPairs", offsetof(shader::HBAOSliceJitter, directionPairs), Kind::Vec4},
    {"startOffset", offsetof(shader::HBAOSliceJitter, startOffset), Kind::Scalar},
    {"padding0", offsetof(shader::HBAOSliceJitter, padding0), Kind::Scalar},
    {"padding1", offsetof(shader::HBAOSliceJitter, padding1), Kind::Scalar},
    {"padding2", offsetof(shader::HBAOSliceJitter, padding2), Kind::Scalar},
};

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
            switch (m.kind) {
                case Kind::Scalar:
                    out << "  s.x += float(hbao." << m.name << ");\n";
                    break;
                case Kind::Vec2:
                    out << "  s.xy += vec2(hbao." << m.name << ");\n";
                    break;
                case Kind::Vec3:
                    out << "  s.xyz += hbao." << m.name << ";\n";
                    break;
                case Kind::Vec4:
                    out << "  s += hbao." << m.name << ";\n";
                    break;
            }
        }
        for (const Member& m : kJitterMembers) {
            if (m.kind == Kind::Vec4)
                out << "  s += hbao.sliceJitter[15]." << m.name << "[3];\n";
            else
                out << "  s.x += hbao.sliceJitter[15]." << m.name << ";\n";
        }
        out << "  result = s;\n}\n";
    }
    const std::filesystem::path log = dir / "reflection.txt";
    const std::string command = std::string(HBAO_GLSLANG_VALIDATOR) + " -V -q -I" +
                                HBAO_SHADERS_DIR + " -o " + (dir / "layout.spv").string() + " " +
                                shader.string() + " > " + log.string() + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "glslangValidator failed; see " << log;

    // Lines look like "hbao.bias: offset 108, type 1406, ...", "hbao.sliceJitter.cosAngle:
    // offset 256, ..., topLevelArrayStride 16" and "HBAOConstantsBlock: offset -1, type ffffffff,
    // size 512, ...".
    std::ifstream in(log);
    std::map<std::string, long> offsets, strides;
    long blockSize = -1;
    std::string reflection, line;
    const auto numberAfter = [](const std::string& text, const std::string& key) {
        const size_t at = text.find(key);
        return at == std::string::npos ? -1L : std::stol(text.substr(at + key.size()));
    };
    while (std::getline(in, line)) {
        reflection += line + "\n";
        if (line.rfind("hbao.", 0) == 0) {
            const std::string name = line.substr(5, line.find(':') - 5);
            offsets[name] = numberAfter(line, "offset ");
            strides[name] = numberAfter(line, "topLevelArrayStride ");
        } else if (line.rfind("HBAOConstantsBlock:", 0) == 0) {
            blockSize = numberAfter(line, "size ");
        }
    }
    for (const Member& m : kMembers) {
        ASSERT_TRUE(offsets.count(m.name)) << m.name << " missing from:\n" << reflection;
        EXPECT_EQ(offsets[m.name], static_cast<long>(m.offset)) << m.name;
    }
    for (const Member& m : kJitterMembers) {
        const std::string name = std::string("sliceJitter.") + m.name;
        ASSERT_TRUE(offsets.count(name)) << name << " missing from:\n" << reflection;
        EXPECT_EQ(offsets[name],
                  static_cast<long>(offsetof(HBAOFrameConstants, sliceJitter) + m.offset))
            << name;
        EXPECT_EQ(strides[name], static_cast<long>(sizeof(shader::HBAOSliceJitter))) << name;
    }
    // The direction rows are one vec4 apart in GLSL as in C++.
    EXPECT_NE(reflection.find("hbao.sliceJitter.directionPairs: offset"), std::string::npos);
    EXPECT_NE(reflection.find("arrayStride " + std::to_string(sizeof(shader::vec4)) +
                              ", topLevelArrayStride"),
              std::string::npos)
        << reflection;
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
    EXPECT_EQ(c.fullSize.x, 90.0f);
    EXPECT_EQ(c.quarterSize.y, 16.0f);
    EXPECT_EQ(c.viewportOrigin.x, 4u);
    EXPECT_EQ(c.stepCount, 8u);
    EXPECT_FLOAT_EQ(c.radiusSquared, 9.0f);  // (1.5 m * 2 units/m)^2
    EXPECT_FLOAT_EQ(c.bias, 0.2f);
    EXPECT_FLOAT_EQ(c.smallScaleWeight, 2.0f / 0.8f);
    EXPECT_FLOAT_EQ(c.sampleWeight, 1.0f / 64.0f);
    EXPECT_FLOAT_EQ(c.depthScale, static_cast<float>(setup.projection.depthScale));
    EXPECT_EQ(c.skySign, -1.0f) << "reversed: sky where d' <= 0";
    EXPECT_FLOAT_EQ(c.blurSharpness, 8.0f) << "blur sharpness 16 / 2 units per metre";
    EXPECT_EQ(c.tileGrid.x, 3u) << "90 pixels: three 32-pixel tiles";
    EXPECT_EQ(c.tileCount, 6u);
    EXPECT_FLOAT_EQ(c.sliceJitter[3].startOffset,
                    static_cast<float>(core::SliceJitters()[3].startOffset));
    // Direction 5 of slice 3: row 2's second half, the core's rotated direction.
    EXPECT_FLOAT_EQ(c.sliceJitter[3].directionPairs[2].z,
                    static_cast<float>(core::SliceJitters()[3].directions[5][0]));
    EXPECT_FLOAT_EQ(c.sliceJitter[3].directionPairs[2].w,
                    static_cast<float>(core::SliceJitters()[3].directions[5][1]));
}

// Valid inputs can give values no float holds: they arrive as the largest float, never as an
// infinity (some shader compilers assume finite constants).
TEST(Constants, ValuesPastTheLargestFloatArriveAsTheLargestFloat) {
    const scenes::Camera camera =
        scenes::LookAt(scenes::Convention::InfiniteFar, {0, 2, -4}, {0, 0, 2}, 60, 1.5, 0.1, 100);
    core::FrameDesc frame;
    frame.depth.projection = scenes::ToProjection(camera);
    frame.depthTexture = frame.outputTexture = TextureInfo{96, 64, 1};
    Parameters p;
    // The least radius in pixels is the projected radius at this depth: about 1e46 pixels.
    p.backgroundAO.enable = true;
    p.backgroundAO.backgroundViewDepth = std::numeric_limits<float>::denorm_min();
    core::FrameSetup setup;
    const Result r = core::PrepareFrame(frame, p, &setup);
    ASSERT_TRUE(r.Ok()) << r.detail;
    ASSERT_GT(setup.backgroundRadiusPixels, double{FLT_MAX});
    ASSERT_TRUE(std::isinf(setup.projection.farPlane));
    HBAOFrameConstants c{};
    core::BuildFrameConstants(setup, frame.output, &c);
    EXPECT_EQ(c.backgroundRadiusPixels, FLT_MAX);
    EXPECT_EQ(c.farViewDepth, FLT_MAX);
}

}  // namespace
}  // namespace hbao
