// The GL context: the core's pass plan from the same GLSL as the Vulkan backend, compiled at run
// time with the switches as defines, on one of two paths chosen at creation: compute dispatches
// (GL 4.3 and later, with the per-tile skipping) or full-screen fragment draws (GL 3.2-4.2: the
// same per-pixel functions, each compute thread a fragment, per-slice passes one draw a slice).
// A graphics composite (the same full-screen draw) writes what image stores cannot: custom
// blends, renderbuffers, the default framebuffer. Every piece of GL state it touches is saved and
// restored around RenderAO (GLStateGuard).
#include "RHI/GL/GLContext.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

#include "Core/ContextAllocation.h"
#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/ResultBuilder.h"
#include "Core/ShaderVariants.h"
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

constexpr size_t kMaxTargetSets = 4;
constexpr int kSwitchCount = core::kSwitchCount;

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
    const char* file;  // Shaders/<file>.comp, or "Composite" (.frag); a core::PassShader name
    bool graphics;     // Composite.vert + this file as a fragment shader
    bool msaaInput, msaaOutput;
    GLint outputFormat;
    int32_t switches[kSwitchCount];
    GLuint program;
    GLint sliceLocation;  // hbaoFragmentSlice, -1 where the program has none
};

struct TexelFormat {
    GLenum internalFormat, format, type;
};

TexelFormat ToTexelFormat(core::TargetFormat format) {
    switch (format) {
        case core::TargetFormat::R16F:
            return {GL_R16F, GL_RED, GL_HALF_FLOAT};
        case core::TargetFormat::R32F:
            return {GL_R32F, GL_RED, GL_FLOAT};
        case core::TargetFormat::RGBA16F:
            return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    }
    return {GL_NONE, GL_NONE, GL_NONE};
}

bool IsLayered(const core::InternalTarget& t) {
    return t.layers > 1 || t.id == TargetId::ViewDepth || t.id == TargetId::SliceDepth ||
           t.id == TargetId::SliceAO;
}

GLenum ToGL(BlendFactor f) {
    switch (f) {
        case BlendFactor::Zero:
            return GL_ZERO;
        case BlendFactor::One:
            return GL_ONE;
        case BlendFactor::SrcColor:
            return GL_SRC_COLOR;
        case BlendFactor::OneMinusSrcColor:
            return GL_ONE_MINUS_SRC_COLOR;
        case BlendFactor::SrcAlpha:
            return GL_SRC_ALPHA;
        case BlendFactor::OneMinusSrcAlpha:
            return GL_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::DstColor:
            return GL_DST_COLOR;
        case BlendFactor::OneMinusDstColor:
            return GL_ONE_MINUS_DST_COLOR;
        case BlendFactor::DstAlpha:
            return GL_DST_ALPHA;
        case BlendFactor::OneMinusDstAlpha:
            return GL_ONE_MINUS_DST_ALPHA;
        case BlendFactor::ConstantColor:
            return GL_CONSTANT_COLOR;
        case BlendFactor::OneMinusConstantColor:
            return GL_ONE_MINUS_CONSTANT_COLOR;
    }
    return GL_ZERO;
}

