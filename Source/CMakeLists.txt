configure_file(HBAOVersion.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/HBAOVersion.h @ONLY)

# The API-agnostic core: validation, projection analysis, constants, jitter, the pass plan.
add_library(hbao_core STATIC
    Core/CoverageRing.cpp
    Core/FrameConstants.cpp
    Core/FrameSetup.cpp
    Core/Jitter.cpp
    Core/ParameterTable.cpp
    Core/PassBindings.cpp
    Core/PassPlan.cpp
    Core/Projection.cpp
    Core/ResultBuilder.cpp
    Core/ShaderVariants.cpp
    Core/TargetLayout.cpp
    Core/Status.cpp
    Core/TimestampRing.cpp
    Core/Validation.cpp
    Core/VersionCheck.cpp)
# Only the public API headers are the core's interface, in the build tree as installed: the plugin
# and an engine see what an installed package gives them and nothing more.
target_include_directories(hbao_core
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Public>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hbao_core PRIVATE $<BUILD_INTERFACE:hbao_shader_interface>
                                        $<BUILD_INTERFACE:hbao_warnings>)

# The core's own headers ("Core/...", "Reference/...", "RHI/...") and the shader interface they
# include, for what is built beside them: the backends, the reference and the tests that read
# their internals. Never installed or exported.
add_library(hbao_core_internal INTERFACE)
target_include_directories(hbao_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbao_core_internal INTERFACE hbao_core hbao_shader_interface)

# The CPU reference of the whole pipeline, in double precision.
add_library(hbao_reference STATIC
    Reference/Blur.cpp
    Reference/CoarseAO.cpp
    Reference/Composite.cpp
    Reference/Depth.cpp
    Reference/Normals.cpp
    Reference/Pipeline.cpp)
# Its headers include the core's, so whoever uses the reference reads the core's internals too.
target_link_libraries(hbao_reference PUBLIC hbao_core_internal glm::glm PRIVATE hbao_warnings)

# The Vulkan backend: the pass plan as compute dispatches.
add_library(hbao_vulkan STATIC
    RHI/Vulkan/VulkanComposite.cpp
    RHI/Vulkan/VulkanContext.cpp
    RHI/Vulkan/VulkanConversions.cpp
    RHI/Vulkan/VulkanPipelines.cpp
    RHI/Vulkan/VulkanRecording.cpp
    RHI/Vulkan/VulkanShaders.cpp
    RHI/Vulkan/VulkanTargets.cpp)
target_link_libraries(hbao_vulkan PUBLIC hbao_core Vulkan::Vulkan
                      PRIVATE $<BUILD_INTERFACE:hbao_core_internal>
                              $<BUILD_INTERFACE:hbao_spirv_headers> $<BUILD_INTERFACE:hbao_warnings>)
# `VkXxxCreateInfo info{VK_STRUCTURE_TYPE_...}` zero-fills the rest on purpose.
target_compile_options(hbao_vulkan PRIVATE -Wno-missing-field-initializers)

# The GL backend: the same pass plan as compute dispatches (GL 4.3+), from the same GLSL, compiled
# at run time. It links no GL library: the application hands it the entry points. Only the
# header GL/glcorearb.h (Debian libgl-dev) is needed to build it.
add_library(hbao_gl STATIC
    RHI/GL/GLComposite.cpp
    RHI/GL/GLContext.cpp
    RHI/GL/GLConversions.cpp
    RHI/GL/GLFunctions.cpp
    RHI/GL/GLPipelines.cpp
    RHI/GL/GLRecording.cpp
    RHI/GL/GLShaders.cpp
    RHI/GL/GLStateGuard.cpp
    RHI/GL/GLTargets.cpp)
target_include_directories(hbao_gl PRIVATE ${HBAO_GLCOREARB_INCLUDE_DIR})
target_link_libraries(hbao_gl PUBLIC hbao_core
                      PRIVATE $<BUILD_INTERFACE:hbao_core_internal>
                              $<BUILD_INTERFACE:hbao_glsl_sources> $<BUILD_INTERFACE:hbao_warnings>)

