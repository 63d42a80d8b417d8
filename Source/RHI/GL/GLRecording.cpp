// RenderAO on GL: the core validates the frame and plans it; targets and programs are made before
// anything is recorded; then each pass binds the slots of the core's binding table and runs as a
// compute dispatch or, on the fragment path, as the full-screen draws that cover what its threads
// would. Every piece of state it touches is restored when it returns (GLStateGuard).
#include <array>

#include "Core/FrameConstants.h"
#include "Core/ResultBuilder.h"
#include "RHI/GL/GLContextImpl.h"
#include "RHI/GL/GLConversions.h"

namespace hbao::gl {

using core::Fail;
using core::PassKind;
using core::Success;
using core::TargetId;

Result ContextImpl::RenderAO(const InputData& input, const Parameters& parameters,
                             const OutputData& output) {
    Result r = CheckArguments(input, output);
    if (!r) return r;
    GLStateGuard guard(gl_, compute_, output.target.framebuffer);
    r = CheckErrors("RenderAO's state queries (a GL error was pending?)");
    if (!r) return r;
    CallResources call;
    call.input = &input;
    call.output = &output;
    r = ReadOutput(output, &call.outputImage);
    if (!r) return r;
    r = CheckTexturesAgainstInfo(input, output, call.outputImage.attachedTexture);
    if (!r) return r;
    core::FrameSetup setup;
    r = core::PrepareFrame(ToFrameDesc(input, output, Capabilities(call.outputImage.texture != 0)),
                           parameters, &setup);
    if (!r) return r;
    const core::PassPlan& plan = setup.plan;
    if (plan.Contains(PassKind::Composite) && plan.Contains(PassKind::DebugNormals)) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.desc.renderMask is a debug view, which the GL backend writes only "
                    "where the compute passes reach the output (a GL_RGBA8/16F/32F texture)");
    }
    call.setup = &setup;
    r = FindOrCreateTargets(core::BuildTargetLayout(plan), plan.tileCount, &call.targets);
    if (!r) return r;
    r = PreparePrograms(call);
    if (!r) return r;

    call.call = statistics_.renderCalls++;
    core::BuildFrameConstants(setup, output.desc, &constantsData_);
    gl_.BindBufferBase(GL_UNIFORM_BUFFER, kConstantsBinding, constants_);
    gl_.BufferSubData(GL_UNIFORM_BUFFER, 0, sizeof(constantsData_), &constantsData_);
    targets_.MarkUsed(call.targets, call.call);

    RecordEntry(call);
    for (uint32_t i = 0; i < plan.count; ++i) {
        r = RecordPass(guard, call, i);
        if (!r) return r;
    }
    RecordCoverageCopy(call);
    return CheckErrors("RenderAO");
}

namespace {

// Each input texture with its field name, and whether the call reads it.
struct NamedInput {
    const Texture* texture;
    const char* name;
    bool used;
};
std::array<NamedInput, 3> InputsOf(const InputData& input) {
    return {{{&input.depthTexture, "depthTexture", true},
             {&input.secondDepthTexture, "secondDepthTexture", input.secondDepthTexture.name != 0},
             {&input.normalTexture, "normalTexture", input.normals.enable}}};
}

}  // namespace

