// The GL context's internal targets: the textures and tile buffer of each target layout, kept in
// the core's target cache.
#include "Core/ResultBuilder.h"
#include "RHI/GL/GLContextImpl.h"
#include "RHI/GL/GLConversions.h"

namespace hbao::gl {

using core::Fail;
using core::Success;

Result ContextImpl::CreateTargetSet(const core::TargetLayout& layout, uint32_t tileCount,
                                    GLTargetSet* set) {
    for (uint32_t i = 0; i < layout.count; ++i) {
        const core::InternalTarget& desc = layout.targets[i];
        const TexelFormat f = ToTexelFormat(desc.format);
        GLTarget image{desc, 0, f.internalFormat};
        gl_.GenTextures(1, &image.texture);
        const GLenum target = core::IsLayered(desc.id) ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D;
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
        // CoarseAO reads slice texels off the image's edge through the wrap mode (without
        // sampler objects, the texture's own).
        gl_.TexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl_.TexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl_.TexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0);
        set->images.push_back(image);
        ++statistics_.imagesCreated;
        ++statistics_.memoryAllocations;
    }
    if (tileCount > 0) {
        set->tileCount = tileCount;
        set->tileBytes = core::TileBufferBytes(tileCount);
        gl_.GenBuffers(1, &set->tiles);
        gl_.BindBuffer(GL_SHADER_STORAGE_BUFFER, set->tiles);
        gl_.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(set->tileBytes), nullptr,
                       GL_DYNAMIC_COPY);
        ++statistics_.memoryAllocations;
    }
    const GLenum error = gl_.GetError();
    if (error == GL_OUT_OF_MEMORY) {
        (void)CheckErrors("creating the internal targets");  // drains the errors after it
        return Fail(Status::MemoryAllocationFailed,
                    "GL_OUT_OF_MEMORY creating the internal targets (%llu bytes)",
                    static_cast<unsigned long long>(layout.totalBytes));
    }
    if (error != GL_NO_ERROR) {
        (void)CheckErrors("creating the internal targets");
        return Fail(Status::GLResourceCreationFailed,
                    "GL error 0x%04x creating the internal targets", error);
    }
    return Success();
}

void ContextImpl::DestroyTargets(GLTargetSet& set) {
    for (GLTarget& image : set.images)
        gl_.DeleteTextures(1, &image.texture);
    set.images.clear();
    if (set.tiles != 0) gl_.DeleteBuffers(1, &set.tiles);
    set.tiles = 0;
}

Result ContextImpl::FindOrCreateTargets(const core::TargetLayout& layout, uint32_t tileCount,
                                        Targets** targets) {
    // Checked before the cache can retire a set to make room for one that cannot be made. GL has
    // no portable query of the memory left: running out is GL_OUT_OF_MEMORY, reported below.
    const core::TargetLimits limits{static_cast<uint32_t>(maxTextureSize_),
                                    "GL_MAX_TEXTURE_SIZE",
                                    static_cast<uint32_t>(maxArrayTextureLayers_),
                                    "GL_MAX_ARRAY_TEXTURE_LAYERS",
                                    0,
                                    ""};
    const Result fits = core::CheckTargetLimits(layout, core::TileBufferBytes(tileCount), limits);
    if (!fits) return fits;
    return targets_.FindOrCreate(
        layout, tileCount, statistics_.renderCalls,
        [this](const core::TargetLayout& l, uint32_t tiles, GLTargetSet* set) {
            return CreateTargetSet(l, tiles, set);
        },
        [this](GLTargetSet& set) { DestroyTargets(set); }, targets);
}

// The fragment path draws every output itself, in every sample, and classifies no tiles; the
// compute path hands an output image stores cannot reach to the composite draw.
core::FrameDesc ContextImpl::Capabilities(bool computeWritesOutput) const {
    core::FrameDesc frame;
    frame.computeWritesOutput = !compute_ || computeWritesOutput;
    frame.computeWritesMultisampledOutput = true;
    frame.classifiesTiles = compute_;
    frame.fusedBlur = fusedBlur_;
    frame.computePasses = compute_;
    return frame;
}

// The compute path is taken to reach the output with image stores (a texture of a format they
// write): a renderbuffer or the default framebuffer needs the composite's target too.
Result ContextImpl::PreCreateTargets(const Parameters& parameters, const PreCreateDesc& views) {
    core::FrameSetup setup;
    Result r = core::PreparePreCreateFrame(parameters, views, Capabilities(true), &setup);
    if (!r) return r;
    GLStateGuard guard(gl_, compute_, 0);
    Targets* targets = nullptr;
    return FindOrCreateTargets(core::BuildTargetLayout(setup.plan), setup.plan.tileCount, &targets);
}

}  // namespace hbao::gl