GLenum ToGL(BlendOp op) {
    switch (op) {
        case BlendOp::Add:
            return GL_FUNC_ADD;
        case BlendOp::Subtract:
            return GL_FUNC_SUBTRACT;
        case BlendOp::ReverseSubtract:
            return GL_FUNC_REVERSE_SUBTRACT;
        case BlendOp::Min:
            return GL_MIN;
        case BlendOp::Max:
            return GL_MAX;
    }
    return GL_FUNC_ADD;
}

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
    // Where a pass's result goes on the fragment path and for the composite.
    struct DrawTarget {
        GLuint framebuffer = 0;  // 0 with own = true: the context's framebuffer
        bool own = true;
        const GLTarget* colour[2] = {};
        GLint layer[2] = {};
        GLint x = 0, y = 0;
        GLsizei width = 0, height = 0;
    };
    Result CheckErrors(const char* during);
    bool HasExtension(const char* name) const;
    Result ReadOutput(const OutputData& output, bool* computeWrites, GLint* format,
                      GLuint* texture);
    Result Record(GLStateGuard& guard, const InputData& input, const OutputData& output,
                  const core::FrameSetup& setup, GLint outputFormat, GLuint outputTexture);
    Result FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                               GLTargetSet** set);
    void DestroyTargets(GLTargetSet& set);
    Result GetProgram(const char* file, bool graphics, bool msaaInput, bool msaaOutput,
                      GLint outputFormat, const int32_t (&switches)[kSwitchCount],
                      CachedProgram* program);
    Result Compile(GLenum stage, const char* file, const std::string& prologue, GLuint* shader);
    // A full-screen triangle into `target` (the context's framebuffer, or the application's with
    // the output's blend state when `blend` is set).
    Result Draw(GLStateGuard& guard, const DrawTarget& target, const OutputDesc* blend,
                bool debugView);
    void DestroyAll();

    ContextCreateInfo info_{};
    GLFunctions gl_{};
    bool functionsLoaded_ = false;
    bool compute_ = true;
    std::string glslHeader_;  // #version and extensions of this context's path
    GLint maxImageSamples_ = 0;
    GLuint sampler_ = 0;
    GLuint constants_ = 0;
    GLuint framebuffer_ = 0;  // the fragment path's and composite's render target
    GLuint vertexArray_ = 0;  // core profiles draw nothing without one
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

bool ContextImpl::HasExtension(const char* name) const {
    GLint count = 0;
    gl_.GetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLubyte* e = gl_.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
        if (e != nullptr && std::strcmp(reinterpret_cast<const char*>(e), name) == 0) return true;
    }
    return false;
}

