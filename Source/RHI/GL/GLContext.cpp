// The GL context's lifetime: creation (the entry points, the path, the sampler, constant buffer,
// framebuffer and timestamp queries), the memory it reports, its timings and its release.
#include "RHI/GL/GLContext.h"

#include <cstring>
#include <string>

#include "Core/ContextAllocation.h"
#include "Core/ResultBuilder.h"
#include "RHI/GL/GLContextImpl.h"

namespace hbao::gl {

using core::Fail;
using core::Success;

const GLTarget* GLTargetSet::Find(core::TargetId id) const {
    for (const GLTarget& image : images)
        if (image.desc.id == id) return &image;
    return nullptr;
}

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
    if (static_cast<uint32_t>(info.blurPasses) > static_cast<uint32_t>(BlurPasses::Fused)) {
        return Fail(Status::ParameterOutOfRange, "createInfo.blurPasses = %u: not a BlurPasses",
                    static_cast<uint32_t>(info.blurPasses));
    }
    // GL keeps a deleted object alive until the commands that use it are done, so a set no
    // longer kept can go at once.
    targets_.Init(0);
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
    // Software rasterisers run a group's invocations on one CPU thread, where barriers are slow,
    // and llvmpipe takes a queued timestamp only at its next flush (RecordEntry).
    const GLubyte* rendererName = gl_.GetString(GL_RENDERER);
    const std::string renderer =
        rendererName != nullptr ? reinterpret_cast<const char*>(rendererName) : std::string();
    const bool softwareRenderer = renderer.find("llvmpipe") != std::string::npos ||
                                  renderer.find("softpipe") != std::string::npos ||
                                  renderer.find("SwiftShader") != std::string::npos;
    flushAfterStartStamp_ = softwareRenderer;
    fusedBlur_ = compute_ && (info.blurPasses == BlurPasses::Fused ||
                              (info.blurPasses == BlurPasses::Auto && !softwareRenderer));
    // A texture's target is asked with GL_TEXTURE_TARGET, which Mesa refuses (GL_INVALID_ENUM)
    // outside a core profile: a compatibility context (OGRE's GL3Plus makes one) binds instead.
    GLint profileMask = 0;
    gl_.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profileMask);
    const bool coreProfile = (profileMask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    directStateAccess_ = coreProfile && gl_.GetTextureParameteriv != nullptr &&
                         gl_.GetTextureLevelParameteriv != nullptr &&
                         (version >= 45 || HasExtension("GL_ARB_direct_state_access"));
    gl_.GetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize_);
    gl_.GetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxArrayTextureLayers_);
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
        if (compute_) {
            // GL 4.3 has timer queries: the compute path counts coverage.
            coverage_.Init(info.maxCallsInFlight);
            gl_.GenBuffers(1, &coverageReadback_);
            gl_.BindBuffer(GL_COPY_WRITE_BUFFER, coverageReadback_);
            gl_.BufferData(GL_COPY_WRITE_BUFFER, static_cast<GLsizeiptr>(coverage_.Bytes()),
                           nullptr, GL_STREAM_READ);
            coverageQueries_.resize(info.maxCallsInFlight);
            gl_.GenQueries(static_cast<GLsizei>(coverageQueries_.size()), coverageQueries_.data());
        }
    }
    if (info.enableTimestamps) {
        if (gl_.QueryCounter == nullptr || gl_.GetQueryObjectui64v == nullptr ||
            (version < 33 && !HasExtension("GL_ARB_timer_query"))) {
            return Fail(Status::MissingDeviceFeature,
                        "createInfo.enableTimestamps: GL %d.%d has no timer queries "
                        "(GL_ARB_timer_query)",
                        major, minor);
        }
        timestamps_.Init(info.maxCallsInFlight);
        queries_.resize(timestamps_.QueryCount());
        gl_.GenQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    }
    return CheckErrors("context creation");
}

