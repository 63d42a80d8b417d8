#include "Core/Validation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>

#include <hbao/ParameterRanges.h>

#include "Core/ResultBuilder.h"

namespace hbao::core {
namespace {

// The shortest text that reads back as exactly `number`, so that a refused value and the bound
// it crosses never print alike (0.50000006 against 0.5, FLT_MAX against 3.4e38). Into a caller's
// buffer: building a refusal allocates nothing.
template <typename Number>
const char* Exact(Number number, char (&buffer)[32]) {
    *std::to_chars(buffer, buffer + sizeof(buffer) - 1, number).ptr = '\0';
    return buffer;
}

// Checks `value` is finite and within [low, high] (or (low, high] when lowOpen).
Result CheckRange(const char* field, float value, double low, double high, bool lowOpen = false) {
    if (!std::isfinite(value)) {
        return Fail(Status::ParameterNotFinite, "%s = %g is not finite", field, value);
    }
    const bool belowLow = lowOpen ? !(value > low) : !(value >= low);
    if (belowLow || value > high) {
        char valueText[32], lowText[32], highText[32];
        return Fail(Status::ParameterOutOfRange, "%s = %s is outside %s%s, %s]", field,
                    Exact(value, valueText), lowOpen ? "(" : "[", Exact(low, lowText),
                    Exact(high, highText));
    }
    return Success();
}

// An enum field's values as a refusal lists them: "2 or 4".
std::string ListValues(std::span<const uint32_t> values) {
    std::string list;
    for (size_t i = 0; i < values.size(); ++i) {
        list += i == 0 ? "" : i + 1 == values.size() ? " or " : ", ";
        list += std::to_string(values[i]);
    }
    return list;
}

Result CheckParameter(const ParameterRange& range, const Parameters& p) {
    const double value = range.get(p);
    switch (range.type) {
        case ParameterType::Bool:
            return Success();
        case ParameterType::Enum:
            for (uint32_t accepted : range.values)
                if (value == accepted) return Success();
            return Fail(Status::InvalidEnumValue, "%s = %u (%s)", range.path,
                        static_cast<unsigned>(value), ListValues(range.values).c_str());
        case ParameterType::Float:
            break;
    }
    // The field a bound comes from precedes this one in the table, so it has passed its own check.
    const double low = range.greaterThan == ParameterId::None
                           ? range.low
                           : FindParameterRange(range.greaterThan)->get(p);
    const bool lowOpen = range.lowOpen || range.greaterThan != ParameterId::None;
    return CheckRange(range.path, static_cast<float>(value), low, range.high, lowOpen);
}

bool IsValidFactor(BlendFactor factor) {
    return static_cast<uint32_t>(factor) <=
           static_cast<uint32_t>(BlendFactor::OneMinusConstantColor);
}
bool IsValidOp(BlendOp op) {
    return static_cast<uint32_t>(op) <= static_cast<uint32_t>(BlendOp::Max);
}

Result ValidateCustomBlend(const CustomBlendState& blend) {
    if (!IsValidFactor(blend.srcColorFactor) || !IsValidFactor(blend.dstColorFactor) ||
        !IsValidFactor(blend.srcAlphaFactor) || !IsValidFactor(blend.dstAlphaFactor)) {
        return Fail(Status::InvalidCustomBlendState,
                    "output.customBlend: a blend factor holds a value that names nothing");
    }
    if (!IsValidOp(blend.colorOp) || !IsValidOp(blend.alphaOp)) {
        return Fail(Status::InvalidCustomBlendState,
                    "output.customBlend: a blend op holds a value that names nothing");
    }
    if (blend.writeMask > 0xF) {
        return Fail(Status::InvalidCustomBlendState,
                    "output.customBlend.writeMask = 0x%x has bits above the four channels",
                    blend.writeMask);
    }
    for (int i = 0; i < 4; ++i) {
        if (!std::isfinite(blend.constantColor[i])) {
            return Fail(Status::InvalidCustomBlendState,
                        "output.customBlend.constantColor[%d] is not finite", i);
        }
    }
    return Success();
}

Result ValidateWorldToView(const Matrix4& matrix) {
    if (matrix.layout != MatrixLayout::RowMajor && matrix.layout != MatrixLayout::ColumnMajor) {
        return Fail(Status::InvalidEnumValue, "normals.worldToView.layout = %u",
                    static_cast<unsigned>(matrix.layout));
    }
    for (int i = 0; i < 16; ++i) {
        if (!std::isfinite(matrix.m[i])) {
            return Fail(Status::InvalidWorldToViewMatrix, "normals.worldToView.m[%d] is not finite",
                        i);
        }
    }
    const auto& m = matrix.m;
    auto at = [&](int r, int c) {
        return static_cast<double>(matrix.layout == MatrixLayout::RowMajor ? m[4 * r + c]
                                                                           : m[4 * c + r]);
    };
    const double det = at(0, 0) * (at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1)) -
                       at(0, 1) * (at(1, 0) * at(2, 2) - at(1, 2) * at(2, 0)) +
                       at(0, 2) * (at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0));
    double scale = 0.0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            scale = std::max(scale, std::abs(at(r, c)));
    if (!(std::abs(det) > 1e-9 * scale * scale * scale)) {
        return Fail(Status::InvalidWorldToViewMatrix,
                    "normals.worldToView: the upper 3x3 is singular (determinant %g)", det);
    }
    return Success();
}

}  // namespace

