# CTest: install the build tree into a scratch prefix, configure and build Tests/Consumer against
# it alone, and run it. -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/install
                RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "cmake --install failed (${r})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/Tests/Consumer -B ${WORK_DIR}/build -G Ninja
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/install RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "configuring the consumer against the installed package failed (${r})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "building the consumer failed (${r})")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "the consumer failed (${r})")
endif()
