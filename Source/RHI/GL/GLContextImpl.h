// The GL context: the core's pass plan from the same GLSL as the Vulkan backend, compiled at run
// time with the switches as defines, on one of two paths chosen at creation: compute dispatches
// (GL 4.3 and later, with the per-tile skipping) or full-screen fragment draws (GL 3.2-4.2: the
// same per-pixel functions, each compute thread a fragment, per-slice passes one draw a slice).
// A graphics composite (the same full-screen draw) writes what image stores cannot: custom
// blends, renderbuffers, the default framebuffer. Every piece of GL state it touches is saved and
// restored around RenderAO (GLStateGuard). The class is declared here and defined by concern:
// GLContext.cpp (lifetime, memory, timings), GLTargets.cpp, GLPipelines.cpp, GLRecording.cpp and
// GLComposite.cpp.
#pragma once

#include <hbao/GL.h>

#include <string>
#include <vector>

#include "Core/CoverageRing.h"
#include "Core/FrameSetup.h"
#include "Core/NewestReady.h"
#include "Core/PassBindings.h"
#include "Core/ShaderVariants.h"
#include "Core/TargetCache.h"
#include "Core/TimestampRing.h"
#include "HBAOShared.h"
#include "RHI/GL/GLContext.h"
#include "RHI/GL/GLFunctions.h"
#include "RHI/GL/GLStateGuard.h"

namespace hbao::gl {

// A linked program: one shader variant with one set of switch values.
struct CachedProgram {
    const char* module;  // Shaders/<module>.comp, or "Composite" (.frag)
    bool graphics;       // Composite.vert + this module as a fragment shader
    bool msaaInput, msaaOutput;
    GLint outputFormat;
    core::SwitchValues switches;
    GLuint program;
    GLint sliceLocation;  // hbaoFragmentSlice, -1 where the program has none
};

class ContextImpl final : public Context {
public:
    Result Init(const ContextCreateInfo& info);
    Result RenderAO(const InputData& input, const Parameters& parameters,
                    const OutputData& output) override;
    using Context::PreCreateTargets;
    Result PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) override;
    uint64_t GetAllocatedGpuMemoryBytes() const override;
    ContextStatistics GetStatistics() const override { return statistics_; }
    Result GetTimings(PassTimings* timings) override;
    Result GetCallTimings(uint64_t call, PassTimings* timings) override;
    Result GetCoverage(CoverageReport* coverage) override;
    Result GetCallCoverage(uint64_t call, CoverageReport* coverage) override;
    void Release() override;

    const GLTargetSet* lastTargets() const;

private:
    using Targets = core::TargetCache<GLTargetSet>::Entry;
    // Where the compute passes write the output: its texture and format, when image stores can
    // (else 0, and the composite or the fragment path draws it).
    struct OutputImage {
        GLuint texture = 0;  // what image stores write; 0: the composite draws the output
        GLint format = 0;
        GLuint attachedTexture = 0;  // colour attachment 0's texture, whoever writes it; 0: none
    };
    // What one call records with, all made before its first command.
    struct CallResources {
        const core::FrameSetup* setup = nullptr;
        const InputData* input = nullptr;
        const OutputData* output = nullptr;
        Targets* targets = nullptr;
        OutputImage outputImage;
        CachedProgram programs[core::PassPlan::kMaxPasses] = {};
        uint64_t call = 0;
    };
    // Where a full-screen draw's result goes: one layer of an internal target, or the
    // application's framebuffer with the output's blend state.
    struct DrawTarget {
        GLuint framebuffer = 0;  // 0 with own = true: the context's framebuffer
        bool own = true;
        const GLTarget* colour = nullptr;
        GLint layer = 0;
        GLint x = 0, y = 0;
        GLsizei width = 0, height = 0;
    };

    // GLContext.cpp
    Result CheckErrors(const char* during);
    bool HasExtension(const char* name) const;
    Result ChoosePath(int version, int major, int minor);
    void DestroyAll();

    // GLTargets.cpp
    Result CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount, GLTargetSet* set);
    void DestroyTargets(GLTargetSet& set);
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               Targets** targets);
    core::FrameDesc Capabilities(bool computeWritesOutput) const;

    // GLPipelines.cpp
    Result Compile(GLenum stage, const char* file, const std::string& prologue, GLuint* shader);
    Result GetProgram(const char* module, bool graphics, bool msaaInput, bool msaaOutput,
                      GLint outputFormat, const core::SwitchValues& switches,
                      CachedProgram* program);
    Result PreparePrograms(CallResources& call);

    // GLRecording.cpp
    Result CheckArguments(const InputData& input, const OutputData& output);
    Result ReadOutput(const OutputData& output, OutputImage* image);
    Result CheckTexturesAgainstInfo(const InputData& input, const OutputData& output,
                                    GLuint outputTexture);
    void RecordEntry(const CallResources& call);
    void RecordCoverageCopy(const CallResources& call);
    void BindPass(const CallResources& call, const core::PlannedPass& pass);
    Result RecordPass(GLStateGuard& guard, const CallResources& call, uint32_t index);
    Result DrawPass(GLStateGuard& guard, const CallResources& call, const core::PlannedPass& pass,
                    const CachedProgram& program);

    // GLComposite.cpp: a full-screen triangle into `target` (the context's framebuffer, or the
    // application's with the output's blend state when `blend` is set).
    Result Draw(GLStateGuard& guard, const DrawTarget& target, const OutputDesc* blend,
                bool debugView);
    void SetBlendState(const OutputDesc* blend, bool debugView);

    ContextCreateInfo info_{};
    GLFunctions gl_{};
    bool functionsLoaded_ = false;
    bool compute_ = true;
    bool directStateAccess_ = false;     // GL 4.5: a texture's target and size without binding it
    bool fusedBlur_ = false;             // BlurPasses as resolved for this context and path
    bool flushAfterStartStamp_ = false;  // a software renderer: see RecordEntry
    std::string glslHeader_;             // #version and extensions of this context's path
    GLint maxImageSamples_ = 0;
    GLint maxTextureSize_ = 0;
    GLint maxArrayTextureLayers_ = 0;
    ContextStatistics statistics_{};
    GLuint sampler_ = 0;
    GLuint constants_ = 0;
    GLuint framebuffer_ = 0;  // the fragment path's and composite's render target
    GLuint vertexArray_ = 0;  // core profiles draw nothing without one
    shader::HBAOFrameConstants constantsData_{};
    core::TargetCache<GLTargetSet> targets_;
    std::vector<CachedProgram> programs_;
    // Timestamps: the queries of the core's ring.
    core::TimestampRing timestamps_;
    std::vector<GLuint> queries_;
    // Coverage (the compute path): the slots of the core's ring in one buffer, and a timestamp
    // query per slot issued after its copy, whose availability says the copy is done.
    core::CoverageRing coverage_;
    GLuint coverageReadback_ = 0;
    std::vector<GLuint> coverageQueries_;
};

}  // namespace hbao::gl
