// The GL context: the core's pass plan as compute dispatches (GL 4.3 and later), from the same
// GLSL as the Vulkan backend, compiled at run time with the switches as defines. Every piece of
// GL state it touches is saved and restored around RenderAO (GLStateGuard).
#include "RHI/GL/GLContext.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/ResultBuilder.h"
#include "Core/Validation.h"
#include "Core/VersionCheck.h"
#include "RHI/GL/GLFunctions.h"
#include "RHI/GL/GLShaders.h"
#include "RHI/GL/GLStateGuard.h"

namespace hbao::gl {
namespace {

using core::Fail;
using core::PassKind;
using core::Success;
using core::TargetId;

constexpr GLuint kWorkgroupSize = 8;
constexpr size_t kMaxTargetSets = 4;
constexpr int kSwitchCount = 17;

// The switches of Shaders/HBAOCommon.glsl in constant_id order; the shader reads NAME_VALUE.
constexpr const char* kSwitchNames[kSwitchCount] = {
    "HBAO_DEPTH_TYPE",  "HBAO_ORTHOGRAPHIC",      "HBAO_DUAL_LAYER",    "HBAO_CLAMP_TO_BORDER",
    "HBAO_STEP_COUNT",  "HBAO_FOREGROUND_AO",     "HBAO_BACKGROUND_AO", "HBAO_DEPTH_THRESHOLD",
    "HBAO_BLUR_RADIUS", "HBAO_SHARPNESS_PROFILE", "HBAO_INPUT_NORMALS", "HBAO_BLEND_MODE",
    "HBAO_RENDER_MASK", "HBAO_WRITE_OUTPUT",      "HBAO_BLUR_AXIS",     "HBAO_OUTPUT_SAMPLES",
    "HBAO_FP16_DEPTH"};
constexpr bool kSwitchIsBool[kSwitchCount] = {false, true, true,  true,  false, true,
                                              true,  true, false, true,  true,  false,
                                              false, true, false, false, true};

// Texture and image units (Shaders/*.comp: HBAO_BINDING, HBAO_IMAGE_BINDING).
enum Unit : GLuint {
    kInputDepthUnit = 1,
    kInputSecondDepthUnit = 2,
    kInputNormalsUnit = 3,
    kSampledAUnit = 4,
    kSampledBUnit = 5,
    kSampledCUnit = 9,
    kStorageImage = 6,
    kOutputImage = 7,
    kStorageBImage = 5,
};

GLenum ToGLFormat(core::TargetFormat format) {
    switch (format) {
        case core::TargetFormat::R16F:
            return GL_R16F;
        case core::TargetFormat::R32F:
            return GL_R32F;
        case core::TargetFormat::RGBA16F:
            return GL_RGBA16F;
    }
    return GL_NONE;
}

const char* OutputQualifier(GLint internalFormat) {
    switch (internalFormat) {
        case GL_RGBA8:
            return "rgba8";
        case GL_RGBA16F:
            return "rgba16f";
        case GL_RGBA32F:
            return "rgba32f";
        default:
            return nullptr;
    }
}

struct CachedProgram {
    const char* file;  // points into a string literal
    bool msaaInput, msaaOutput;
    GLint outputFormat;
    int32_t switches[kSwitchCount];
    GLuint program;
};

core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output) {
    core::FrameDesc frame;
    frame.depth = input.depth;
    frame.depthTexture = input.depthTexture.info;
    frame.hasSecondDepth = input.secondDepthTexture.name != 0;
    frame.secondDepthTexture = input.secondDepthTexture.info;
    frame.normals = input.normals;
    frame.normalTexture = input.normalTexture.info;
    frame.output = output.desc;
    frame.outputTexture = output.info;
    return frame;
}

void FillSwitches(const core::FeatureSwitches& f, int32_t (&s)[kSwitchCount]) {
    s[0] = static_cast<int32_t>(f.depthType);
    s[1] = f.orthographic;
    s[2] = f.dualLayer;
    s[3] = f.clampToBorder;
    s[4] = static_cast<int32_t>(f.stepCount);
    s[5] = f.foregroundAO;
    s[6] = f.backgroundAO;
    s[7] = f.depthThreshold;
    s[8] = static_cast<int32_t>(f.blurRadius);
    s[9] = f.blurSharpnessProfile;
    s[10] = f.inputNormals;
    s[11] = static_cast<int32_t>(f.blendMode);
    s[12] = static_cast<int32_t>(f.renderMask);
    s[13] = 0;  // write output: set per pass
    s[14] = 0;  // blur axis: set per pass
    s[15] = static_cast<int32_t>(f.outputSampleCount);
    s[16] = f.fp16Depth;
}

struct PassShader {
    const char* file;
    bool outputVariant;  // compiled per output format / sample count
    bool inputVariant;   // compiled for multisampled inputs
};

PassShader ShaderFor(PassKind kind) {
    switch (kind) {
        case PassKind::LinearizeDepth:
            return {"LinearizeDepth.comp", false, true};
        case PassKind::DeinterleaveDepth:
            return {"DeinterleaveDepth.comp", false, false};
        case PassKind::ReconstructNormals:
            return {"ReconstructNormals.comp", false, false};
        case PassKind::CoarseAO:
            return {"CoarseAO.comp", false, true};
        case PassKind::ReinterleaveAO:
            return {"ReinterleaveAO.comp", true, false};
        case PassKind::BlurX:
        case PassKind::BlurY:
            return {"BlurAO.comp", true, false};
        case PassKind::DebugNormals:
            return {"DebugNormals.comp", true, true};
        case PassKind::Composite:
            return {nullptr, false, false};
    }
    return {nullptr, false, false};
}

bool IsTextureTarget(GLenum target) {
    return target == GL_TEXTURE_2D || target == GL_TEXTURE_2D_MULTISAMPLE;
}

}  // namespace

