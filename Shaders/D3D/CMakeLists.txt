# The compute shaders for D3D, from the same GLSL as Vulkan and GL: no HLSL is kept in the project.
# Each module variant goes
#   GLSL --glslangValidator--> SPIR-V --spirv-cross--> HLSL --fixup_hlsl.py--> HLSL
#        --hlsl2dxbc (vkd3d-compiler 2.1)--> DXBC, one per prebuilt switch set
# and every DXBC is disassembled and type-checked (check_dxbc_types.py); a hit fails the build.
# The DXBC is embedded as byte arrays in hbao_dxbc, with a table looked up by variant and switch
# values (DXBCShaders.h). Shader model 5.0 (cs_5_0), which D3D12 runs at every feature level;
# 5.1's only gain here would be register spaces, which the slot table does not need.
#
# The multisampled-output variants (_msout) are not built: SM 5 has no multisampled UAVs
# (RWTexture2DMS), so a D3D backend writes a multisampled output through the graphics composite.
#
# The prebuilt switch sets are the library's defaults and every combination the conformance suite
# and the D3D12 test run (PrebuiltSwitches.txt says why each is there). For the 17 module variants
# that is 308 table entries over 167 distinct DXBC (2.8 MB in the library), from 471 compiles with
# the switch checks: 1 min 31 s with -j1 on two shared cores (Debian 12), most of it the blur's
# 150 entries; fetching the compiler adds about 5 s to the first configure of a build tree.

# The HLSL compiler: Debian testing's vkd3d-compiler, fetched into the build tree at configure time
# (Debian 12 has no HLSL compiler). The second configure finds it there and only self-tests it.
execute_process(COMMAND bash ${PROJECT_SOURCE_DIR}/ThirdParty/setup-hlsl-compiler.sh
                        ${HBAO_HLSL_COMPILER_DIR}
                RESULT_VARIABLE hbao_hlsl_setup_result)
if(NOT hbao_hlsl_setup_result EQUAL 0)
    message(FATAL_ERROR "HBAO+: ThirdParty/setup-hlsl-compiler.sh could not make the HLSL compiler "
                        "(its message is above). Configure with -DHBAO_BUILD_D3D12=OFF to build "
                        "without the D3D12 shaders.")
endif()
set(HBAO_HLSL_COMPILER_STAMP ${HBAO_HLSL_COMPILER_DIR}/.complete)
set(HBAO_DXBC_PROFILE cs_5_0)
set(HBAO_SPIRV_CROSS_OPTIONS --hlsl --shader-model 50
    # The tile buffer as a UAV in every pass, read-only ones included, so that fixup_hlsl.py
    # rewrites one declaration form and every pass binds it at u7 (HBAO_D3D_TILES_UAV).
    --hlsl-force-storage-buffer-as-uav
    # vkd3d-compiler 2.1 miscompiles CoarseAO (clamp to border with foreground or background AO)
    # through spirv-cross's uninitialised `||` temporary, silently; initialised, it is right.
    --force-zero-initialized-variables)

