// The reference passes one by one. Each takes its resources as arguments, so a backend test can
// feed a pass the GPU's own output of the pass before and compare just that pass.
#pragma once

#include "Reference/Reference.h"

namespace hbao::reference {

// The canonical view-space position of a full-resolution pixel (viewport-relative, possibly
// off-screen) at view depth z.
glm::dvec3 ViewPosition(const core::FrameSetup& setup, int x, int y, double z);

// Rounds to the nearest IEEE half (ties to even); beyond the half range it gives +-infinity.
double RoundToHalf(double value);

Image<double> LinearizeDepth(const core::FrameSetup& setup, DepthType type,
                             const Image<float>& depthTexture);
SliceImages<double> DeinterleaveDepth(const core::FrameSetup& setup,
                                      const Image<double>& viewDepth);
Image<glm::dvec3> ReconstructNormals(const core::FrameSetup& setup, const Image<double>& viewDepth);
Image<glm::dvec3> DecodeNormals(const core::FrameSetup& setup, const Image<Float4>& normalTexture);
// secondLayer is null without dual layer.
SliceImages<double> CoarseAO(const core::FrameSetup& setup, const SliceImages<double>& sliceDepth,
                             const SliceImages<double>* secondLayer,
                             const Image<glm::dvec3>& normals);
// Shaders/HBAOCommon.glsl's hbaoOutOfReach in double precision: no sample of the pixel at view
// depth z (as its slice stores it) can fall within its radius, so CoarseAO gives it exactly 1.
bool OutOfReach(const core::FrameSetup& setup, int x, int y, double z);
// What LinearizeDepth counts for a CoverageReport, over every 16th row (y a multiple of 16) from
// the slice depths: those pixels, the covered ones (not sky) and those out of reach.
struct CoverageCounts {
    uint64_t pixels = 0, covered = 0, outOfReach = 0;
};
CoverageCounts CountCoverage(const core::FrameSetup& setup, const SliceImages<double>& sliceDepth);
Image<double> ReinterleaveAO(const core::FrameSetup& setup, const SliceImages<double>& sliceAO);
// axis 0 blurs along x, 1 along y; the power exponent is applied when applyPower.
Image<double> Blur(const core::FrameSetup& setup, const Image<double>& ao,
                   const Image<double>& viewDepth, int axis, bool applyPower);
Image<double> ApplyPower(const core::FrameSetup& setup, const Image<double>& ao);
void CompositeAO(const core::FrameSetup& setup, const OutputDesc& desc, const Image<double>& ao,
                 Image<Float4>* target);
void CompositeDebugNormals(const core::FrameSetup& setup, RenderMask mask,
                           const Image<glm::dvec3>& normals, Image<Float4>* target);

}  // namespace hbao::reference