const GLTarget* GLTargetSet::Find(TargetId id) const {
    for (const GLTarget& image : images)
        if (image.desc.id == id) return &image;
    return nullptr;
}

class ContextImpl final : public Context {
public:
    Result Init(const ContextCreateInfo& info);
    Result RenderAO(const InputData& input, const Parameters& parameters,
                    const OutputData& output) override;
    Result PreCreateTargets(const Parameters& parameters, uint32_t viewportWidth,
                            uint32_t viewportHeight) override;
    uint64_t GetAllocatedGpuMemoryBytes() const override;
    ContextStatistics GetStatistics() const override { return statistics_; }
    Result GetTimings(PassTimings* timings) override;
    Result GetCallTimings(uint64_t call, PassTimings* timings) override;
    void Release() override;

    const GLTargetSet* lastTargets() const { return lastTargets_; }

private:
    Result CheckErrors(const char* during);
    Result Record(const InputData& input, const OutputData& output, const core::FrameSetup& setup,
                  GLint outputFormat, GLuint outputTexture);
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               GLTargetSet** set);
    void DestroyTargets(GLTargetSet& set);
    Result GetProgram(const char* file, bool msaaInput, bool msaaOutput, GLint outputFormat,
                      const int32_t (&switches)[kSwitchCount], GLuint* program);
    void DestroyAll();

    ContextCreateInfo info_{};
    GLFunctions gl_{};
    bool functionsLoaded_ = false;
    GLint maxImageSamples_ = 0;
    GLuint sampler_ = 0;
    GLuint constants_ = 0;
    shader::HBAOFrameConstants constantsData_{};
    std::vector<GLTargetSet> targetSets_;
    std::vector<CachedProgram> programs_;
    const GLTargetSet* lastTargets_ = nullptr;
    ContextStatistics statistics_{};
    // Timestamps: per call slot, one query before the first pass and one after each.
    std::vector<GLuint> queries_;
    struct SlotPasses {
        uint64_t call = ~0ull;
        uint32_t count = 0;
        PassKind kinds[core::PassPlan::kMaxPasses];
    };
    std::vector<SlotPasses> slotPasses_;
};

Result ContextImpl::CheckErrors(const char* during) {
    const GLenum first = gl_.GetError();
    if (first == GL_NO_ERROR) return Success();
    // Drain the rest, so the next check starts clean.
    for (int i = 0; i < 16 && gl_.GetError() != GL_NO_ERROR; ++i) {
    }
    return Fail(Status::GLCallFailed, "GL error 0x%04x during %s", first, during);
}

