// Status codes and the result every call returns.
#pragma once

#include <cstdint>

namespace hbao {

// The codes of the original library that apply, in its order, then ours. Every code has a
// message (StatusMessage) and every failing call fills Result::detail with the field at fault.
enum class Status : int32_t {
    Ok = 0,
    VersionMismatch,
    NullArgument,
    InvalidProjectionMatrix,
    InvalidWorldToViewMatrix,
    InvalidNormalTextureResolution,
    InvalidNormalTextureSampleCount,
    InvalidViewportDimensions,
    InvalidViewportDepthRange,
    InvalidSecondDepthTextureResolution,
    InvalidSecondDepthTextureSampleCount,
    MemoryAllocationFailed,
    InvalidDepthTextureResolution,
    InvalidDepthTextureSampleCount,
    NoSecondLayerProvided,
    D3DFeatureLevelNotSupported,
    D3DResourceCreationFailed,
    D3D12UnsupportedDepthClampMode,
    D3D12InvalidHeapType,
    D3D12InsufficientDescriptors,
    D3D12InvalidNodeMask,
    GLInvalidTextureTarget,
    GLInvalidTextureObject,
    GLResourceCreationFailed,
    GLNullFunctionPointer,
    // Ours.
    ParameterNotFinite,             // a float parameter or input field is NaN or infinite
    ParameterOutOfRange,            // a parameter lies outside its documented range
    InvalidEnumValue,               // an enum field holds a value that names nothing
    InvalidMetersToViewSpaceUnits,  // not finite or not > 0
    InvalidOutputTextureResolution,
    InvalidOutputTextureSampleCount,
    InvalidCustomBlendState,
    UnsupportedTextureFormat,  // a view's format cannot be read or written as the library needs
    InvalidImageLayout,        // an image is not in a layout the library can use it in
    MissingDeviceFeature,      // the device lacks a feature or extension the backend needs
    VulkanCallFailed,
    GLCallFailed,
    D3DCallFailed,
    OutputAliasesInput,  // the output texture is also one of the inputs
    Count                // not a status: the number of codes
};

// A short stable name ("InvalidProjectionMatrix") and a human-readable sentence for each code.
const char* StatusName(Status status);
const char* StatusMessage(Status status);

// What a call returns: a status and a detail naming the field that was wrong and why. The detail
// is a fixed buffer so that returning a result never allocates (RenderAO must not allocate).
struct Result {
    static constexpr int kDetailCapacity = 256;

    Status status = Status::Ok;
    char detail[kDetailCapacity] = {};

    bool Ok() const { return status == Status::Ok; }
    explicit operator bool() const { return Ok(); }
};

}  // namespace hbao
