// Render: validation exactly as the backends do it, then the passes of the plan in order.
#include "Core/ResultBuilder.h"
#include "Reference/Passes.h"

namespace hbao::reference {
namespace {

TextureInfo InfoOf(const Image<float>& image) {
    return TextureInfo{image.width, image.height, image.sampleCount};
}

}  // namespace

Result Render(const Inputs& inputs, const Parameters& parameters, const Output& output,
              Intermediates* intermediates) {
    if (inputs.depthTexture == nullptr) return core::Fail(Status::NullArgument, "depthTexture");
    if (output.target == nullptr) return core::Fail(Status::NullArgument, "output.target");
    if (intermediates == nullptr) return core::Fail(Status::NullArgument, "intermediates");
    if (inputs.normals.enable && inputs.normalTexture == nullptr) {
        return core::Fail(Status::NullArgument, "normalTexture is null but normals.enable is set");
    }

    core::FrameDesc frame;
    frame.depth = inputs.depth;
    frame.depthTexture = InfoOf(*inputs.depthTexture);
    frame.hasSecondDepth = inputs.secondDepthTexture != nullptr;
    if (frame.hasSecondDepth) frame.secondDepthTexture = InfoOf(*inputs.secondDepthTexture);
    frame.normals = inputs.normals;
    if (inputs.normalTexture != nullptr) {
        const Image<Float4>& n = *inputs.normalTexture;
        frame.normalTexture = TextureInfo{n.width, n.height, n.sampleCount};
    }
    frame.output = output.desc;
    frame.outputTexture =
        TextureInfo{output.target->width, output.target->height, output.target->sampleCount};

    Intermediates& out = *intermediates;
    out = Intermediates{};
    Result result = core::PrepareFrame(frame, parameters, &out.setup);
    if (!result) return result;
    const core::FrameSetup& setup = out.setup;
    const core::PassPlan& plan = setup.plan;
    const bool dualLayer = plan.features.dualLayer;

    out.viewDepth[0] = LinearizeDepth(setup, inputs.depth.type, *inputs.depthTexture);
    if (dualLayer) {
        out.viewDepth[1] = LinearizeDepth(setup, inputs.depth.type, *inputs.secondDepthTexture);
    }
    out.normals = plan.Contains(core::PassKind::DecodeNormals)
                      ? DecodeNormals(setup, *inputs.normalTexture)
                      : ReconstructNormals(setup, out.viewDepth[0]);
    if (plan.Contains(core::PassKind::DebugNormals)) {
        CompositeDebugNormals(setup, output.desc.renderMask, out.normals, output.target);
        return core::Success();
    }

    out.sliceDepth[0] = DeinterleaveDepth(setup, out.viewDepth[0]);
    if (dualLayer) out.sliceDepth[1] = DeinterleaveDepth(setup, out.viewDepth[1]);
    out.sliceAO = CoarseAO(setup, out.sliceDepth[0], dualLayer ? &out.sliceDepth[1] : nullptr,
                           out.normals);
    out.ao = ReinterleaveAO(setup, out.sliceAO);
    if (plan.Contains(core::PassKind::BlurX)) {
        out.blurX = Blur(setup, out.ao, out.viewDepth[0], 0, false);
        out.finalAO = Blur(setup, out.blurX, out.viewDepth[0], 1, true);
    } else {
        out.finalAO = ApplyPower(setup, out.ao);
    }
    CompositeAO(setup, output.desc, out.finalAO, output.target);
    return core::Success();
}

}  // namespace hbao::reference