Result ContextImpl::Init(const ContextCreateInfo& info) {
    info_ = info;
    Result r = LoadFunctions(info.getProcAddress, info.user, &gl_);
    if (!r) return r;
    functionsLoaded_ = true;
    if (info.maxCallsInFlight == 0) {
        return Fail(Status::ParameterOutOfRange, "createInfo.maxCallsInFlight is 0");
    }
    // Errors the application left pending are not ours: drop them, then check our own calls.
    for (int i = 0; i < 16 && gl_.GetError() != GL_NO_ERROR; ++i) {
    }
    GLint major = 0, minor = 0;
    gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major < 3 || (major == 3 && minor < 2)) {
        return Fail(Status::MissingDeviceFeature, "the current context is GL %d.%d: 3.2 or later",
                    major, minor);
    }
    if (major < 4 || (major == 4 && minor < 3)) {
        return Fail(Status::MissingDeviceFeature,
                    "the current context is GL %d.%d: this build's GL backend has the compute "
                    "path only, which needs GL 4.3 (the fragment path for 3.2-4.2 is not "
                    "implemented yet)",
                    major, minor);
    }
    gl_.GetIntegerv(GL_MAX_IMAGE_SAMPLES, &maxImageSamples_);
    gl_.GenSamplers(1, &sampler_);
    gl_.SamplerParameteri(sampler_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.SamplerParameteri(sampler_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.SamplerParameteri(sampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.SamplerParameteri(sampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    // Depth inputs are read as values, never compared.
    gl_.SamplerParameteri(sampler_, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    {
        GLStateGuard guard(gl_);
        gl_.GenBuffers(1, &constants_);
        gl_.BindBuffer(GL_UNIFORM_BUFFER, constants_);
        gl_.BufferData(GL_UNIFORM_BUFFER, sizeof(shader::HBAOFrameConstants), nullptr,
                       GL_DYNAMIC_DRAW);
    }
    if (info.enableTimestamps) {
        GLint bits = 0;
        // GL 4.3 core has no per-queue query; a zero-bit counter means no timestamps.
        queries_.resize(size_t{info.maxCallsInFlight} * (core::PassPlan::kMaxPasses + 1));
        gl_.GenQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
        slotPasses_.resize(info.maxCallsInFlight);
        (void)bits;
    }
    return CheckErrors("context creation");
}

Result ContextImpl::GetProgram(const char* file, bool msaaInput, bool msaaOutput,
                               GLint outputFormat, const int32_t (&switches)[kSwitchCount],
                               GLuint* program) {
    for (const CachedProgram& p : programs_) {
        if (p.file == file && p.msaaInput == msaaInput && p.msaaOutput == msaaOutput &&
            p.outputFormat == outputFormat &&
            std::memcmp(p.switches, switches, sizeof(p.switches)) == 0) {
            *program = p.program;
            return Success();
        }
    }
    std::string prologue;
    for (int i = 0; i < kSwitchCount; ++i) {
        prologue += "#define ";
        prologue += kSwitchNames[i];
        prologue += "_VALUE ";
        prologue +=
            kSwitchIsBool[i] ? (switches[i] != 0 ? "true" : "false") : std::to_string(switches[i]);
        prologue += '\n';
    }
    if (msaaInput) prologue += "#define HBAO_MSAA_INPUT 1\n";
    if (msaaOutput) prologue += "#define HBAO_OUTPUT_MS 1\n";
    if (const char* q = OutputQualifier(outputFormat)) {
        prologue += "#define HBAO_OUTPUT_FORMAT ";
        prologue += q;
        prologue += '\n';
    }
    std::string source, error;
    if (!BuildShaderSource(file, prologue, &source, &error)) {
        return Fail(Status::GLResourceCreationFailed, "%s", error.c_str());
    }
    const GLuint shader = gl_.CreateShader(GL_COMPUTE_SHADER);
    const char* text = source.c_str();
    gl_.ShaderSource(shader, 1, &text, nullptr);
    gl_.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char log[200] = {};
    if (ok != GL_TRUE) {
        gl_.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
        gl_.DeleteShader(shader);
        return Fail(Status::GLResourceCreationFailed, "compiling %s: %s", file, log);
    }
    const GLuint p = gl_.CreateProgram();
    gl_.AttachShader(p, shader);
    gl_.LinkProgram(p);
    gl_.DeleteShader(shader);  // freed with the program
    gl_.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        gl_.GetProgramInfoLog(p, sizeof(log), nullptr, log);
        gl_.DeleteProgram(p);
        return Fail(Status::GLResourceCreationFailed, "linking %s: %s", file, log);
    }
    CachedProgram cached{file, msaaInput, msaaOutput, outputFormat, {}, p};
    std::memcpy(cached.switches, switches, sizeof(cached.switches));
    programs_.push_back(cached);
    ++statistics_.pipelinesCreated;
    *program = p;
    return CheckErrors("program creation");
}

void ContextImpl::DestroyTargets(GLTargetSet& set) {
    for (GLTarget& image : set.images)
        gl_.DeleteTextures(1, &image.texture);
    set.images.clear();
    if (set.tiles != 0) gl_.DeleteBuffers(1, &set.tiles);
    set.tiles = 0;
}

bool SameLayout(const core::TargetLayout& a, const core::TargetLayout& b) {
    if (a.count != b.count) return false;
    for (uint32_t i = 0; i < a.count; ++i) {
        const core::InternalTarget &x = a.targets[i], &y = b.targets[i];
        if (x.id != y.id || x.format != y.format || x.width != y.width || x.height != y.height ||
            x.layers != y.layers)
            return false;
    }
    return true;
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        GLTargetSet** out) {
    for (GLTargetSet& set : targetSets_) {
        if (SameLayout(set.layout, layout) && set.tileCount == tileCount) {
            *out = &set;
            return Success();
        }
    }
    // GL keeps a deleted object alive until the commands that use it are done, so the least
    // recently used set can go at once.
    if (targetSets_.size() >= kMaxTargetSets) {
        auto oldest = std::min_element(targetSets_.begin(), targetSets_.end(),
                                       [](const GLTargetSet& a, const GLTargetSet& b) {
                                           return a.lastUsedCall < b.lastUsedCall;
                                       });
        if (lastTargets_ == &*oldest) lastTargets_ = nullptr;
        DestroyTargets(*oldest);
        targetSets_.erase(oldest);
    }
    GLTargetSet set;
    set.layout = layout;
    for (uint32_t i = 0; i < layout.count; ++i) {
        const core::InternalTarget& desc = layout.targets[i];
        GLTarget image{desc, 0, ToGLFormat(desc.format)};
        gl_.GenTextures(1, &image.texture);
        const bool layered = desc.layers > 1 || desc.id == TargetId::ViewDepth ||
                             desc.id == TargetId::SliceDepth || desc.id == TargetId::SliceAO;
        const GLenum target = layered ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
        gl_.ActiveTexture(GL_TEXTURE0);
        gl_.BindTexture(target, image.texture);
        if (layered) {
            gl_.TexStorage3D(target, 1, image.internalFormat, static_cast<GLsizei>(desc.width),
                             static_cast<GLsizei>(desc.height), static_cast<GLsizei>(desc.layers));
        } else {
            gl_.TexStorage2D(target, 1, image.internalFormat, static_cast<GLsizei>(desc.width),
                             static_cast<GLsizei>(desc.height));
        }
        set.images.push_back(image);
        ++statistics_.imagesCreated;
        ++statistics_.memoryAllocations;
    }
    if (tileCount > 0) {
        set.tileCount = tileCount;
        set.tileBytes = uint64_t{2} * tileCount * sizeof(uint32_t);
        gl_.GenBuffers(1, &set.tiles);
        gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, set.tiles);
        gl_.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(set.tileBytes), nullptr,
                       GL_DYNAMIC_COPY);
        ++statistics_.memoryAllocations;
    }
    Result r = CheckErrors("creating the internal targets");
    if (!r) {
        DestroyTargets(set);
        return Fail(Status::GLResourceCreationFailed, "%s", r.detail);
    }
    targetSets_.push_back(std::move(set));
    *out = &targetSets_.back();
    return Success();
}

Result ContextImpl::RenderAO(const InputData& input, const Parameters& parameters,
                             const OutputData& output) {
    struct Named {
        const Texture* texture;
        const char* name;
        bool used;
    };
    const Named inputs[] = {
        {&input.depthTexture, "depthTexture", true},
        {&input.secondDepthTexture, "secondDepthTexture", input.secondDepthTexture.name != 0},
        {&input.normalTexture, "normalTexture", input.normals.enable}};
    for (const Named& n : inputs) {
        if (!n.used) continue;
        if (n.texture->name == 0) {
            return Fail(Status::GLInvalidTextureObject, "input.%s.name is 0", n.name);
        }
        if (!IsTextureTarget(n.texture->target)) {
            return Fail(Status::GLInvalidTextureTarget,
                        "input.%s.target = 0x%04x: expected GL_TEXTURE_2D or "
                        "GL_TEXTURE_2D_MULTISAMPLE",
                        n.name, n.texture->target);
        }
        if (n.texture->target == GL_TEXTURE_2D_MULTISAMPLE && n.texture->info.sampleCount < 2) {
            return Fail(Status::GLInvalidTextureTarget,
                        "input.%s.target is GL_TEXTURE_2D_MULTISAMPLE but info.sampleCount is %u",
                        n.name, n.texture->info.sampleCount);
        }
        if (n.texture->target == GL_TEXTURE_2D && n.texture->info.sampleCount > 1) {
            return Fail(Status::GLInvalidTextureTarget,
                        "input.%s.target is GL_TEXTURE_2D but info.sampleCount is %u", n.name,
                        n.texture->info.sampleCount);
        }
        if (gl_.IsTexture(n.texture->name) != GL_TRUE) {
            return Fail(Status::GLInvalidTextureObject, "input.%s.name = %u is not a texture",
                        n.name, n.texture->name);
        }
    }
    if (output.framebuffer != 0 && gl_.IsFramebuffer(output.framebuffer) != GL_TRUE) {
        return Fail(Status::GLInvalidTextureObject,
                    "output.framebuffer = %u is not a framebuffer object", output.framebuffer);
    }

    GLStateGuard guard(gl_);
    Result r = CheckErrors("RenderAO's state queries (a GL error was pending?)");
    if (!r) return r;

    // The output: colour attachment 0 of the framebuffer, written by image stores.
    if (output.framebuffer == 0) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.framebuffer is 0 (the default framebuffer): the compute path writes "
                    "a texture attachment; the graphics composite is not implemented yet");
    }
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, output.framebuffer);
    GLint type = GL_NONE, outputTexture = 0, level = 0, layered = GL_FALSE;
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_TEXTURE) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.framebuffer %u: colour attachment 0 is %s, not a texture (the "
                    "graphics composite is not implemented yet)",
                    output.framebuffer, type == GL_NONE ? "missing" : "a renderbuffer");
    }
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &outputTexture);
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &level);
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_LAYERED, &layered);
    if (level != 0 || layered == GL_TRUE) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.framebuffer %u: colour attachment 0 is level %d%s; the compute path "
                    "writes level 0 of a 2D texture",
                    output.framebuffer, level, layered == GL_TRUE ? ", layered" : "");
    }
    const bool msaaOutput = output.info.sampleCount > 1;
    const GLenum outputTarget = msaaOutput ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(outputTarget, static_cast<GLuint>(outputTexture));
    GLint outputFormat = 0, outputSamples = 0;
    gl_.GetTexLevelParameteriv(outputTarget, 0, GL_TEXTURE_INTERNAL_FORMAT, &outputFormat);
    gl_.GetTexLevelParameteriv(outputTarget, 0, GL_TEXTURE_SAMPLES, &outputSamples);
    r = CheckErrors("reading the output attachment");
    if (!r) {
        return Fail(Status::GLInvalidTextureTarget,
                    "output.framebuffer %u: colour attachment 0 is not a %s texture, as "
                    "output.info.sampleCount = %u says (%s)",
                    output.framebuffer, msaaOutput ? "multisampled" : "2D", output.info.sampleCount,
                    r.detail);
    }
    if (OutputQualifier(outputFormat) == nullptr) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.framebuffer %u: colour attachment 0 has internal format 0x%04x; the "
                    "compute path writes GL_RGBA8, GL_RGBA16F or GL_RGBA32F",
                    output.framebuffer, outputFormat);
    }
    if (msaaOutput && output.info.sampleCount > static_cast<uint32_t>(maxImageSamples_)) {
        return Fail(Status::MissingDeviceFeature,
                    "output.info.sampleCount = %u: GL_MAX_IMAGE_SAMPLES is %d, and the graphics "
                    "composite is not implemented yet",
                    output.info.sampleCount, maxImageSamples_);
    }
    if (output.desc.blendMode == BlendMode::Custom) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.desc.blendMode is Custom: the GL backend's graphics composite, which "
                    "applies a custom blend state, is not implemented yet");
    }

    core::FrameDesc frame = ToFrameDesc(input, output);
    frame.computeWritesMultisampledOutput = true;  // checked against GL_MAX_IMAGE_SAMPLES above
    core::FrameSetup setup;
    r = core::PrepareFrame(frame, parameters, &setup);
    if (!r) return r;
    r = Record(input, output, setup, outputFormat, static_cast<GLuint>(outputTexture));
    if (!r) return r;
    return CheckErrors("RenderAO");
}

