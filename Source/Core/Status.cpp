#include <hbao/Status.h>

#include <cstddef>

namespace hbao {
namespace {

struct StatusText {
    const char* name;
    const char* message;
};

// Indexed by Status; the static_assert below keeps it the same length as the enum.
constexpr StatusText kStatusTexts[] = {
    {"Ok", "Success."},
    {"VersionMismatch",
     "The application was compiled against other HBAO+ headers than the "
     "library was built with."},
    {"NullArgument", "A required pointer or handle is null."},
    {"InvalidProjectionMatrix",
     "The projection matrix is not a usable perspective or "
     "orthographic projection."},
    {"InvalidWorldToViewMatrix",
     "The world-to-view matrix for the input normals is not "
     "finite or its upper 3x3 is singular."},
    {"InvalidNormalTextureResolution",
     "The normal texture does not have the depth texture's "
     "size."},
    {"InvalidNormalTextureSampleCount",
     "The normal texture does not have the depth texture's "
     "sample count."},
    {"InvalidViewportDimensions",
     "The viewport is empty or does not lie inside the depth "
     "texture."},
    {"InvalidViewportDepthRange",
     "The viewport depth range is not 0 <= minDepth < maxDepth "
     "<= 1."},
    {"InvalidSecondDepthTextureResolution",
     "The second depth layer does not have the depth "
     "texture's size."},
    {"InvalidSecondDepthTextureSampleCount",
     "The second depth layer does not have the depth "
     "texture's sample count."},
    {"MemoryAllocationFailed", "An allocation failed."},
    {"InvalidDepthTextureResolution", "The depth texture has no pixels."},
    {"InvalidDepthTextureSampleCount",
     "The depth texture's sample count is not usable for "
     "this depth type."},
    {"NoSecondLayerProvided", "Dual-layer AO is enabled but no second depth layer was given."},
    {"D3DFeatureLevelNotSupported", "The D3D device's feature level is below 11_0."},
    {"D3DResourceCreationFailed", "Creating a D3D resource failed."},
    {"D3D12UnsupportedDepthClampMode", "This depth clamp mode is not supported on D3D12."},
    {"D3D12InvalidHeapType", "A descriptor heap of the wrong type was given."},
    {"D3D12InsufficientDescriptors",
     "The descriptor heap range lent to the context is too "
     "small."},
    {"D3D12InvalidNodeMask", "The node mask names no node of the device."},
    {"GLInvalidTextureTarget", "A GL texture has a target the library cannot read."},
    {"GLInvalidTextureObject", "A GL texture name is not a texture object."},
    {"GLResourceCreationFailed", "Creating a GL resource failed."},
    {"GLNullFunctionPointer", "A GL entry point the library needs was not found."},
    {"ParameterNotFinite", "A value is NaN or infinite."},
    {"ParameterOutOfRange", "A parameter lies outside its documented range."},
    {"InvalidEnumValue", "An enum field holds a value that names nothing."},
    {"InvalidMetersToViewSpaceUnits",
     "MetersToViewSpaceUnits must be finite and greater "
     "than 0."},
    {"InvalidOutputTextureResolution", "The output texture does not contain the viewport."},
    {"InvalidOutputTextureSampleCount",
     "The output texture's sample count is not a power of "
     "two from 1 to 64."},
    {"InvalidCustomBlendState", "The custom blend state holds an invalid field."},
    {"UnsupportedTextureFormat", "A texture's format is not one the library can use there."},
    {"InvalidImageLayout", "An image is not in a layout the library can use it in."},
    {"MissingDeviceFeature", "The device lacks a feature or extension the backend needs."},
    {"VulkanCallFailed", "A Vulkan call failed."},
    {"GLCallFailed", "A GL call raised an error."},
    {"D3DCallFailed", "A D3D call failed."},
    {"OutputAliasesInput", "The output texture is also one of the inputs."},
};
static_assert(sizeof(kStatusTexts) / sizeof(kStatusTexts[0]) == static_cast<size_t>(Status::Count),
              "every Status needs a name and a message");

const StatusText* Find(Status status) {
    const auto index = static_cast<int32_t>(status);
    if (index < 0 || index >= static_cast<int32_t>(Status::Count)) return nullptr;
    return &kStatusTexts[index];
}

}  // namespace

const char* StatusName(Status status) {
    const StatusText* text = Find(status);
    return text ? text->name : "UnknownStatus";
}

const char* StatusMessage(Status status) {
    const StatusText* text = Find(status);
    return text ? text->message : "The status code names nothing.";
}

}  // namespace hbao