Result ContextImpl::CheckArguments(const InputData& input, const OutputData& output) {
    const std::array<NamedInput, 3> inputs = InputsOf(input);
    for (const NamedInput& n : inputs) {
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
    if (output.target.framebuffer != 0 && gl_.IsFramebuffer(output.target.framebuffer) != GL_TRUE) {
        return Fail(Status::GLInvalidTextureObject,
                    "output.target.framebuffer = %u is not a framebuffer object",
                    output.target.framebuffer);
    }

    return Success();
}

// What the textures are, against what the call says of them, asked of GL itself. A sample count
// or size that differs from the texture's would read or write outside it, and an output that is
// also an input (outputTexture, colour attachment 0 as ReadOutput found it) would be written
// while it is read.
Result ContextImpl::CheckTexturesAgainstInfo(const InputData& input, const OutputData& output,
                                             GLuint outputTexture) {
    const std::array<NamedInput, 3> inputs = InputsOf(input);
    gl_.ActiveTexture(GL_TEXTURE0);
    for (const NamedInput& n : inputs) {
        if (!n.used) continue;
        if (outputTexture != 0 && outputTexture == n.texture->name) {
            return Fail(Status::OutputAliasesInput,
                        "output.target.framebuffer %u: colour attachment 0 is texture %u, which "
                        "is also input.%s",
                        output.target.framebuffer, n.texture->name, n.name);
        }
        GLint width = 0, height = 0, samples = 1;
        if (directStateAccess_) {
            GLint target = 0;
            gl_.GetTextureParameteriv(n.texture->name, GL_TEXTURE_TARGET, &target);
            if (static_cast<GLenum>(target) != n.texture->target) {
                return Fail(Status::GLInvalidTextureTarget,
                            "input.%s.target = 0x%04x but texture %u is a 0x%04x texture", n.name,
                            n.texture->target, n.texture->name, static_cast<unsigned>(target));
            }
            gl_.GetTextureLevelParameteriv(n.texture->name, 0, GL_TEXTURE_WIDTH, &width);
            gl_.GetTextureLevelParameteriv(n.texture->name, 0, GL_TEXTURE_HEIGHT, &height);
            if (n.texture->target == GL_TEXTURE_2D_MULTISAMPLE) {
                gl_.GetTextureLevelParameteriv(n.texture->name, 0, GL_TEXTURE_SAMPLES, &samples);
            }
        } else {
            gl_.BindTexture(n.texture->target, n.texture->name);
            gl_.GetTexLevelParameteriv(n.texture->target, 0, GL_TEXTURE_WIDTH, &width);
            gl_.GetTexLevelParameteriv(n.texture->target, 0, GL_TEXTURE_HEIGHT, &height);
            if (n.texture->target == GL_TEXTURE_2D_MULTISAMPLE) {
                gl_.GetTexLevelParameteriv(n.texture->target, 0, GL_TEXTURE_SAMPLES, &samples);
            }
        }
        const Result r = CheckErrors("reading an input texture's size");
        if (!r) {
            return Fail(Status::GLInvalidTextureTarget,
                        "input.%s: texture %u cannot be read on its target 0x%04x (%s)", n.name,
                        n.texture->name, n.texture->target, r.detail);
        }
        const TextureInfo& info = n.texture->info;
        if (static_cast<GLint>(info.width) != width || static_cast<GLint>(info.height) != height) {
            return Fail(n.texture == &input.depthTexture ? Status::InvalidDepthTextureResolution
                        : n.texture == &input.normalTexture
                            ? Status::InvalidNormalTextureResolution
                            : Status::InvalidSecondDepthTextureResolution,
                        "input.%s.info is %ux%u but texture %u is %dx%d", n.name, info.width,
                        info.height, n.texture->name, width, height);
        }
        if (static_cast<GLint>(info.sampleCount) != samples) {
            return Fail(n.texture == &input.depthTexture ? Status::InvalidDepthTextureSampleCount
                        : n.texture == &input.normalTexture
                            ? Status::InvalidNormalTextureSampleCount
                            : Status::InvalidSecondDepthTextureSampleCount,
                        "input.%s.info.sampleCount = %u but texture %u has %d samples", n.name,
                        info.sampleCount, n.texture->name, samples);
        }
    }
    return Success();
}

// Whether the compute passes can write the output (colour attachment 0 a texture of a format
// image stores write, multisampled within GL_MAX_IMAGE_SAMPLES), and if so which texture; on
// either path, which texture colour attachment 0 is.
Result ContextImpl::ReadOutput(const OutputData& output, OutputImage* image) {
    *image = OutputImage{};
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, output.target.framebuffer);
    const GLenum status = gl_.CheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return Fail(
            Status::GLInvalidTextureObject,
            "output.target.framebuffer %u is not complete (status 0x%04x%s)",
            output.target.framebuffer, status,
            output.target.framebuffer == 0 ? ": a context without a default framebuffer?" : "");
    }
    if (output.target.framebuffer == 0) return Success();
    GLint type = GL_NONE, name = 0, level = 0, layered = GL_FALSE;
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type == GL_TEXTURE) {
        gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                                GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
        image->attachedTexture = static_cast<GLuint>(name);
    }
    if (!compute_) return Success();
    if (type == GL_NONE) {
        return Fail(Status::GLInvalidTextureObject,
                    "output.target.framebuffer %u has no colour attachment 0",
                    output.target.framebuffer);
    }
    if (type != GL_TEXTURE) return Success();  // a renderbuffer: drawn into
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &level);
    gl_.GetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                            GL_FRAMEBUFFER_ATTACHMENT_LAYERED, &layered);
    if (level != 0 || layered == GL_TRUE) return Success();
    const bool msaa = output.target.info.sampleCount > 1;
    const GLenum target = msaa ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(target, static_cast<GLuint>(name));
    GLint internalFormat = 0;
    gl_.GetTexLevelParameteriv(target, 0, GL_TEXTURE_INTERNAL_FORMAT, &internalFormat);
    Result r = CheckErrors("reading the output attachment");
    if (!r) {
        return Fail(Status::GLInvalidTextureTarget,
                    "output.target.framebuffer %u: colour attachment 0 is not a %s texture, as "
                    "output.target.info.sampleCount = %u says (%s)",
                    output.target.framebuffer, msaa ? "multisampled" : "2D",
                    output.target.info.sampleCount, r.detail);
    }
    if (OutputQualifier(internalFormat) == nullptr) return Success();
    if (msaa && output.target.info.sampleCount > static_cast<uint32_t>(maxImageSamples_)) {
        return Success();
    }
    image->texture = static_cast<GLuint>(name);
    image->format = internalFormat;
    return Success();
}