Result ContextImpl::Init(const ContextCreateInfo& info) {
    info_ = info;
    Result r = LoadFunctions(info.getProcAddress, info.user, false, &gl_);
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
    const int version = 10 * major + minor;
    if (version < 32) {
        return Fail(Status::MissingDeviceFeature, "the current context is GL %d.%d: 3.2 or later",
                    major, minor);
    }
    compute_ = version >= 43 && !info.forceFragmentPath;
    if (compute_) {
        r = LoadFunctions(info.getProcAddress, info.user, true, &gl_);
        if (!r) return r;
        glslHeader_ = "#version 430 core\n";
        gl_.GetIntegerv(GL_MAX_IMAGE_SAMPLES, &maxImageSamples_);
    } else if (version >= 42) {
        glslHeader_ = "#version 420 core\n";
    } else {
        // Binding qualifiers (units in the source, as on the compute path), bit casts for the sky
        // value, output locations: core in 4.2 and 3.3, extensions before.
        const char* needed[] = {"GL_ARB_shading_language_420pack", "GL_ARB_shader_bit_encoding",
                                "GL_ARB_explicit_attrib_location"};
        glslHeader_ = version >= 33 ? "#version 330 core\n" : "#version 150 core\n";
        for (const char* extension : needed) {
            const bool core = version >= 33 && std::strcmp(extension, needed[0]) != 0;
            if (core) continue;
            if (!HasExtension(extension)) {
                return Fail(Status::MissingDeviceFeature,
                            "the current context is GL %d.%d without %s, which the fragment "
                            "path needs there",
                            major, minor, extension);
            }
            glslHeader_ += std::string("#extension ") + extension + " : require\n";
        }
    }
    if (gl_.GenSamplers != nullptr && gl_.BindSampler != nullptr &&
        gl_.SamplerParameteri != nullptr) {
        gl_.GenSamplers(1, &sampler_);
        gl_.SamplerParameteri(sampler_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.SamplerParameteri(sampler_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl_.SamplerParameteri(sampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl_.SamplerParameteri(sampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        // Depth inputs are read as values, never compared.
        gl_.SamplerParameteri(sampler_, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    }
    {
        GLStateGuard guard(gl_, compute_, 0);
        gl_.GenBuffers(1, &constants_);
        gl_.BindBuffer(GL_UNIFORM_BUFFER, constants_);
        gl_.BufferData(GL_UNIFORM_BUFFER, sizeof(shader::HBAOFrameConstants), nullptr,
                       GL_DYNAMIC_DRAW);
        gl_.GenFramebuffers(1, &framebuffer_);
        gl_.GenVertexArrays(1, &vertexArray_);
    }
    if (info.enableTimestamps) {
        if (gl_.QueryCounter == nullptr || gl_.GetQueryObjectui64v == nullptr ||
            (version < 33 && !HasExtension("GL_ARB_timer_query"))) {
            return Fail(Status::MissingDeviceFeature,
                        "createInfo.enableTimestamps: GL %d.%d has no timer queries "
                        "(GL_ARB_timer_query)",
                        major, minor);
        }
        queries_.resize(size_t{info.maxCallsInFlight} * (core::PassPlan::kMaxPasses + 1));
        gl_.GenQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
        slotPasses_.resize(info.maxCallsInFlight);
    }
    return CheckErrors("context creation");
}

Result ContextImpl::Compile(GLenum stage, const char* file, const std::string& prologue,
                            GLuint* shader) {
    std::string source, error;
    if (!BuildShaderSource(file, glslHeader_, prologue, &source, &error)) {
        return Fail(Status::GLResourceCreationFailed, "%s", error.c_str());
    }
    *shader = gl_.CreateShader(stage);
    const char* text = source.c_str();
    gl_.ShaderSource(*shader, 1, &text, nullptr);
    gl_.CompileShader(*shader);
    GLint ok = GL_FALSE;
    gl_.GetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[200] = {};
        gl_.GetShaderInfoLog(*shader, sizeof(log), nullptr, log);
        gl_.DeleteShader(*shader);
        *shader = 0;
        return Fail(Status::GLResourceCreationFailed, "compiling %s: %s", file, log);
    }
    return Success();
}

Result ContextImpl::GetProgram(const char* file, bool graphics, bool msaaInput, bool msaaOutput,
                               GLint outputFormat, const int32_t (&switches)[kSwitchCount],
                               CachedProgram* program) {
    for (const CachedProgram& p : programs_) {
        if (p.file == file && p.graphics == graphics && p.msaaInput == msaaInput &&
            p.msaaOutput == msaaOutput && p.outputFormat == outputFormat &&
            std::memcmp(p.switches, switches, sizeof(p.switches)) == 0) {
            *program = p;
            return Success();
        }
    }
    std::string prologue = "#define HBAO_GL 1\n";
    // Composite.frag is a fragment shader of its own; the passes' .comp files become one on the
    // fragment path.
    const bool composite = std::strcmp(file, "Composite") == 0;
    if (graphics && !composite) prologue += "#define HBAO_FRAGMENT 1\n";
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
    GLuint stages[2] = {};
    const std::string source = std::string(file) + (composite ? ".frag" : ".comp");
    Result r = Compile(graphics ? GL_FRAGMENT_SHADER : GL_COMPUTE_SHADER, source.c_str(), prologue,
                       &stages[0]);
    if (r && graphics)
        r = Compile(GL_VERTEX_SHADER, "Composite.vert", "#define HBAO_GL 1\n", &stages[1]);
    if (!r) {
        if (stages[0] != 0) gl_.DeleteShader(stages[0]);
        return r;
    }
    const GLuint p = gl_.CreateProgram();
    for (GLuint shader : stages) {
        if (shader == 0) continue;
        gl_.AttachShader(p, shader);
        gl_.DeleteShader(shader);  // freed with the program
    }
    gl_.LinkProgram(p);
    GLint ok = GL_FALSE;
    gl_.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[200] = {};
        gl_.GetProgramInfoLog(p, sizeof(log), nullptr, log);
        gl_.DeleteProgram(p);
        return Fail(Status::GLResourceCreationFailed, "linking %s: %s", file, log);
    }
    CachedProgram cached{file, graphics, msaaInput, msaaOutput, outputFormat, {}, p, -1};
    std::memcpy(cached.switches, switches, sizeof(cached.switches));
    if (graphics) cached.sliceLocation = gl_.GetUniformLocation(p, "hbaoFragmentSlice");
    programs_.push_back(cached);
    ++statistics_.pipelinesCreated;
    *program = cached;  // a copy: the cache may grow (and move) before the call is recorded
    return CheckErrors("program creation");
}

void ContextImpl::DestroyTargets(GLTargetSet& set) {
    for (GLTarget& image : set.images)
        gl_.DeleteTextures(1, &image.texture);
    set.images.clear();
    if (set.tiles != 0) gl_.DeleteBuffers(1, &set.tiles);
    set.tiles = 0;
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        GLTargetSet** out) {
    for (GLTargetSet& set : targetSets_) {
        if (core::SameTargets(set.layout, layout) && set.tileCount == tileCount) {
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
        const TexelFormat f = ToTexelFormat(desc.format);
        GLTarget image{desc, 0, f.internalFormat};
        gl_.GenTextures(1, &image.texture);
        const GLenum target = IsLayered(desc) ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
        gl_.ActiveTexture(GL_TEXTURE0);
        gl_.BindTexture(target, image.texture);
        // One level, complete with nearest filtering: what texelFetch, image stores and
        // framebuffer attachments all need (glTexStorage is GL 4.2).
        if (target == GL_TEXTURE_2D_ARRAY) {
            gl_.TexImage3D(target, 0, static_cast<GLint>(f.internalFormat),
                           static_cast<GLsizei>(desc.width), static_cast<GLsizei>(desc.height),
                           static_cast<GLsizei>(desc.layers), 0, f.format, f.type, nullptr);
        } else {
            gl_.TexImage2D(target, 0, static_cast<GLint>(f.internalFormat),
                           static_cast<GLsizei>(desc.width), static_cast<GLsizei>(desc.height), 0,
                           f.format, f.type, nullptr);
        }
        gl_.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl_.TexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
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

// Whether the compute passes can write the output (colour attachment 0 a texture of a format
// image stores write, multisampled within GL_MAX_IMAGE_SAMPLES), and if so which texture.
Result ContextImpl::ReadOutput(const OutputData& output, bool* computeWrites, GLint* format,
                               GLuint* texture) {
    *computeWrites = false;
    *format = 0;
    *texture = 0;
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, output.framebuffer);
    const GLenum status = gl_.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return Fail(Status::GLInvalidTextureObject,
                    "output.framebuffer %u is not complete (status 0x%04x%s)", output.framebuffer,
                    status,
                    output.framebuffer == 0 ? ": a context without a default framebuffer?" : "");
    }
    if (!compute_ || output.framebuffer == 0) return Success();
    GLint type = GL_NONE, name = 0, level = 0, layered = GL_FALSE;
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_NONE) {
        return Fail(Status::GLInvalidTextureObject,
                    "output.framebuffer %u has no colour attachment 0", output.framebuffer);
    }
    if (type != GL_TEXTURE) return Success();  // a renderbuffer: drawn into
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &level);
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_LAYERED, &layered);
    if (level != 0 || layered == GL_TRUE) return Success();
    const bool msaa = output.info.sampleCount > 1;
    const GLenum target = msaa ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(target, static_cast<GLuint>(name));
    GLint internalFormat = 0;
    gl_.GetTexLevelParameteriv(target, 0, GL_TEXTURE_INTERNAL_FORMAT, &internalFormat);
    Result r = CheckErrors("reading the output attachment");
    if (!r) {
        return Fail(Status::GLInvalidTextureTarget,
                    "output.framebuffer %u: colour attachment 0 is not a %s texture, as "
                    "output.info.sampleCount = %u says (%s)",
                    output.framebuffer, msaa ? "multisampled" : "2D", output.info.sampleCount,
                    r.detail);
    }
    if (OutputQualifier(internalFormat) == nullptr) return Success();
    if (msaa && output.info.sampleCount > static_cast<uint32_t>(maxImageSamples_)) {
        return Success();
    }
    *computeWrites = true;
    *format = internalFormat;
    *texture = static_cast<GLuint>(name);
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

    GLStateGuard guard(gl_, compute_, output.framebuffer);
    Result r = CheckErrors("RenderAO's state queries (a GL error was pending?)");
    if (!r) return r;
    bool computeWrites = false;
    GLint outputFormat = 0;
    GLuint outputTexture = 0;
    r = ReadOutput(output, &computeWrites, &outputFormat, &outputTexture);
    if (!r) return r;

    core::FrameDesc frame = ToFrameDesc(input, output);
    // The fragment path draws every output itself, in every sample; the compute path where image
    // stores cannot reach hands the output to the composite draw.
    frame.computeWritesOutput = !compute_ || computeWrites;
    frame.computeWritesMultisampledOutput = true;
    core::FrameSetup setup;
    r = core::PrepareFrame(frame, parameters, &setup);
    if (!r) return r;
    if (setup.plan.Contains(PassKind::Composite) && setup.plan.Contains(PassKind::DebugNormals)) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.desc.renderMask is a debug view, which the GL backend writes only "
                    "where the compute passes reach the output (a GL_RGBA8/16F/32F texture)");
    }
    r = Record(guard, input, output, setup, outputFormat, outputTexture);
    if (!r) return r;
    return CheckErrors("RenderAO");
}