Result ContextImpl::Record(const InputData& input, const OutputData& output,
                           const core::FrameSetup& setup, GLint outputFormat,
                           GLuint outputTexture) {
    const core::PassPlan& plan = setup.plan;
    const core::TargetLayout layout = core::BuildTargetLayout(plan);
    const bool classifyTiles = plan.Contains(PassKind::CoarseAO);
    const uint32_t tileCount = classifyTiles
                                   ? ((setup.width + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE) *
                                         ((setup.height + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE)
                                   : 0;
    GLTargetSet* targets = nullptr;
    Result r = FindOrCreateTargets(layout, tileCount, &targets);
    if (!r) return r;

    const bool msaaInput = input.depthTexture.info.sampleCount > 1;
    const bool msaaOutput = output.info.sampleCount > 1;
    int32_t switches[kSwitchCount];
    FillSwitches(plan.features, switches);
    GLuint programs[core::PassPlan::kMaxPasses] = {};
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        const PassShader shader = ShaderFor(pass.kind);
        if (shader.file == nullptr) {
            return Fail(Status::UnsupportedTextureFormat,
                        "the pass plan needs the graphics composite, which the GL backend does "
                        "not implement yet");
        }
        int32_t passSwitches[kSwitchCount];
        std::memcpy(passSwitches, switches, sizeof(switches));
        passSwitches[13] = pass.writesOutput;
        passSwitches[14] = pass.kind == PassKind::BlurY ? 1 : 0;
        r = GetProgram(shader.file, shader.inputVariant && msaaInput,
                       shader.outputVariant && msaaOutput, shader.outputVariant ? outputFormat : 0,
                       passSwitches, &programs[i]);
        if (!r) return r;
    }

    const uint64_t call = statistics_.renderCalls++;
    core::BuildFrameConstants(setup, output.desc, &constantsData_);
    gl_.BindBufferBase(GL_UNIFORM_BUFFER, kConstantsBinding, constants_);
    gl_.BufferSubData(GL_UNIFORM_BUFFER, 0, sizeof(constantsData_), &constantsData_);
    targets->lastUsedCall = call;
    lastTargets_ = targets;

    // Tile ranges restart each call: nearest at the largest key, farthest at the smallest.
    if (targets->tiles != 0) {
        const uint32_t nearest = 0xffffffffu, farthest = 0u;
        const GLsizeiptr half = static_cast<GLsizeiptr>(targets->tileCount * sizeof(uint32_t));
        gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, targets->tiles);
        gl_.ClearBufferSubData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, 0, half, GL_RED_INTEGER,
                               GL_UNSIGNED_INT, &nearest);
        gl_.ClearBufferSubData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, half, half, GL_RED_INTEGER,
                               GL_UNSIGNED_INT, &farthest);
        gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kTilesBinding, targets->tiles);
    }
    // The application's writes to the inputs become visible to the compute passes.
    gl_.MemoryBarrier(GL_ALL_BARRIER_BITS);

    const uint32_t perSlot = core::PassPlan::kMaxPasses + 1;
    const uint32_t querySlot = static_cast<uint32_t>(call % info_.maxCallsInFlight);
    GLuint* slotQueries = queries_.empty() ? nullptr : &queries_[querySlot * perSlot];
    if (slotQueries != nullptr) {
        gl_.QueryCounter(slotQueries[0], GL_TIMESTAMP);
        slotPasses_[querySlot].call = call;
        slotPasses_[querySlot].count = 0;
    }

    const auto bindSampled = [&](GLuint unit, GLenum target, GLuint texture) {
        gl_.ActiveTexture(GL_TEXTURE0 + unit);
        gl_.BindTexture(target, texture);
        gl_.BindSampler(unit, sampler_);
    };
    const auto texture = [&](TargetId id) {
        const GLTarget* t = targets->Find(id);
        return t != nullptr ? t->texture : 0u;
    };
    const auto bindImage = [&](GLuint unit, TargetId id) {
        const GLTarget* t = targets->Find(id);
        if (t == nullptr) return;
        const bool layered = t->desc.layers > 1 || id == TargetId::ViewDepth ||
                             id == TargetId::SliceDepth || id == TargetId::SliceAO;
        gl_.BindImageTexture(unit, t->texture, 0, layered ? GL_TRUE : GL_FALSE, 0, GL_READ_WRITE,
                             t->internalFormat);
    };
    const GLenum inputTarget = msaaInput ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    const GLuint secondDepth = input.secondDepthTexture.name != 0 && plan.features.dualLayer
                                   ? input.secondDepthTexture.name
                                   : input.depthTexture.name;
    const GLuint normalInput =
        input.normals.enable ? input.normalTexture.name : input.depthTexture.name;
    const GLenum normalTarget = input.normals.enable ? input.normalTexture.target : inputTarget;
    const auto bindOutput = [&]() {
        gl_.BindImageTexture(kOutputImage, outputTexture, 0, GL_FALSE, 0, GL_READ_WRITE,
                             static_cast<GLenum>(outputFormat));
    };

    uint32_t timedPasses = 0;
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        switch (pass.kind) {
            case PassKind::LinearizeDepth:
                bindSampled(kInputDepthUnit, inputTarget, input.depthTexture.name);
                bindSampled(kInputSecondDepthUnit, inputTarget, secondDepth);
                bindImage(kStorageImage, TargetId::ViewDepth);
                bindImage(kStorageBImage, texture(TargetId::SliceDepth) != 0 ? TargetId::SliceDepth
                                                                             : TargetId::ViewDepth);
                break;
            case PassKind::DeinterleaveDepth:
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                bindImage(kStorageImage, TargetId::SliceDepth);
                break;
            case PassKind::ReconstructNormals:
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                bindImage(kStorageImage, TargetId::Normals);
                break;
            case PassKind::CoarseAO:
                bindSampled(kInputNormalsUnit, normalTarget, normalInput);
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::SliceDepth));
                bindSampled(kSampledBUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                bindImage(kStorageImage, TargetId::SliceAO);
                break;
            case PassKind::ReinterleaveAO:
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::SliceAO));
                bindImage(kStorageImage, TargetId::AO);
                bindOutput();
                break;
            case PassKind::BlurX:
            case PassKind::BlurY:
                if (pass.kind == PassKind::BlurY) {
                    bindSampled(kSampledAUnit, GL_TEXTURE_2D, texture(TargetId::BlurredX));
                }
                bindSampled(kSampledCUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::SliceAO));
                bindSampled(kSampledBUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                bindImage(kStorageImage,
                          pass.kind == PassKind::BlurX ? TargetId::BlurredX : TargetId::FinalAO);
                bindOutput();
                break;
            case PassKind::DebugNormals:
                bindSampled(kInputNormalsUnit, normalTarget, normalInput);
                bindSampled(kSampledBUnit, GL_TEXTURE_2D, texture(TargetId::Normals));
                bindOutput();
                break;
            case PassKind::Composite:
                break;
        }
        gl_.UseProgram(programs[i]);
        gl_.DispatchCompute((pass.width + kWorkgroupSize - 1) / kWorkgroupSize,
                            (pass.height + kWorkgroupSize - 1) / kWorkgroupSize, pass.layers);
        if (slotQueries != nullptr) {
            gl_.QueryCounter(slotQueries[1 + timedPasses], GL_TIMESTAMP);
            slotPasses_[querySlot].kinds[timedPasses++] = pass.kind;
            slotPasses_[querySlot].count = timedPasses;
        }
        // Each pass reads what the one before wrote; after the last, whatever the application
        // does with the output sees it.
        const bool last = i + 1 == plan.count;
        gl_.MemoryBarrier(last ? GL_ALL_BARRIER_BITS
                               : GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                                     GL_SHADER_STORAGE_BARRIER_BIT);
    }
    return Success();
}

