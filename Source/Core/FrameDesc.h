// One RenderAO call as the core sees it: the RHI-independent part of the inputs and output, with
// the size of each texture as the backend read it from its native handle.
#pragma once

#include <hbao/HBAO.h>

namespace hbao::core {

struct FrameDesc {
    DepthDesc depth;
    TextureInfo depthTexture;
    bool hasSecondDepth = false;
    TextureInfo secondDepthTexture;
    NormalDesc normals;
    TextureInfo normalTexture;
    OutputDesc output;
    TextureInfo outputTexture;
    // What the backend's compute passes can do: write every sample of a multisampled output
    // (Vulkan with shaderStorageImageMultisample). Otherwise a graphics composite does it.
    bool computeWritesMultisampledOutput = false;
    // Whether the compute passes can write the output at all (GL: colour attachment 0 is a
    // texture of a format image stores write). Otherwise a graphics composite does it.
    bool computeWritesOutput = true;
    // Whether the backend classifies tiles (the compute path's atomics). Otherwise no tile buffer
    // is made and nothing is skipped.
    bool classifiesTiles = true;
    // Whether the blur runs as one fused pass (BlurPasses, as the backend resolved Auto).
    bool fusedBlur = false;
    // Whether the passes are compute dispatches (GL's fragment path draws them instead). Only a
    // compute CoarseAO can store each slice texel's AO at its full-resolution pixel, which saves
    // ReinterleaveAO when nothing blurs.
    bool computePasses = true;
};

}  // namespace hbao::core
