# Runs the mini-engine on bad input and checks it fails cleanly: a non-zero exit code (not a
# signal: a crash or an abort fails this), the expected phrase in its error output, no validation
# message, and no hang (CTest's timeout). Arguments: -DENGINE=exe -DARGS="a|b" -DEXPECT=regex
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${ENGINE} ${ARGS}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code MATCHES "^[0-9]+$")
    message(FATAL_ERROR "the engine did not exit normally: ${code}\n${out}\n${err}")
endif()
if(code EQUAL 0)
    message(FATAL_ERROR "the engine exited 0 on bad input\n${out}\n${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
    message(FATAL_ERROR "the error output lacks '${EXPECT}':\n${err}")
endif()
if(err MATCHES "validation:" OR out MATCHES "validation:")
    message(FATAL_ERROR "a validation message was printed:\n${err}")
endif()
message(STATUS "exit ${code}: ${err}")