Result ValidateCustomHeap(const CustomHeap& heap) {
    if ((heap.allocate == nullptr) != (heap.deallocate == nullptr)) {
        return Fail(Status::NullArgument, "heap.%s is null but heap.%s is set",
                    heap.allocate == nullptr ? "allocate" : "deallocate",
                    heap.allocate == nullptr ? "deallocate" : "allocate");
    }
    return Success();
}

bool IsValidSampleCount(uint32_t sampleCount) {
    return sampleCount >= 1 && sampleCount <= 64 && (sampleCount & (sampleCount - 1)) == 0;
}

}  // namespace hbao::core

namespace hbao {

Result ValidateParameters(const Parameters& p) {
    for (const ParameterRange& range : ParameterRanges()) {
        if (!IsParameterInUse(p, range.id)) continue;
        const Result r = core::CheckParameter(range, p);
        if (!r) return r;
    }
    return core::Success();
}

namespace core {

Result ValidateFrameDesc(const FrameDesc& frame, const Parameters& parameters) {
    const DepthDesc& depth = frame.depth;
    if (depth.type != DepthType::HardwareDepths &&
        depth.type != DepthType::HardwareDepthsSubRange && depth.type != DepthType::ViewDepths) {
        return Fail(Status::InvalidEnumValue, "depth.type = %u", static_cast<unsigned>(depth.type));
    }
    if (!std::isfinite(depth.metersToViewSpaceUnits) || !(depth.metersToViewSpaceUnits > 0.0f)) {
        return Fail(Status::InvalidMetersToViewSpaceUnits, "depth.metersToViewSpaceUnits = %g",
                    depth.metersToViewSpaceUnits);
    }
    // The blur's sharpness is per view-space unit: a small metersToViewSpaceUnits can carry it
    // past the largest float, where the blur's weights turn NaN (kMaxBlurSharpness says why).
    if (parameters.blur.enable) {
        const BlurSharpnessProfile& profile = parameters.blur.sharpnessProfile;
        const double scale =
            profile.enable ? std::max(1.0f, profile.foregroundSharpnessScale) : 1.0;
        const double sharpness = scale * parameters.blur.sharpness / depth.metersToViewSpaceUnits;
        if (sharpness > kMaxFloat) {
            char sharpnessText[32], maxText[32];
            return Fail(Status::ParameterOutOfRange,
                        "parameters.blur.sharpness%s / depth.metersToViewSpaceUnits = %s exceeds "
                        "the largest float, %s",
                        profile.enable ? " * blur.sharpnessProfile.foregroundSharpnessScale" : "",
                        Exact(sharpness, sharpnessText), Exact(kMaxFloat, maxText));
        }
    }
    const TextureInfo& tex = frame.depthTexture;
    if (tex.width == 0 || tex.height == 0) {
        return Fail(Status::InvalidDepthTextureResolution, "depthTexture is %ux%u", tex.width,
                    tex.height);
    }
    if (!IsValidSampleCount(tex.sampleCount)) {
        return Fail(Status::InvalidDepthTextureSampleCount,
                    "depthTexture.sampleCount = %u is not a power of two from 1 to 64",
                    tex.sampleCount);
    }
    if (depth.type == DepthType::ViewDepths && tex.sampleCount != 1) {
        return Fail(Status::InvalidDepthTextureSampleCount,
                    "depthTexture.sampleCount = %u: view depths must be single-sample",
                    tex.sampleCount);
    }
    const Viewport& vp = depth.viewport;
    if (vp.enable) {
        if (vp.width == 0 || vp.height == 0) {
            return Fail(Status::InvalidViewportDimensions, "depth.viewport is %ux%u", vp.width,
                        vp.height);
        }
        if (uint64_t{vp.topLeftX} + vp.width > tex.width ||
            uint64_t{vp.topLeftY} + vp.height > tex.height) {
            return Fail(Status::InvalidViewportDimensions,
                        "depth.viewport (%u, %u) %ux%u reaches outside the %ux%u depth texture",
                        vp.topLeftX, vp.topLeftY, vp.width, vp.height, tex.width, tex.height);
        }
    }
    if (vp.enable || depth.type == DepthType::HardwareDepthsSubRange) {
        if (!std::isfinite(vp.minDepth) || !std::isfinite(vp.maxDepth) || !(vp.minDepth >= 0.0f) ||
            !(vp.maxDepth <= 1.0f) || !(vp.minDepth < vp.maxDepth)) {
            char minText[32], maxText[32];
            return Fail(Status::InvalidViewportDepthRange,
                        "depth.viewport minDepth = %s, maxDepth = %s", Exact(vp.minDepth, minText),
                        Exact(vp.maxDepth, maxText));
        }
    }

    if (parameters.enableDualLayerAO) {
        if (!frame.hasSecondDepth) {
            return Fail(Status::NoSecondLayerProvided,
                        "parameters.enableDualLayerAO is set but secondDepthTexture is missing");
        }
        const TextureInfo& second = frame.secondDepthTexture;
        if (second.width != tex.width || second.height != tex.height) {
            return Fail(Status::InvalidSecondDepthTextureResolution,
                        "secondDepthTexture is %ux%u, depthTexture %ux%u", second.width,
                        second.height, tex.width, tex.height);
        }
        if (second.sampleCount != tex.sampleCount) {
            return Fail(Status::InvalidSecondDepthTextureSampleCount,
                        "secondDepthTexture.sampleCount = %u, depthTexture.sampleCount = %u",
                        second.sampleCount, tex.sampleCount);
        }
    }

    const NormalDesc& normals = frame.normals;
    if (normals.enable) {
        const TextureInfo& n = frame.normalTexture;
        if (n.width != tex.width || n.height != tex.height) {
            return Fail(Status::InvalidNormalTextureResolution,
                        "normalTexture is %ux%u, depthTexture %ux%u", n.width, n.height, tex.width,
                        tex.height);
        }
        if (n.sampleCount != tex.sampleCount) {
            return Fail(Status::InvalidNormalTextureSampleCount,
                        "normalTexture.sampleCount = %u, depthTexture.sampleCount = %u",
                        n.sampleCount, tex.sampleCount);
        }
        if (!std::isfinite(normals.decodeScale) || !std::isfinite(normals.decodeBias)) {
            return Fail(Status::ParameterNotFinite, "normals.decodeScale = %g, decodeBias = %g",
                        normals.decodeScale, normals.decodeBias);
        }
        Result r = ValidateWorldToView(normals.worldToView);
        if (!r) return r;
    }

    const OutputDesc& output = frame.output;
    if (static_cast<uint32_t>(output.blendMode) > static_cast<uint32_t>(BlendMode::Custom)) {
        return Fail(Status::InvalidEnumValue, "output.blendMode = %u",
                    static_cast<unsigned>(output.blendMode));
    }
    if (static_cast<uint32_t>(output.renderMask) >
        static_cast<uint32_t>(RenderMask::DebugNormalZ)) {
        return Fail(Status::InvalidEnumValue, "output.renderMask = %u",
                    static_cast<unsigned>(output.renderMask));
    }
    if (output.blendMode == BlendMode::Custom) {
        Result r = ValidateCustomBlend(output.customBlend);
        if (!r) return r;
    }
    const uint32_t needX = vp.enable ? vp.topLeftX + vp.width : tex.width;
    const uint32_t needY = vp.enable ? vp.topLeftY + vp.height : tex.height;
    if (frame.outputTexture.width < needX || frame.outputTexture.height < needY) {
        return Fail(Status::InvalidOutputTextureResolution,
                    "outputTexture is %ux%u but the viewport reaches %ux%u",
                    frame.outputTexture.width, frame.outputTexture.height, needX, needY);
    }
    if (!IsValidSampleCount(frame.outputTexture.sampleCount)) {
        return Fail(Status::InvalidOutputTextureSampleCount, "outputTexture.sampleCount = %u",
                    frame.outputTexture.sampleCount);
    }
    return Success();
}

}  // namespace core
}  // namespace hbao
