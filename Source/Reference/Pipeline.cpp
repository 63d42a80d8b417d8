// Render: validation exactly as the backends do it, then the passes of the plan in order.
#include <chrono>

#include "Core/ResultBuilder.h"
#include "Reference/Passes.h"

namespace hbao::reference {
namespace {

TextureInfo InfoOf(const Image<float>& image) {
    return TextureInfo{image.width, image.height, image.sampleCount};
}

// Runs one pass and records how long it took.
template <typename Pass>
void Timed(Intermediates& out, Step step, Pass pass) {
    const auto start = std::chrono::steady_clock::now();
    pass();
    const std::chrono::duration<double, std::milli> elapsed =
        std::chrono::steady_clock::now() - start;
    if (out.timingCount < kStepCount) out.timings[out.timingCount++] = {step, elapsed.count()};
}

}  // namespace

const char* StepName(Step step) {
    switch (step) {
        case Step::LinearizeDepth:
            return "LinearizeDepth";
        case Step::ReconstructNormals:
            return "ReconstructNormals";
        case Step::DebugNormals:
            return "DebugNormals";
        case Step::DeinterleaveDepth:
            return "DeinterleaveDepth";
        case Step::CoarseAO:
            return "CoarseAO";
        case Step::ReinterleaveAO:
            return "ReinterleaveAO";
        case Step::BlurX:
            return "BlurX";
        case Step::BlurY:
            return "BlurY";
        case Step::Composite:
            return "Composite";
    }
    return "Unknown";
}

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

    using core::PassKind;
    if (plan.Contains(PassKind::LinearizeDepth)) {
        Timed(out, Step::LinearizeDepth, [&] {
            out.viewDepth[0] = LinearizeDepth(setup, inputs.depth.type, *inputs.depthTexture);
            if (dualLayer) {
                out.viewDepth[1] =
                    LinearizeDepth(setup, inputs.depth.type, *inputs.secondDepthTexture);
            }
        });
    }
    // The reference makes the normals in a step of their own (the GPU rebuilds them inside
    // CoarseAO); given normals are decoded by the step that reads them and timed with it.
    const bool reconstruct = !plan.features.inputNormals;
    if (reconstruct) {
        Timed(out, Step::ReconstructNormals,
              [&] { out.normals = ReconstructNormals(setup, out.viewDepth[0]); });
    }
    if (plan.Contains(PassKind::DebugNormals)) {
        Timed(out, Step::DebugNormals, [&] {
            if (!reconstruct) out.normals = DecodeNormals(setup, *inputs.normalTexture);
            CompositeDebugNormals(setup, output.desc.renderMask, out.normals, output.target);
        });
        return core::Success();
    }

    Timed(out, Step::DeinterleaveDepth, [&] {
        out.sliceDepth[0] = DeinterleaveDepth(setup, out.viewDepth[0]);
        if (dualLayer) out.sliceDepth[1] = DeinterleaveDepth(setup, out.viewDepth[1]);
    });
    Timed(out, Step::CoarseAO, [&] {
        if (!reconstruct) out.normals = DecodeNormals(setup, *inputs.normalTexture);
        out.sliceAO = CoarseAO(setup, out.sliceDepth[0], dualLayer ? &out.sliceDepth[1] : nullptr,
                               out.normals);
    });
    const bool blur = plan.Contains(PassKind::BlurX);
    Timed(out, Step::ReinterleaveAO, [&] {
        out.ao = ReinterleaveAO(setup, out.sliceAO);
        if (!blur) out.finalAO = ApplyPower(setup, out.ao);
    });
    if (blur) {
        Timed(out, Step::BlurX,
              [&] { out.blurX = Blur(setup, out.ao, out.viewDepth[0], 0, false); });
        Timed(out, Step::BlurY,
              [&] { out.finalAO = Blur(setup, out.blurX, out.viewDepth[0], 1, true); });
    }
    // The reference writes the target on the CPU whatever the plan says about a graphics pass.
    Timed(out, Step::Composite,
          [&] { CompositeAO(setup, output.desc, out.finalAO, output.target); });
    return core::Success();
}

}  // namespace hbao::reference
