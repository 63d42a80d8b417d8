// Conversions between the core's terms and GL's: formats, texture targets, blend state and the
// frame description.
#pragma once

#include <hbao/GL.h>

#include "Core/FrameDesc.h"
#include "Core/TargetLayout.h"
#include "RHI/GL/GLFunctions.h"

namespace hbao::gl {

// The GLSL format qualifier of an output format image stores write; null for the others.
const char* OutputQualifier(GLint internalFormat);

struct TexelFormat {
    GLenum internalFormat, format, type;
};
TexelFormat ToTexelFormat(core::TargetFormat format);
bool IsTextureTarget(GLenum target);
GLenum ToGL(BlendFactor factor);
GLenum ToGL(BlendOp op);

// The call's frame, on a backend with the capabilities in `backend` (its computeWrites* and
// classifiesTiles fields).
core::FrameDesc ToFrameDesc(const InputData& input, const OutputData& output,
                            const core::FrameDesc& backend);

}  // namespace hbao::gl
