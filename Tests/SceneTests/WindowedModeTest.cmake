# The windowed mode under Xvfb: the same view rendered headless and in a window (with the
# validation layer), then the window's screenshot checked against the headless frame.
# Arguments: -DENGINE= -DXVFB_RUN= -DCHECK= -DWORK=
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(view --validation --width 640 --height 360 --camera overview)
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
execute_process(COMMAND ${CHECK} ${WORK}/window.png ${WORK}/headless/ao_over_lit.png
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "${out}${err}screenshot: ${WORK}/window.png")
endif()
message(STATUS "${out}")
