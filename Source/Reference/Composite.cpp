// Writing the result into the output target: blend modes, debug normal views, every MSAA sample.
#include <algorithm>
#include <cmath>

#include "Reference/Passes.h"

namespace hbao::reference {
namespace {

struct Rgba {
    double c[4];
};

double Factor(BlendFactor factor, const Rgba& src, const Rgba& dst, const double* constant,
              int channel) {
    const int alpha = 3;
    switch (factor) {
        case BlendFactor::Zero:
            return 0.0;
        case BlendFactor::One:
            return 1.0;
        case BlendFactor::SrcColor:
            return src.c[channel];
        case BlendFactor::OneMinusSrcColor:
            return 1.0 - src.c[channel];
        case BlendFactor::SrcAlpha:
            return src.c[alpha];
        case BlendFactor::OneMinusSrcAlpha:
            return 1.0 - src.c[alpha];
        case BlendFactor::DstColor:
            return dst.c[channel];
        case BlendFactor::OneMinusDstColor:
            return 1.0 - dst.c[channel];
        case BlendFactor::DstAlpha:
            return dst.c[alpha];
        case BlendFactor::OneMinusDstAlpha:
            return 1.0 - dst.c[alpha];
        case BlendFactor::ConstantColor:
            return constant[channel];
        case BlendFactor::OneMinusConstantColor:
            return 1.0 - constant[channel];
    }
    return 0.0;
}

double Combine(BlendOp op, double s, double d, double sf, double df) {
    switch (op) {
        case BlendOp::Add:
            return s * sf + d * df;
        case BlendOp::Subtract:
            return s * sf - d * df;
        case BlendOp::ReverseSubtract:
            return d * df - s * sf;
        case BlendOp::Min:
            return std::min(s, d);
        case BlendOp::Max:
            return std::max(s, d);
    }
    return s;
}

Rgba CustomBlend(const CustomBlendState& state, const Rgba& src, const Rgba& dst) {
    Rgba out = dst;
    double constant[4];
    for (int i = 0; i < 4; ++i)
        constant[i] = state.constantColor[i];
    for (int ch = 0; ch < 4; ++ch) {
        if (!(state.writeMask & (1u << ch))) continue;
        if (!state.blendEnable) {
            out.c[ch] = src.c[ch];
            continue;
        }
        const bool alpha = ch == 3;
        const BlendFactor sf = alpha ? state.srcAlphaFactor : state.srcColorFactor;
        const BlendFactor df = alpha ? state.dstAlphaFactor : state.dstColorFactor;
        const BlendOp op = alpha ? state.alphaOp : state.colorOp;
        out.c[ch] = Combine(op, src.c[ch], dst.c[ch], Factor(sf, src, dst, constant, ch),
                            Factor(df, src, dst, constant, ch));
    }
    return out;
}

template <typename Shade>
void ForEachOutputSample(const core::FrameSetup& setup, Image<Float4>* target, Shade shade) {
    for (uint32_t y = 0; y < setup.height; ++y) {
        for (uint32_t x = 0; x < setup.width; ++x) {
            for (uint32_t s = 0; s < target->sampleCount; ++s) {
                Float4& texel = target->At(setup.viewportX + x, setup.viewportY + y, s);
                Rgba dst{{texel.r, texel.g, texel.b, texel.a}};
                const Rgba out = shade(x, y, dst);
                texel = Float4{static_cast<float>(out.c[0]), static_cast<float>(out.c[1]),
                               static_cast<float>(out.c[2]), static_cast<float>(out.c[3])};
            }
        }
    }
}

}  // namespace

void CompositeAO(const core::FrameSetup& setup, const OutputDesc& desc, const Image<double>& ao,
                 Image<Float4>* target) {
    ForEachOutputSample(setup, target, [&](uint32_t x, uint32_t y, const Rgba& dst) {
        const double v = ao.At(x, y);
        switch (desc.blendMode) {
            case BlendMode::OverwriteRGB:
                return Rgba{{v, v, v, dst.c[3]}};
            case BlendMode::MultiplyRGB:
                return Rgba{{dst.c[0] * v, dst.c[1] * v, dst.c[2] * v, dst.c[3]}};
            case BlendMode::Custom:
                return CustomBlend(desc.customBlend, Rgba{{v, v, v, v}}, dst);
        }
        return dst;
    });
}

void CompositeDebugNormals(const core::FrameSetup& setup, RenderMask mask,
                           const Image<glm::dvec3>& normals, Image<Float4>* target) {
    ForEachOutputSample(setup, target, [&](uint32_t x, uint32_t y, const Rgba& dst) {
        const glm::dvec3 e = normals.At(x, y) * 0.5 + 0.5;
        switch (mask) {
            case RenderMask::DebugNormalX:
                return Rgba{{e.x, e.x, e.x, dst.c[3]}};
            case RenderMask::DebugNormalY:
                return Rgba{{e.y, e.y, e.y, dst.c[3]}};
            case RenderMask::DebugNormalZ:
                return Rgba{{e.z, e.z, e.z, dst.c[3]}};
            default:
                return Rgba{{e.x, e.y, e.z, dst.c[3]}};
        }
    });
}

}  // namespace hbao::reference
