// The common HBAO+ API: everything that is the same for every RHI. Each RHI adds its own header
// (Vulkan.h, GL.h, D3D11.h, D3D12.h) with its context and its native texture handles.
#pragma once

#include <hbao/Heap.h>
#include <hbao/Inputs.h>
#include <hbao/Output.h>
#include <hbao/Parameters.h>
#include <hbao/Status.h>
#include <hbao/Version.h>

#include <cstdint>

namespace hbao {

// Checks every field of the parameters (finite, in range, valid enum values).
Result ValidateParameters(const Parameters& parameters);

// What the projection says about depth: the view depths of the near and far planes (far is
// +infinity for an infinite projection), whether it is reversed or orthographic, and the view
// depth that a stored depth of 0 and of 1 stands for (reverse-infinite: +inf at 0, near at 1).
struct ProjectionDepthRange {
    double nearPlane = 0.0;
    double farPlane = 0.0;
    double viewDepthAtDepth0 = 0.0;
    double viewDepthAtDepth1 = 0.0;
    bool reversedZ = false;
    bool orthographic = false;
};
Result GetProjectionDepthRange(const Projection& projection, ProjectionDepthRange* range);

// How a context runs the blur. Fused: both axes in one pass over a shared-memory tile, the AO
// reinterleaved as it is read, the x-blurred values kept in FP32 (within one 8-bit step of the two
// passes). Two: BlurX then BlurY through a full-resolution FP16 target. Auto takes the fused pass
// on GPUs, where it is the faster (Tests/Benchmarks/Results/pass_profile.md), and two passes on CPU
// devices (lavapipe, llvmpipe), whose group barriers make the fused pass the slower there. GL's
// fragment path always takes two passes.
enum class BlurPasses : uint32_t { Auto, Two, Fused };

// What a context has created since it was made: in steady state RenderAO adds nothing here.
struct ContextStatistics {
    uint64_t pipelinesCreated = 0;
    uint64_t imagesCreated = 0;
    uint64_t memoryAllocations = 0;
    uint64_t renderCalls = 0;
};

// GPU time per pass of one RenderAO call, from timestamp queries.
struct PassTimings {
    static constexpr uint32_t kMaxPasses = 10;
    struct Entry {
        const char* pass;  // "CoarseAO", ...
        double milliseconds;
    };
    bool valid = false;
    uint64_t call = 0;  // which RenderAO call (counted from 0) they belong to
    uint32_t count = 0;
    Entry passes[kMaxPasses] = {};
    double totalMilliseconds = 0.0;
};

// What one RenderAO call's depths let the AO reach, counted by LinearizeDepth on every 16th row of
// the viewport (y a multiple of 16; the first layer, at the depths the slices store): the counted
// pixels, the covered ones (not sky) and those of them
// whose radius no sample can reach, which therefore get AO exactly 1: the
// radius projects to under one pixel, or it is shorter than the distance to the nearest ray a
// sample can lie on (samples are at least one slice texel, 4 pixels, away on screen). A scene
// whose covered pixels are mostly out of reach shows no AO: Radius is too small for the scene's
// units (DepthDesc::metersToViewSpaceUnits) or its distance. Counted where the call runs CoarseAO
// with the per-tile classification (not on GL's fragment path, not for the debug views).
struct CoverageReport {
    bool valid = false;
    uint64_t call = 0;    // which RenderAO call (counted from 0) it belongs to
    uint64_t pixels = 0;  // counted: width x ceil(height / 16)
    uint64_t coveredPixels = 0;
    uint64_t outOfReachPixels = 0;
    // The share of the viewport that is sky, and of the covered pixels that are out of reach.
    double SkyShare() const {
        return pixels == 0
                   ? 0.0
                   : static_cast<double>(pixels - coveredPixels) / static_cast<double>(pixels);
    }
    double OutOfReachShare() const {
        return coveredPixels == 0
                   ? 0.0
                   : static_cast<double>(outOfReachPixels) / static_cast<double>(coveredPixels);
    }
};

// The views PreCreateTargets prepares for, beyond their parameters: what a view writes decides
// which intermediate results need a target of their own.
struct PreCreateDesc {
    uint32_t viewportWidth = 0;
    uint32_t viewportHeight = 0;
    OutputDesc output;               // a custom blend state or a debug view changes the targets
    uint32_t outputSampleCount = 1;  // so may a multisampled output (the graphics composite)
    bool inputNormals = false;       // given normals: a debug view then reads no depth
};

// What every RHI context offers besides RenderAO. Contexts are made by the RHI's CreateContext
// and destroyed by Release (never by delete, so the library frees with the heap it allocated
// from).
class ContextBase {
public:
    // Creates the size-dependent internal targets of these views now, so that the first RenderAO
    // of such a view allocates nothing.
    virtual Result PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) = 0;
    // The same for AO views of the default output description: single-sampled, overwriting RGB,
    // normals rebuilt from depth.
    Result PreCreateTargets(const Parameters& parameters, uint32_t viewportWidth,
                            uint32_t viewportHeight) {
        PreCreateDesc views;
        views.viewportWidth = viewportWidth;
        views.viewportHeight = viewportHeight;
        return PreCreateTargets(parameters, views);
    }
    // GPU memory the context holds, in bytes.
    virtual uint64_t GetAllocatedGpuMemoryBytes() const = 0;
    virtual ContextStatistics GetStatistics() const = 0;
    // The GPU time of each pass of the newest call whose timestamps are ready, without waiting;
    // timings->valid is false when none is (or the context was made without timestamps).
    virtual Result GetTimings(PassTimings* timings) = 0;
    // The same for one call (counted from 0), if its timestamp slot has not been reused (one per
    // call in flight) and it is ready.
    virtual Result GetCallTimings(uint64_t call, PassTimings* timings) = 0;
    // The coverage of the newest call whose counts are ready, without waiting; coverage->valid is
    // false when none is (or the recent calls counted nothing: CoverageReport says where).
    virtual Result GetCoverage(CoverageReport* coverage) = 0;
    // The same for one call (counted from 0), if its slot has not been reused (one per call in
    // flight) and its counts are ready.
    virtual Result GetCallCoverage(uint64_t call, CoverageReport* coverage) = 0;
    virtual void Release() = 0;

protected:
    virtual ~ContextBase() = default;
};

}  // namespace hbao