Result ContextImpl::Draw(GLStateGuard& guard, const DrawTarget& target, const OutputDesc* blend,
                         bool debugView) {
    guard.SaveDrawState();
    if (target.own) {
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
        GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_NONE};
        for (int i = 0; i < 2; ++i) {
            const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
            const GLTarget* t = target.colour[i];
            if (t == nullptr) {
                gl_.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, attachment, GL_TEXTURE_2D, 0, 0);
            } else if (IsLayered(t->desc)) {
                gl_.FramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, attachment, t->texture, 0,
                                            target.layer[i]);
                buffers[i] = attachment;
            } else {
                gl_.FramebufferTexture2D(GL_DRAW_FRAMEBUFFER, attachment, GL_TEXTURE_2D, t->texture,
                                         0);
                buffers[i] = attachment;
            }
        }
        gl_.DrawBuffers(buffers[1] == GL_NONE ? 1 : 2, buffers);
        const GLenum status = gl_.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            return Fail(Status::GLResourceCreationFailed,
                        "the internal framebuffer is incomplete (0x%04x)", status);
        }
    } else {
        gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
        if (target.framebuffer != 0) {
            const GLenum attachment0 = GL_COLOR_ATTACHMENT0;
            gl_.DrawBuffers(1, &attachment0);
        }
    }
    gl_.Viewport(target.x, target.y, target.width, target.height);
    // A full-screen triangle and nothing else: every test that could drop a fragment is off.
    for (GLenum cap :
         {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_CULL_FACE, GL_SCISSOR_TEST, GL_FRAMEBUFFER_SRGB,
          GL_DITHER, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_MASK, GL_RASTERIZER_DISCARD})
        gl_.Disable(cap);
    gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (blend == nullptr) {
        gl_.Disable(GL_BLEND);
        gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    } else if (debugView || blend->blendMode == BlendMode::OverwriteRGB) {
        gl_.Disable(GL_BLEND);
        gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    } else if (blend->blendMode == BlendMode::MultiplyRGB) {
        gl_.Enable(GL_BLEND);
        gl_.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
        gl_.BlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ZERO, GL_ONE);
        gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    } else {
        const CustomBlendState& b = blend->customBlend;
        if (b.blendEnable) {
            gl_.Enable(GL_BLEND);
        } else {
            gl_.Disable(GL_BLEND);
        }
        gl_.BlendEquationSeparate(ToGL(b.colorOp), ToGL(b.alphaOp));
        gl_.BlendFuncSeparate(ToGL(b.srcColorFactor), ToGL(b.dstColorFactor),
                              ToGL(b.srcAlphaFactor), ToGL(b.dstAlphaFactor));
        gl_.BlendColor(b.constantColor[0], b.constantColor[1], b.constantColor[2],
                       b.constantColor[3]);
        gl_.ColorMask((b.writeMask & 1u) != 0, (b.writeMask & 2u) != 0, (b.writeMask & 4u) != 0,
                      (b.writeMask & 8u) != 0);
    }
    gl_.BindVertexArray(vertexArray_);
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    return Success();
}

