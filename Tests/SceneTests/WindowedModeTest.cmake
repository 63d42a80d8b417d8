# The windowed mode under Xvfb: the same view rendered headless and in a window (with the
# validation layer on Vulkan, KHR_debug on OpenGL), then the window's screenshot checked against
# the headless frame of the same RHI.
# Arguments: -DENGINE= -DXVFB_RUN= -DCHECK= -DWORK= [-DRHI=vulkan|gl]
# On OpenGL the window's context is GLX on Xvfb (Mesa's llvmpipe), the headless one EGL's.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
if(NOT DEFINED RHI)
    set(RHI vulkan)
endif()
set(view --validation --rhi ${RHI} --width 640 --height 360 --camera overview)
execute_process(COMMAND ${ENGINE} ${view} --out ${WORK}/headless
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "headless run failed (${code}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24"
                        ${ENGINE} ${view} --window --frames 4 --screenshot ${WORK}/window.png
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "windowed run failed (${code}):\n${out}\n${err}")
endif()
# The window must have rendered with the RHI asked for (the engine names its device).
if(RHI STREQUAL "gl" AND NOT out MATCHES "device [^\n]*\\(OpenGL 4\\.[5-9]\\)")
    message(FATAL_ERROR "the windowed run did not say it rendered with OpenGL 4.5:\n${out}")
endif()
execute_process(COMMAND ${CHECK} ${WORK}/window.png ${WORK}/headless/ao_over_lit.png
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "${out}${err}screenshot: ${WORK}/window.png")
endif()
message(STATUS "${out}")