void ContextImpl::RecordEntry(const CallResources& call) {
    const GLTargetSet& targets = call.targets->set;
    if (compute_) {
        // Tile ranges restart each call: nearest at the largest key, farthest at the smallest.
        if (targets.tiles != 0) {
            const uint32_t nearest = 0xffffffffu, farthest = 0u;
            const GLsizeiptr half = static_cast<GLsizeiptr>(targets.tileCount * sizeof(uint32_t));
            gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, targets.tiles);
            gl_.ClearBufferSubData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, 0, half, GL_RED_INTEGER,
                                   GL_UNSIGNED_INT, &nearest);
            gl_.ClearBufferSubData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, half,
                                   static_cast<GLsizeiptr>(targets.tileBytes) - half,
                                   GL_RED_INTEGER, GL_UNSIGNED_INT, &farthest);
        }
        // The application's writes to the inputs become visible to the compute passes.
        gl_.MemoryBarrier(GL_ALL_BARRIER_BITS);
    }
    if (timestamps_.Enabled()) {
        gl_.QueryCounter(queries_[timestamps_.Begin(call.call)], GL_TIMESTAMP);
        // Mesa's llvmpipe takes a queued timestamp only when it next flushes its batch, and runs a
        // dispatch at once: without this the first pass's time fell in no interval (LinearizeDepth
        // read 0 ms). One flush per call, only while timing and only on a software renderer: on
        // an NVIDIA H200 the flush put 4.2 microseconds into every frame's measured LinearizeDepth
        // (Tests/Benchmarks/Results/pass_profile.md, eleventh round).
        if (flushAfterStartStamp_) gl_.Flush();
    }
}