set(HBAO_SHADER_SOURCE ${PROJECT_SOURCE_DIR}/Shaders)
set(HBAO_D3D_SCRIPTS ${CMAKE_CURRENT_SOURCE_DIR})
set(HBAO_DXBC_OUT ${CMAKE_CURRENT_BINARY_DIR}/dxbc)
file(MAKE_DIRECTORY ${HBAO_DXBC_OUT})
file(GLOB hbao_d3d_shader_includes ${HBAO_SHADER_SOURCE}/*.glsl ${HBAO_SHADER_SOURCE}/*.h)
set(HBAO_DXBC_INCLUDES)
set(HBAO_DXBC_INCLUDE_LINES "")
set(HBAO_DXBC_ENTRY_LINES "")
set(hbao_checked_modules)

# One module variant: Shaders/<source> (a stage of `module`, as PrebuiltSwitches.txt names it)
# compiled for `profile`, with the defines after the name.
function(hbao_dxbc_variant module source profile name)
    set(defines)
    foreach(define IN LISTS ARGN)
        list(APPEND defines -D${define})
    endforeach()
    set(base ${HBAO_DXBC_OUT}/${name})
    # The glslang command of the Vulkan build (Shaders/CMakeLists.txt), to a .spv file, with
    # HBAO_EXPLICIT_ROUNDING: no compiler on the way to DXBC and back keeps `precise`
    # (CoarseAO.comp says where that matters); and HBAO_D3D, the D3D registers' bindings
    # (HBAOBindings.h), which spirv-cross writes as the registers.
    add_custom_command(
        OUTPUT ${base}.hlsl
        COMMAND ${HBAO_GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${HBAO_SHADER_SOURCE}
                ${defines} -DHBAO_EXPLICIT_ROUNDING -DHBAO_D3D -o ${base}.spv ${HBAO_SHADER_SOURCE}/${source}
        COMMAND ${HBAO_SPIRV_CROSS} ${HBAO_SPIRV_CROSS_OPTIONS} --output ${base}.raw.hlsl ${base}.spv
        COMMAND ${HBAO_DEBIAN_PYTHON3} ${HBAO_D3D_SCRIPTS}/fixup_hlsl.py ${base}.raw.hlsl
                ${base}.hlsl
        DEPENDS ${HBAO_SHADER_SOURCE}/${source} ${hbao_d3d_shader_includes}
                ${HBAO_D3D_SCRIPTS}/fixup_hlsl.py
        COMMENT "spirv-cross: ${source} -> ${name}.hlsl"
        VERBATIM)
    # The first variant of each of the module's sources (the composite's two stages are two files
    # of one module) also checks that the switches it is looked up on are all that change its code
    # (build_dxbc.py --check-reads).
    set(check)
    if(NOT "${module}/${source}" IN_LIST hbao_checked_modules)
        set(check --check-reads)
        set(hbao_checked_modules ${hbao_checked_modules} "${module}/${source}" PARENT_SCOPE)
    endif()
    add_custom_command(
        OUTPUT ${base}.inc
        COMMAND ${HBAO_DEBIAN_PYTHON3} ${HBAO_D3D_SCRIPTS}/build_dxbc.py
                --switches ${HBAO_SHADER_SOURCE}/HBAOSwitches.h
                --list ${HBAO_D3D_SCRIPTS}/PrebuiltSwitches.txt --module ${module}
                --variant ${name} --hlsl ${base}.hlsl --compiler ${HBAO_HLSL_COMPILER_DIR}/bin
                --profile ${profile} --work ${base}.work --output ${base}.inc ${check}
        DEPENDS ${base}.hlsl ${HBAO_D3D_SCRIPTS}/build_dxbc.py
                ${HBAO_D3D_SCRIPTS}/check_dxbc_types.py ${HBAO_D3D_SCRIPTS}/PrebuiltSwitches.txt
                ${HBAO_SHADER_SOURCE}/HBAOSwitches.h ${HBAO_HLSL_COMPILER_STAMP}
        COMMENT "hlsl2dxbc: ${name}.hlsl -> ${name}.inc (every prebuilt switch set)"
        VERBATIM)
    string(MAKE_C_IDENTIFIER ${name} id)
    set(HBAO_DXBC_INCLUDES ${HBAO_DXBC_INCLUDES} ${base}.inc PARENT_SCOPE)
    set(HBAO_DXBC_INCLUDE_LINES "${HBAO_DXBC_INCLUDE_LINES}#include \"${name}.inc\"\n" PARENT_SCOPE)
    set(HBAO_DXBC_ENTRY_LINES "${HBAO_DXBC_ENTRY_LINES}    HBAO_DXBC_ENTRIES_${id} \\\n"
        PARENT_SCOPE)
endfunction()

# The module variants of Shaders/CMakeLists.txt (hbao_module_lines, hbao_formats), less _msout.
foreach(line IN LISTS hbao_module_lines)
    string(REGEX REPLACE "X\\(([A-Za-z]+), ([01]), ([01])\\)" "\\1;\\2;\\3" fields "${line}")
    list(GET fields 0 module)
    list(GET fields 1 reads_inputs)
    list(GET fields 2 stores_output)
    set(inputs "")
    if(reads_inputs)
        list(APPEND inputs "_msin")
    endif()
    foreach(input "" ${inputs})
        set(input_define)
        if(input STREQUAL "_msin")
            set(input_define HBAO_MSAA_INPUT)
        endif()
        if(NOT stores_output)
            hbao_dxbc_variant(${module} ${module}.comp ${HBAO_DXBC_PROFILE} ${module}${input}
                              ${input_define})
            continue()
        endif()
        foreach(format IN LISTS hbao_formats)
            hbao_dxbc_variant(${module} ${module}.comp ${HBAO_DXBC_PROFILE}
                              ${module}_${format}${input} HBAO_OUTPUT_FORMAT=${format}
                              ${input_define})
        endforeach()
    endforeach()
endforeach()

# The graphics composite's two stages (a full-screen triangle and the AO with the power), for what
# the compute passes cannot write.
hbao_dxbc_variant(Composite Composite.vert vs_5_0 CompositeVertex)
hbao_dxbc_variant(Composite Composite.frag ps_5_0 CompositeFragment)

# Written only when it changes, so that a reconfigure rebuilds nothing.
file(WRITE ${HBAO_DXBC_OUT}/DXBCVariants.inc.new
     "// Generated by Shaders/D3D/CMakeLists.txt.\n${HBAO_DXBC_INCLUDE_LINES}\n"
     "#define HBAO_DXBC_ALL_ENTRIES \\\n${HBAO_DXBC_ENTRY_LINES}\n")
configure_file(${HBAO_DXBC_OUT}/DXBCVariants.inc.new ${HBAO_DXBC_OUT}/DXBCVariants.inc COPYONLY)

add_library(hbao_dxbc STATIC DXBCShaders.cpp ${HBAO_DXBC_INCLUDES})
# Installed with hbao_d3d12, which links it; its header is the build's only.
target_include_directories(hbao_dxbc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                     PRIVATE ${HBAO_DXBC_OUT})
target_link_libraries(hbao_dxbc PUBLIC $<BUILD_INTERFACE:hbao_shader_interface>
                      PRIVATE $<BUILD_INTERFACE:hbao_warnings>)