Result ContextImpl::GetCallTimings(uint64_t call, PassTimings* timings) {
    if (timings == nullptr) return Fail(Status::NullArgument, "timings is null");
    *timings = PassTimings{};
    uint32_t first = 0, count = 0;
    if (!timestamps_.Find(call, &first, &count)) return Success();
    const GLuint* q = &queries_[first];
    GLint available = GL_FALSE;
    gl_.GetQueryObjectiv(q[count - 1], GL_QUERY_RESULT_AVAILABLE, &available);
    if (available != GL_TRUE) return CheckErrors("reading timestamp availability");
    GLuint64 stamps[core::TimestampRing::kStampsPerCall] = {};
    for (uint32_t i = 0; i < count; ++i)
        gl_.GetQueryObjectui64v(q[i], GL_QUERY_RESULT, &stamps[i]);
    uint64_t ticks[core::TimestampRing::kStampsPerCall] = {};
    for (uint32_t i = 0; i < count; ++i)
        ticks[i] = stamps[i];
    // GL timestamps are in nanoseconds, 64 bits.
    timestamps_.Convert(call, ticks, 1.0, ~0ull, timings);
    return CheckErrors("reading timestamps");
}

Result ContextImpl::GetTimings(PassTimings* timings) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, timings, "timings",
        [this](uint64_t call, PassTimings* t) { return GetCallTimings(call, t); });
}

Result ContextImpl::GetCallCoverage(uint64_t call, CoverageReport* coverage) {
    if (coverage == nullptr) return Fail(Status::NullArgument, "coverage is null");
    *coverage = CoverageReport{};
    uint32_t first = 0;
    if (!coverage_.Find(call, &first)) return Success();
    GLint available = GL_FALSE;
    gl_.GetQueryObjectiv(coverageQueries_[first / core::CoverageRing::kWords],
                         GL_QUERY_RESULT_AVAILABLE, &available);
    if (available != GL_TRUE) return CheckErrors("reading coverage availability");
    uint32_t words[core::CoverageRing::kWords] = {};
    GLint bound = 0;
    gl_.GetIntegerv(GL_COPY_WRITE_BUFFER_BINDING, &bound);
    gl_.BindBuffer(GL_COPY_WRITE_BUFFER, coverageReadback_);
    gl_.GetBufferSubData(GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(first * sizeof(uint32_t)),
                         sizeof(words), words);
    gl_.BindBuffer(GL_COPY_WRITE_BUFFER, static_cast<GLuint>(bound));
    coverage_.Convert(call, words, coverage);
    return CheckErrors("reading coverage");
}

Result ContextImpl::GetCoverage(CoverageReport* coverage) {
    return core::NewestReady(
        statistics_.renderCalls, info_.maxCallsInFlight, coverage, "coverage",
        [this](uint64_t call, CoverageReport* c) { return GetCallCoverage(call, c); });
}

uint64_t ContextImpl::GetAllocatedGpuMemoryBytes() const {
    uint64_t bytes = sizeof(shader::HBAOFrameConstants) + coverage_.Bytes();
    targets_.ForEachSet([&bytes](const GLTargetSet& set) {
        bytes += set.tileBytes;
        for (const GLTarget& image : set.images)
            bytes += image.desc.Bytes();
    });
    return bytes;
}

void ContextImpl::DestroyAll() {
    if (!functionsLoaded_) return;
    targets_.Clear([this](GLTargetSet& set) { DestroyTargets(set); });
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
    if (coverageReadback_ != 0) gl_.DeleteBuffers(1, &coverageReadback_);
    if (!coverageQueries_.empty()) {
        gl_.DeleteQueries(static_cast<GLsizei>(coverageQueries_.size()), coverageQueries_.data());
    }
    coverageQueries_.clear();
}

void ContextImpl::Release() {
    DestroyAll();
    core::DestroyContextObject(this, info_.heap);
}

const GLTargetSet* ContextImpl::lastTargets() const {
    const auto* entry = targets_.LastUsed();
    return entry != nullptr ? &entry->set : nullptr;
}

const GLTargetSet* LastTargetSet(const Context* context) {
    return static_cast<const ContextImpl*>(context)->lastTargets();
}

Result CreateContext(const ContextCreateInfo& createInfo, Context** context) {
    return core::CreateContextObject<ContextImpl>(createInfo, context);
}

}  // namespace hbao::gl