// Exit of a counting call: its coverage counters into its slot, then a timestamp query whose
// availability tells GetCallCoverage that the copy is done. The slot is started here, once the
// passes are recorded, so a call that failed on the way has none.
void ContextImpl::RecordCoverageCopy(const CallResources& call) {
    const GLTargetSet& targets = call.targets->set;
    if (!compute_ || call.setup->plan.tileCount == 0 || targets.tiles == 0) return;
    const uint32_t first = coverage_.Begin(call.call, *call.setup);
    gl_.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, targets.tiles);
    gl_.BindBuffer(GL_COPY_WRITE_BUFFER, coverageReadback_);
    gl_.CopyBufferSubData(GL_SHADER_STORAGE_BUFFER, GL_COPY_WRITE_BUFFER,
                          static_cast<GLintptr>(2 * targets.tileCount * sizeof(uint32_t)),
                          static_cast<GLintptr>(first * sizeof(uint32_t)),
                          core::CoverageRing::kWords * sizeof(uint32_t));
    gl_.QueryCounter(coverageQueries_[first / core::CoverageRing::kWords], GL_TIMESTAMP);
}

// The pass's slots from the core's table. The constant block is bound once a call; on the
// fragment path only the sampled slots exist.
void ContextImpl::BindPass(const CallResources& call, const core::PlannedPass& pass) {
    const InputData& input = *call.input;
    const GLTargetSet& targets = call.targets->set;
    const core::PassBindingList list = core::ResolveBindings(
        call.setup->plan, call.targets->layout, pass, input.secondDepthTexture.name != 0);
    const GLenum inputTarget =
        input.depthTexture.info.sampleCount > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    for (uint32_t i = 0; i < list.count; ++i) {
        const core::PassBinding& b = list.bindings[i];
        const core::SlotInfo& slot = core::Slot(b.slot);
        if (b.resource == core::Resource::StandIn) continue;  // an unread unit may hold anything
        const GLTarget* t = b.resource == core::Resource::Target ? targets.Find(b.target) : nullptr;
        switch (slot.access) {
            case core::SlotAccess::UniformBuffer:
                break;
            case core::SlotAccess::StorageBuffer:
                if (compute_)
                    gl_.BindBufferBase(GL_SHADER_STORAGE_BUFFER, kTilesBinding, targets.tiles);
                break;
            case core::SlotAccess::Sampled: {
                GLenum target = inputTarget;
                GLuint texture = input.depthTexture.name;
                if (b.resource == core::Resource::InputSecondDepth) {
                    texture = input.secondDepthTexture.name;
                } else if (b.resource == core::Resource::InputNormals) {
                    target = input.normalTexture.target;
                    texture = input.normalTexture.name;
                } else if (t != nullptr) {
                    target = core::IsLayered(t->desc.id) ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
                    texture = t->texture;
                }
                gl_.ActiveTexture(GL_TEXTURE0 + slot.glBinding);
                gl_.BindTexture(target, texture);
                if (sampler_ != 0) gl_.BindSampler(slot.glBinding, sampler_);
                break;
            }
            case core::SlotAccess::StorageImage:
                if (!compute_) break;
                if (t != nullptr) {
                    gl_.BindImageTexture(slot.glBinding, t->texture, 0,
                                         core::IsLayered(t->desc.id) ? GL_TRUE : GL_FALSE, 0,
                                         GL_READ_WRITE, t->internalFormat);
                } else if (b.resource == core::Resource::Output && call.outputImage.texture != 0) {
                    gl_.BindImageTexture(slot.glBinding, call.outputImage.texture, 0, GL_FALSE, 0,
                                         GL_READ_WRITE,
                                         static_cast<GLenum>(call.outputImage.format));
                }
                break;
        }
    }
}

Result ContextImpl::RecordPass(GLStateGuard& guard, const CallResources& call, uint32_t index) {
    const core::PassPlan& plan = call.setup->plan;
    const core::PlannedPass& pass = plan.passes[index];
    const CachedProgram& program = call.programs[index];
    BindPass(call, pass);
    gl_.UseProgram(program.program);
    if (!program.graphics) {
        gl_.DispatchCompute(pass.groups[0], pass.groups[1], pass.groups[2]);
    } else {
        const Result r = DrawPass(guard, call, pass, program);
        if (!r) return r;
    }
    if (timestamps_.Enabled())
        gl_.QueryCounter(queries_[timestamps_.AfterPass(call.call, pass.kind)], GL_TIMESTAMP);
    if (compute_) {
        // Each pass reads what the one before wrote; after the last, whatever the application
        // does with the output sees it. (Draws need no barrier.)
        const bool last = index + 1 == plan.count;
        gl_.MemoryBarrier(last ? GL_ALL_BARRIER_BITS
                               : GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                                     GL_SHADER_STORAGE_BARRIER_BIT);
    }
    return Success();
}

