configure_file(HBAOVersion.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/HBAOVersion.h @ONLY)

# The API-agnostic core: validation, projection analysis, constants, jitter, the pass plan.
add_library(hbao_core STATIC
    Core/FrameConstants.cpp
    Core/FrameSetup.cpp
    Core/Jitter.cpp
    Core/PassPlan.cpp
    Core/Projection.cpp
    Core/ResultBuilder.cpp
    Core/TargetLayout.cpp
    Core/Status.cpp
    Core/Validation.cpp
    Core/VersionCheck.cpp)
target_include_directories(hbao_core
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Public ${CMAKE_CURRENT_SOURCE_DIR}
    PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hbao_core PUBLIC hbao_shader_interface PRIVATE hbao_warnings)

# The CPU reference of the whole pipeline, in double precision.
add_library(hbao_reference STATIC
    Reference/Blur.cpp
    Reference/CoarseAO.cpp
    Reference/Composite.cpp
    Reference/Depth.cpp
    Reference/Normals.cpp
    Reference/Pipeline.cpp)
target_link_libraries(hbao_reference PUBLIC hbao_core glm::glm PRIVATE hbao_warnings)

# The Vulkan backend: the pass plan as compute dispatches.
add_library(hbao_vulkan STATIC RHI/Vulkan/VulkanContext.cpp RHI/Vulkan/VulkanShaders.cpp)
target_link_libraries(hbao_vulkan PUBLIC hbao_core Vulkan::Vulkan
                      PRIVATE hbao_spirv_headers hbao_warnings)
# `VkXxxCreateInfo info{VK_STRUCTURE_TYPE_...}` zero-fills the rest on purpose.
target_compile_options(hbao_vulkan PRIVATE -Wno-missing-field-initializers)
