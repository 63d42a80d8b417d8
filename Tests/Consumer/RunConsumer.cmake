# CTest: install the build tree into a scratch prefix, configure and build Tests/Consumer against
# it alone (the plugin's own sources among it), and run it. -DBUILD_DIR=... -DSOURCE_DIR=...
# -DWORK_DIR=...
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/install
                RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "cmake --install failed (${r})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/Tests/Consumer -B ${WORK_DIR}/build -G Ninja
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/install
                        -DHBAO_PLUGIN_SOURCE_DIR=${SOURCE_DIR}/Plugin RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "configuring the consumer against the installed package failed (${r})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE r)
if(r)
    message(FATAL_ERROR "building the consumer failed (${r})")
endif()
set(programs consumer consumer_on_plugin_sources)
if(EXISTS ${WORK_DIR}/install/include/hbao_ogre)
    list(APPEND programs consumer_ogre)
endif()
foreach(program ${programs})
    execute_process(COMMAND ${WORK_DIR}/build/${program} RESULT_VARIABLE r)
    if(r)
        message(FATAL_ERROR "${program} failed (${r})")
    endif()
endforeach()
execute_process(COMMAND ${WORK_DIR}/build/cvar_table_on_plugin_sources RESULT_VARIABLE r
                OUTPUT_VARIABLE table)
if(r OR NOT table MATCHES "r\\.HBAO\\.Radius")
    message(FATAL_ERROR "cvar_table_on_plugin_sources failed (${r}) or printed no r.HBAO.Radius")
endif()