// The fragment path (and the composite): each pass as the draws that cover what its threads
// would.
Result ContextImpl::DrawPass(GLStateGuard& guard, const CallResources& call,
                             const core::PlannedPass& pass, const CachedProgram& program) {
    const core::FrameSetup& setup = *call.setup;
    const OutputData& output = *call.output;
    const GLTargetSet& targets = call.targets->set;
    const auto target = [&](TargetId id) { return targets.Find(id); };
    const GLsizei width = static_cast<GLsizei>(setup.width),
                  height = static_cast<GLsizei>(setup.height);
    const GLsizei quarterWidth = static_cast<GLsizei>(setup.quarterWidth),
                  quarterHeight = static_cast<GLsizei>(setup.quarterHeight);
    // Draw targets: one layer of an internal target, or the application's output.
    const auto internal = [&](const GLTarget* colour, GLint layer, GLsizei w, GLsizei h) {
        DrawTarget t;
        t.colour = colour;
        t.layer = layer;
        t.width = w;
        t.height = h;
        return t;
    };
    DrawTarget applicationOutput;
    applicationOutput.own = false;
    applicationOutput.framebuffer = output.target.framebuffer;
    applicationOutput.x = static_cast<GLint>(setup.viewportX);
    applicationOutput.y = static_cast<GLint>(setup.viewportY);
    applicationOutput.width = width;
    applicationOutput.height = height;
    const bool debugView = setup.plan.features.renderMask != RenderMask::AmbientOcclusion;
    Result r = Success();
    const auto slice = [&](GLint k) {
        if (program.sliceLocation >= 0) gl_.Uniform1i(program.sliceLocation, k);
    };
    // A per-slice pass: one quarter-resolution draw into layer k of `slices` for each of the 16
    // (the second depth layer's slice depths are the second channel of the first's).
    const auto drawSlices = [&](const GLTarget* slices) {
        Result drawn = Success();
        for (GLint k = 0; drawn && k < 16; ++k) {
            slice(k);
            drawn = Draw(guard, internal(slices, k, quarterWidth, quarterHeight), nullptr, false);
        }
        return drawn;
    };
    switch (pass.kind) {
        case PassKind::LinearizeDepth: {
            const GLTarget* view = target(TargetId::ViewDepth);
            slice(-1);
            r = Draw(guard, internal(view, 0, width, height), nullptr, false);
            const GLTarget* slices = target(TargetId::SliceDepth);
            if (r && slices != nullptr) r = drawSlices(slices);
            break;
        }
        case PassKind::CoarseAO:
            r = drawSlices(target(TargetId::SliceAO));
            break;
        case PassKind::ReconstructNormals:
            r = Draw(guard, internal(target(TargetId::Normals), 0, width, height), nullptr, false);
            break;
        case PassKind::BlurX:
        case PassKind::BlurY:
        case PassKind::BlurXY:  // never planned here (no shared memory in a fragment shader)
        case PassKind::ReinterleaveAO: {
            if (pass.writesOutput) {
                r = Draw(guard, applicationOutput, &output.desc, false);
            } else {
                const TargetId into = pass.kind == PassKind::BlurX            ? TargetId::BlurredX
                                      : pass.kind != PassKind::ReinterleaveAO ? TargetId::FinalAO
                                                                              : TargetId::AO;
                r = Draw(guard, internal(target(into), 0, width, height), nullptr, false);
            }
            break;
        }
        case PassKind::DebugNormals:
            r = Draw(guard, applicationOutput, &output.desc, true);
            break;
        case PassKind::Composite:
            r = Draw(guard, applicationOutput, &output.desc, debugView);
            break;
    }
    return r;
}

}  // namespace hbao::gl
