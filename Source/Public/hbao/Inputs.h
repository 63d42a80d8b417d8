// What the engine hands the library each frame, independent of the RHI: how to read the depth
// buffer, the projection, the viewport, optional normals and the size of each texture.
#pragma once

#include <cstdint>

namespace hbao {

enum class DepthType : uint32_t {
    HardwareDepths,          // post-projection z/w in [0,1], as a depth buffer holds them
    HardwareDepthsSubRange,  // the same, written with a viewport depth range [minDepth, maxDepth]
    ViewDepths,              // linear view depths (single-sample only)
};

// How the 16 floats of a Matrix4 are laid out. The library always means the matrix P that maps
// column vectors, clip = P * (x, y, z, 1). RowMajor: element (row r, column c) of P is m[4r + c];
// ColumnMajor: it is m[4c + r] (GLM's layout). A D3DX / DirectXMath matrix M built for row
// vectors (v * M) is the transpose of P, so its memory is P in ColumnMajor.
enum class MatrixLayout : uint32_t { RowMajor, ColumnMajor };

struct Matrix4 {
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    MatrixLayout layout = MatrixLayout::ColumnMajor;
};

// The range of NDC z that the projection's clip volume covers: D3D, Vulkan and GL with
// glClipControl(GL_ZERO_TO_ONE) use [0,1]; default GL uses [-1,1].
enum class ClipDepthRange : uint32_t { ZeroToOne, MinusOneToOne };

// Which NDC y the first texel row (row 0) of the depth texture shows. D3D11/D3D12: +1. Vulkan
// (no negative viewport height) and GL (whose texture row 0 is the bottom of the image): -1.
enum class NdcYAtFirstRow : uint32_t { PlusOne, MinusOne };

// Whether the far plane maps to depth 1 (standard) or 0 (reversed). A perspective matrix tells by
// itself, so Auto works there (and an explicit value is checked against it); an orthographic
// matrix cannot tell a reversed right-handed frustum from a standard left-handed one, so it needs
// Standard or Reversed.
enum class DepthDirection : uint32_t { Auto, Standard, Reversed };

struct Projection {
    Matrix4 matrix;
    ClipDepthRange clipDepthRange = ClipDepthRange::ZeroToOne;
    NdcYAtFirstRow ndcYAtFirstRow = NdcYAtFirstRow::PlusOne;
    DepthDirection depthDirection = DepthDirection::Auto;
};

// A sub-rectangle of the depth texture to process, and the depth range it was rendered with
// (used by DepthType::HardwareDepthsSubRange). With enable off the whole texture is used.
// Internal targets are sized to width x height and are rebuilt only when those change.
struct Viewport {
    bool enable = false;
    uint32_t topLeftX = 0;
    uint32_t topLeftY = 0;
    uint32_t width = 0;
    uint32_t height = 0;
    float minDepth = 0.0f;
    float maxDepth = 1.0f;
};

struct DepthDesc {
    DepthType type = DepthType::HardwareDepths;
    Projection projection;
    // World units per metre: Parameters::radius is in metres.
    float metersToViewSpaceUnits = 1.0f;
    Viewport viewport;
};

// Optional world-space normals: viewN = normalize(upper3x3(worldToView) * (texel * decodeScale +
// decodeBias)), with worldToView mapping world space to the view space the projection expects.
struct NormalDesc {
    bool enable = false;
    Matrix4 worldToView;
    float decodeScale = 1.0f;
    float decodeBias = 0.0f;
};

// The size of a texture as the backend sees it. A sampleCount above 1 is an MSAA texture: inputs
// are read at sample 0 only; an MSAA output gets the per-pixel result in every sample.
struct TextureInfo {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t sampleCount = 1;
};

// One RenderAO call's inputs, the same on every RHI: each RHI header names its texture type
// (hbao::vk::InputData = InputDataOf<vk::Texture>). A texture whose native handle is null is
// absent.
template <typename TextureT>
struct InputDataOf {
    DepthDesc depth;
    TextureT depthTexture;
    TextureT secondDepthTexture;  // absent: no second layer
    NormalDesc normals;
    TextureT normalTexture;  // read when normals.enable
};

}  // namespace hbao