Result ContextImpl::GetCallTimings(uint64_t call, PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    if (queries_.empty()) return Success();
    const uint32_t perSlot = core::PassPlan::kMaxPasses + 1;
    const uint32_t slot = static_cast<uint32_t>(call % info_.maxCallsInFlight);
    const SlotPasses& passes = slotPasses_[slot];
    if (passes.call != call || passes.count == 0) return Success();
    const GLuint* q = &queries_[slot * perSlot];
    GLint available = GL_FALSE;
    gl_.GetQueryObjectiv(q[passes.count], GL_QUERY_RESULT_AVAILABLE, &available);
    if (available != GL_TRUE) return CheckErrors("reading timestamp availability");
    GLuint64 stamps[core::PassPlan::kMaxPasses + 1] = {};
    for (uint32_t i = 0; i <= passes.count; ++i)
        gl_.GetQueryObjectui64v(q[i], GL_QUERY_RESULT, &stamps[i]);
    timings->valid = true;
    timings->call = call;
    timings->count = passes.count;
    for (uint32_t i = 0; i < passes.count; ++i) {
        timings->passes[i] = {core::PassName(passes.kinds[i]),
                              static_cast<double>(stamps[i + 1] - stamps[i]) * 1e-6};
    }
    timings->totalMilliseconds = static_cast<double>(stamps[passes.count] - stamps[0]) * 1e-6;
    return CheckErrors("reading timestamps");
}

