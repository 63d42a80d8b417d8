// The GL context's internal targets, visible to the backend's tests (which read them back to
// compare each pass with the CPU reference).
#pragma once

#include <hbao/GL.h>

#include <vector>

#include "Core/TargetLayout.h"

namespace hbao::gl {

struct GLTarget {
    core::InternalTarget desc;
    GLuintType texture = 0;  // GL_TEXTURE_2D_ARRAY for layered targets, else GL_TEXTURE_2D
    GLenumType internalFormat = 0;
};

// The size-dependent targets of one target layout (viewport size and feature set).
struct GLTargetSet {
    std::vector<GLTarget> images;
    GLuintType tiles = 0;  // per-tile view-depth ranges (nearest keys, then farthest)
    uint32_t tileCount = 0;
    uint64_t tileBytes = 0;
    const GLTarget* Find(core::TargetId id) const;
};

// The targets the last RenderAO used, for tests; null when none.
const GLTargetSet* LastTargetSet(const Context* context);

}  // namespace hbao::gl