# The D3D12 backend: the same pass plan as compute dispatches and the graphics composite, from the
# DXBC of Shaders/D3D. On Linux it builds against vkd3d's D3D12 (libvkd3d-utils gives
# D3D12SerializeRootSignature), which runs it over Vulkan for the tests; on Windows against d3d12.h.
if(HBAO_BUILD_D3D12)
    # What the two D3D backends share (RHI/DXGI): the DXGI formats and the DXBC lookup.
    add_library(hbao_dxgi STATIC RHI/DXGI/DXBCLookup.cpp RHI/DXGI/DXGIFormats.cpp)
    target_link_libraries(hbao_dxgi PRIVATE $<BUILD_INTERFACE:hbao_core_internal> hbao_dxbc
                                            $<BUILD_INTERFACE:hbao_warnings>)
    if(NOT WIN32)
        target_link_libraries(hbao_dxgi PRIVATE PkgConfig::VKD3D_UTILS)
    endif()
    add_library(hbao_d3d12 STATIC
        RHI/D3D12/D3D12Composite.cpp
        RHI/D3D12/D3D12Context.cpp
        RHI/D3D12/D3D12Conversions.cpp
        RHI/D3D12/D3D12Pipelines.cpp
        RHI/D3D12/D3D12Recording.cpp
        RHI/D3D12/D3D12RootSignature.cpp
        RHI/D3D12/D3D12Targets.cpp)
    # The methods that return a structure follow the Windows calling convention only with
    # WIDL_EXPLICIT_AGGREGATE_RETURNS (vkd3d's and MinGW's headers alike).
    target_compile_definitions(hbao_d3d12 PUBLIC NOMINMAX WIDL_EXPLICIT_AGGREGATE_RETURNS)
    if(WIN32)
        target_link_libraries(hbao_d3d12 PUBLIC d3d12)
    else()
        target_link_libraries(hbao_d3d12 PUBLIC PkgConfig::VKD3D_UTILS)
    endif()
    target_link_libraries(hbao_d3d12 PUBLIC hbao_core
                          PRIVATE $<BUILD_INTERFACE:hbao_core_internal> hbao_dxbc hbao_dxgi
                                  $<BUILD_INTERFACE:hbao_warnings>)
    # `D3D12_XXX_DESC desc{}` zero-fills the rest on purpose.
    target_compile_options(hbao_d3d12 PRIVATE -Wno-missing-field-initializers)
    # Calls through vkd3d's COM vtables (C structures, no C++ type information) are what UBSan's
    # vptr check cannot follow.
    if(HBAO_SANITIZE)
        target_compile_options(hbao_d3d12 PRIVATE -fno-sanitize=vptr)
    endif()
endif()

# The D3D11 backend: the same pass plan as compute dispatches and the graphics composite, from the
# same DXBC as D3D12, on the application's device context. Windows only (d3d11.h; the Linux suite
# tests it under wine: Tests/Windows).
if(HBAO_BUILD_D3D12 AND WIN32)
    add_library(hbao_d3d11 STATIC
        RHI/D3D11/D3D11Composite.cpp
        RHI/D3D11/D3D11Context.cpp
        RHI/D3D11/D3D11Conversions.cpp
        RHI/D3D11/D3D11Pipelines.cpp
        RHI/D3D11/D3D11Recording.cpp
        RHI/D3D11/D3D11StateGuard.cpp
        RHI/D3D11/D3D11Targets.cpp)
    target_compile_definitions(hbao_d3d11 PUBLIC NOMINMAX WIDL_EXPLICIT_AGGREGATE_RETURNS)
    target_link_libraries(hbao_d3d11 PUBLIC hbao_core d3d11 dxguid
                          PRIVATE $<BUILD_INTERFACE:hbao_core_internal> hbao_dxbc hbao_dxgi
                                  $<BUILD_INTERFACE:hbao_warnings>)
    # `D3D11_XXX_DESC desc{}` zero-fills the rest on purpose.
    target_compile_options(hbao_d3d11 PRIVATE -Wno-missing-field-initializers)
endif()