Result ContextImpl::GetTimings(PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    const uint64_t calls = statistics_.renderCalls;
    const uint64_t span = std::min<uint64_t>(calls, info_.maxCallsInFlight);
    for (uint64_t k = 1; k <= span; ++k) {
        Result r = GetCallTimings(calls - k, timings);
        if (!r || timings->valid) return r;
    }
    return Success();
}

Result ContextImpl::PreCreateTargets(const Parameters& parameters, uint32_t viewportWidth,
                                     uint32_t viewportHeight) {
    Result r = ValidateParameters(parameters);
    if (!r) return r;
    if (viewportWidth == 0 || viewportHeight == 0) {
        return Fail(Status::InvalidViewportDimensions, "viewport %ux%u", viewportWidth,
                    viewportHeight);
    }
    // The plan of an AO frame with these parameters and a hardware-depth input.
    core::FrameDesc frame;
    frame.depthTexture = {viewportWidth, viewportHeight, 1};
    frame.outputTexture = frame.depthTexture;
    frame.hasSecondDepth = parameters.enableDualLayerAO;
    frame.secondDepthTexture = frame.depthTexture;
    core::FrameSetup setup;
    r = core::PrepareFrame(frame, parameters, &setup);
    if (!r) return r;
    const core::TargetLayout layout = core::BuildTargetLayout(setup.plan);
    const uint32_t tileCount = ((viewportWidth + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE) *
                               ((viewportHeight + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE);
    GLStateGuard guard(gl_);
    GLTargetSet* set = nullptr;
    return FindOrCreateTargets(layout, tileCount, &set);
}

uint64_t ContextImpl::GetAllocatedGpuMemoryBytes() const {
    uint64_t bytes = sizeof(shader::HBAOFrameConstants);
    for (const GLTargetSet& set : targetSets_) {
        bytes += set.tileBytes;
        for (const GLTarget& image : set.images)
            bytes += image.desc.Bytes();
    }
    return bytes;
}

void ContextImpl::DestroyAll() {
    if (!functionsLoaded_) return;
    for (GLTargetSet& set : targetSets_)
        DestroyTargets(set);
    targetSets_.clear();
    for (const CachedProgram& p : programs_)
        gl_.DeleteProgram(p.program);
    programs_.clear();
    if (constants_ != 0) gl_.DeleteBuffers(1, &constants_);
    if (sampler_ != 0) gl_.DeleteSamplers(1, &sampler_);
    if (!queries_.empty())
        gl_.DeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    queries_.clear();
}

void ContextImpl::Release() {
    DestroyAll();
    const CustomHeap heap = info_.heap;
    this->~ContextImpl();
    if (heap.deallocate != nullptr) {
        heap.deallocate(this, heap.user);
    } else {
        ::operator delete(this);
    }
}

const GLTargetSet* LastTargetSet(const Context* context) {
    return static_cast<const ContextImpl*>(context)->lastTargets();
}

Result CreateContext(const ContextCreateInfo& createInfo, Context** context) {
    if (context == nullptr) return Fail(Status::NullArgument, "context is null");
    *context = nullptr;
    Result r = core::CheckHeaderVersion(createInfo.headerVersion);
    if (!r) return r;
    r = core::ValidateCustomHeap(createInfo.heap);
    if (!r) return r;
    void* memory = createInfo.heap.allocate != nullptr
                       ? createInfo.heap.allocate(sizeof(ContextImpl), alignof(ContextImpl),
                                                  createInfo.heap.user)
                       : ::operator new(sizeof(ContextImpl), std::nothrow);
    if (memory == nullptr) return Fail(Status::MemoryAllocationFailed, "the context object");
    auto* impl = new (memory) ContextImpl();
    r = impl->Init(createInfo);
    if (!r) {
        impl->Release();
        return r;
    }
    *context = impl;
    return Success();
}

}  // namespace hbao::gl
