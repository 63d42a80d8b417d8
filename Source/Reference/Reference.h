// The CPU reference of the whole HBAO+ pipeline in double precision, pass by pass, as
// ../shared/reference/ALGORITHM.md and the conventions of docs describe it. Every GPU backend is
// compared with it per pass (Intermediates) and end to end (the output image).
#pragma once

#include <hbao/HBAO.h>

#include <glm/vec3.hpp>

#include "Core/FrameSetup.h"
#include "Reference/Image.h"

namespace hbao::reference {

// Sky and every other pixel without geometry is stored as +infinity in view-depth images.
bool IsSky(double viewDepth);

struct Inputs {
    DepthDesc depth;
    const Image<float>* depthTexture = nullptr;        // hardware or view depths, sample 0 read
    const Image<float>* secondDepthTexture = nullptr;  // optional second layer
    NormalDesc normals;
    const Image<Float4>* normalTexture = nullptr;  // rgb read when normals.enable
};

struct Output {
    OutputDesc desc;
    Image<Float4>* target = nullptr;  // read (for blending) and written inside the viewport
};

// The reference's steps: the GPU passes, plus the deinterleave that the GPU fuses into
// LinearizeDepth and a normal step the GPU runs inside CoarseAO.
enum class Step : uint32_t {
    LinearizeDepth,
    ReconstructNormals,
    DebugNormals,
    DeinterleaveDepth,
    CoarseAO,
    ReinterleaveAO,
    BlurX,
    BlurY,
    Composite,
};
constexpr uint32_t kStepCount = 9;
const char* StepName(Step step);

struct StepTiming {
    Step step;
    double milliseconds;
};

// Each pass's result, viewport-sized (full resolution) or as 16 slices. Passes the plan skips
// leave their images empty.
struct Intermediates {
    core::FrameSetup setup;
    Image<double> viewDepth[2];           // LinearizeDepth: layer 0, layer 1 (dual layer)
    SliceImages<double> sliceDepth[2];    // DeinterleaveDepth (FP16-rounded when FP16 storage)
    Image<glm::dvec3> normals;            // reconstructed or decoded, canonical view space
    SliceImages<double> sliceAO;          // CoarseAO, before the power exponent
    Image<double> ao;                     // ReinterleaveAO, before the power exponent
    Image<double> blurX;                  // BlurX
    Image<double> finalAO;                // after BlurY (or ReinterleaveAO) and the power
    StepTiming timings[kStepCount] = {};  // CPU time of each step run, in order
    uint32_t timingCount = 0;
};

// Validates exactly as every backend does, then runs the passes of the plan.
Result Render(const Inputs& inputs, const Parameters& parameters, const Output& output,
              Intermediates* intermediates);

}  // namespace hbao::reference