Result ContextImpl::Record(GLStateGuard& guard, const InputData& input, const OutputData& output,
                           const core::FrameSetup& setup, GLint outputFormat,
                           GLuint outputTexture) {
    const core::PassPlan& plan = setup.plan;
    const core::TargetLayout layout = core::BuildTargetLayout(plan);
    const bool classifyTiles = compute_ && plan.Contains(PassKind::CoarseAO);
    const uint32_t tileCount = classifyTiles
                                   ? ((setup.width + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE) *
                                         ((setup.height + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE)
                                   : 0;
    GLTargetSet* targets = nullptr;
    Result r = FindOrCreateTargets(layout, tileCount, &targets);
    if (!r) return r;

    const bool msaaInput = input.depthTexture.info.sampleCount > 1;
    const bool msaaOutput = output.info.sampleCount > 1 && outputTexture != 0;
    int32_t switches[kSwitchCount];
    core::FillSwitchValues(plan.features, switches);
    CachedProgram programs[core::PassPlan::kMaxPasses] = {};
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        const bool composite = pass.kind == PassKind::Composite;
        const core::PassShader shader =
            composite ? core::PassShader{"Composite", false, false} : core::ShaderFor(pass.kind);
        int32_t passSwitches[kSwitchCount];
        std::memcpy(passSwitches, switches, sizeof(switches));
        core::SetPassSwitches(pass, passSwitches);
        // Image stores need the output's format qualifier; draws do not.
        const bool stores = compute_ && shader.outputVariant;
        r = GetProgram(shader.name, composite || !compute_, shader.inputVariant && msaaInput,
                       stores && msaaOutput, stores ? outputFormat : 0, passSwitches, &programs[i]);
        if (!r) return r;
    }

    const uint64_t call = statistics_.renderCalls++;
    core::BuildFrameConstants(setup, output.desc, &constantsData_);
    gl_.BindBufferBase(GL_UNIFORM_BUFFER, kConstantsBinding, constants_);
    gl_.BufferSubData(GL_UNIFORM_BUFFER, 0, sizeof(constantsData_), &constantsData_);
    targets->lastUsedCall = call;
    lastTargets_ = targets;

    if (compute_) {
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
    }

    const uint32_t perSlot = core::PassPlan::kMaxPasses + 1;
    const uint32_t querySlot = static_cast<uint32_t>(call % info_.maxCallsInFlight);
    GLuint* slotQueries = queries_.empty() ? nullptr : &queries_[querySlot * perSlot];
    if (slotQueries != nullptr) {
        gl_.QueryCounter(slotQueries[0], GL_TIMESTAMP);
        // Mesa's llvmpipe takes a queued timestamp only when it next flushes its batch, and runs a
        // dispatch at once: without this the first pass's time fell in no interval (LinearizeDepth
        // read 0 ms). One flush per call, and only while timing.
        gl_.Flush();
        slotPasses_[querySlot].call = call;
        slotPasses_[querySlot].count = 0;
    }

    const auto bindSampled = [&](GLuint unit, GLenum target, GLuint texture) {
        gl_.ActiveTexture(GL_TEXTURE0 + unit);
        gl_.BindTexture(target, texture);
        if (sampler_ != 0) gl_.BindSampler(unit, sampler_);
    };
    const auto target = [&](TargetId id) { return targets->Find(id); };
    const auto texture = [&](TargetId id) {
        const GLTarget* t = targets->Find(id);
        return t != nullptr ? t->texture : 0u;
    };
    const auto bindImage = [&](GLuint unit, TargetId id) {
        const GLTarget* t = targets->Find(id);
        if (t == nullptr) return;
        gl_.BindImageTexture(unit, t->texture, 0, IsLayered(t->desc) ? GL_TRUE : GL_FALSE, 0,
                             GL_READ_WRITE, t->internalFormat);
    };
    const GLenum inputTarget = msaaInput ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    const GLuint secondDepth = input.secondDepthTexture.name != 0 && plan.features.dualLayer
                                   ? input.secondDepthTexture.name
                                   : input.depthTexture.name;
    const GLuint normalInput =
        input.normals.enable ? input.normalTexture.name : input.depthTexture.name;
    const GLenum normalTarget = input.normals.enable ? input.normalTexture.target : inputTarget;
    const auto bindOutput = [&]() {
        if (compute_ && outputTexture != 0) {
            gl_.BindImageTexture(kOutputImage, outputTexture, 0, GL_FALSE, 0, GL_READ_WRITE,
                                 static_cast<GLenum>(outputFormat));
        }
    };
    const GLsizei width = static_cast<GLsizei>(setup.width),
                  height = static_cast<GLsizei>(setup.height);
    const GLsizei quarterWidth = static_cast<GLsizei>(setup.quarterWidth),
                  quarterHeight = static_cast<GLsizei>(setup.quarterHeight);
    // Draw targets: an internal target (one or two layers), or the application's output.
    const auto internal = [&](const GLTarget* a, GLint layerA, const GLTarget* b, GLint layerB,
                              GLsizei w, GLsizei h) {
        DrawTarget t;
        t.colour[0] = a;
        t.colour[1] = b;
        t.layer[0] = layerA;
        t.layer[1] = layerB;
        t.width = w;
        t.height = h;
        return t;
    };
    DrawTarget applicationOutput;
    applicationOutput.own = false;
    applicationOutput.framebuffer = output.framebuffer;
    applicationOutput.x = static_cast<GLint>(setup.viewportX);
    applicationOutput.y = static_cast<GLint>(setup.viewportY);
    applicationOutput.width = width;
    applicationOutput.height = height;
    const bool dual = plan.features.dualLayer;
    const bool debugView = plan.features.renderMask != RenderMask::AmbientOcclusion;

    uint32_t timedPasses = 0;
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        const CachedProgram& program = programs[i];
        switch (pass.kind) {
            case PassKind::LinearizeDepth:
                bindSampled(kInputDepthUnit, inputTarget, input.depthTexture.name);
                bindSampled(kInputSecondDepthUnit, inputTarget, secondDepth);
                if (compute_) {
                    bindImage(kStorageImage, TargetId::ViewDepth);
                    bindImage(kStorageBImage, texture(TargetId::SliceDepth) != 0
                                                  ? TargetId::SliceDepth
                                                  : TargetId::ViewDepth);
                }
                break;
            case PassKind::ReconstructNormals:
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                if (compute_) bindImage(kStorageImage, TargetId::Normals);
                break;
            case PassKind::CoarseAO:
                bindSampled(kInputNormalsUnit, normalTarget, normalInput);
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::SliceDepth));
                bindSampled(kSampledBUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                if (compute_) bindImage(kStorageImage, TargetId::SliceAO);
                break;
            case PassKind::ReinterleaveAO:
                bindSampled(kSampledAUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::SliceAO));
                if (compute_) bindImage(kStorageImage, TargetId::AO);
                bindOutput();
                break;
            case PassKind::BlurX:
            case PassKind::BlurY:
                if (pass.kind == PassKind::BlurY) {
                    bindSampled(kSampledAUnit, GL_TEXTURE_2D, texture(TargetId::BlurredX));
                }
                bindSampled(kSampledCUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::SliceAO));
                bindSampled(kSampledBUnit, GL_TEXTURE_2D_ARRAY, texture(TargetId::ViewDepth));
                if (compute_) {
                    bindImage(kStorageImage, pass.kind == PassKind::BlurX ? TargetId::BlurredX
                                                                          : TargetId::FinalAO);
                }
                bindOutput();
                break;
            case PassKind::DebugNormals:
                bindSampled(kInputNormalsUnit, normalTarget, normalInput);
                bindSampled(kSampledBUnit, GL_TEXTURE_2D, texture(TargetId::Normals));
                bindOutput();
                break;
            case PassKind::Composite: {
                const GLuint finalAO = texture(TargetId::FinalAO) != 0 ? texture(TargetId::FinalAO)
                                                                       : texture(TargetId::AO);
                bindSampled(kSampledAUnit, GL_TEXTURE_2D, finalAO);
                break;
            }
            case PassKind::DeinterleaveDepth:  // never planned: LinearizeDepth writes the slices
                break;
        }
        gl_.UseProgram(program.program);
        if (!program.graphics) {
            gl_.DispatchCompute(pass.groups[0], pass.groups[1], pass.groups[2]);
        } else {
            // The fragment path: each pass as the draws that cover what its threads would.
            const auto slice = [&](GLint k) {
                if (program.sliceLocation >= 0) gl_.Uniform1i(program.sliceLocation, k);
            };
            // A per-slice pass: one quarter-resolution draw into layer k of `first` (and k + 16
            // of `second`, the second depth layer's slices) for each of the 16 slices.
            const auto drawSlices = [&](const GLTarget* first, const GLTarget* second) {
                Result drawn = Success();
                for (GLint k = 0; drawn && k < 16; ++k) {
                    slice(k);
                    drawn =
                        Draw(guard, internal(first, k, second, k + 16, quarterWidth, quarterHeight),
                             nullptr, false);
                }
                return drawn;
            };
            switch (pass.kind) {
                case PassKind::LinearizeDepth: {
                    const GLTarget* view = target(TargetId::ViewDepth);
                    slice(-1);
                    r = Draw(guard, internal(view, 0, dual ? view : nullptr, 1, width, height),
                             nullptr, false);
                    const GLTarget* slices = target(TargetId::SliceDepth);
                    if (r && slices != nullptr) r = drawSlices(slices, dual ? slices : nullptr);
                    break;
                }
                case PassKind::CoarseAO:
                    r = drawSlices(target(TargetId::SliceAO), nullptr);
                    break;
                case PassKind::ReconstructNormals:
                    r = Draw(guard,
                             internal(target(TargetId::Normals), 0, nullptr, 0, width, height),
                             nullptr, false);
                    break;
                case PassKind::BlurX:
                case PassKind::BlurY:
                case PassKind::ReinterleaveAO: {
                    if (pass.writesOutput) {
                        r = Draw(guard, applicationOutput, &output.desc, false);
                    } else {
                        const TargetId into = pass.kind == PassKind::BlurX   ? TargetId::BlurredX
                                              : pass.kind == PassKind::BlurY ? TargetId::FinalAO
                                                                             : TargetId::AO;
                        r = Draw(guard, internal(target(into), 0, nullptr, 0, width, height),
                                 nullptr, false);
                    }
                    break;
                }
                case PassKind::DebugNormals:
                    r = Draw(guard, applicationOutput, &output.desc, true);
                    break;
                case PassKind::Composite:
                    r = Draw(guard, applicationOutput, &output.desc, debugView);
                    break;
                case PassKind::DeinterleaveDepth:
                    break;
            }
            if (!r) return r;
        }
        if (slotQueries != nullptr) {
            gl_.QueryCounter(slotQueries[1 + timedPasses], GL_TIMESTAMP);
            slotPasses_[querySlot].kinds[timedPasses++] = pass.kind;
            slotPasses_[querySlot].count = timedPasses;
        }
        if (compute_) {
            // Each pass reads what the one before wrote; after the last, whatever the
            // application does with the output sees it. (Draws need no barrier.)
            const bool last = i + 1 == plan.count;
            gl_.MemoryBarrier(last ? GL_ALL_BARRIER_BITS
                                   : GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                                         GL_TEXTURE_FETCH_BARRIER_BIT |
                                         GL_SHADER_STORAGE_BARRIER_BIT);
        }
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
    const uint32_t tileCount = compute_
                                   ? ((viewportWidth + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE) *
                                         ((viewportHeight + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE)
                                   : 0;
    GLStateGuard guard(gl_, compute_, 0);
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
    if (framebuffer_ != 0) gl_.DeleteFramebuffers(1, &framebuffer_);
    if (vertexArray_ != 0) gl_.DeleteVertexArrays(1, &vertexArray_);
    if (sampler_ != 0) gl_.DeleteSamplers(1, &sampler_);
    if (!queries_.empty())
        gl_.DeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    queries_.clear();
}

void ContextImpl::Release() {
    DestroyAll();
    core::DestroyContextObject(this, info_.heap);
}

const GLTargetSet* LastTargetSet(const Context* context) {
    return static_cast<const ContextImpl*>(context)->lastTargets();
}

Result CreateContext(const ContextCreateInfo& createInfo, Context** context) {
    return core::CreateContextObject<ContextImpl>(createInfo, context);
}

}  // namespace hbao::gl
