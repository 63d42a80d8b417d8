# The OGRE sample as a user runs it, under an Xvfb of its own, then its pictures checked.
# Arguments: -DRUN= (run-under-xvfb.sh) -DSAMPLE= -DCHECK= -DWORK=
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${RUN} ${SAMPLE} --out ${WORK} --width 320 --height 180
                        --camera colonnade -cvar r.HBAO.Radius=1.5 --console "r.HBAO.Quality High"
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 100)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "the sample failed (${code}):\n${out}\n${err}")
endif()
# The plugin's lines reach OGRE's log.
file(READ ${WORK}/ogre.log log)
if(NOT log MATCHES "HBAO\\+ [0-9.]+ started on OpenGL")
    message(FATAL_ERROR "OGRE's log does not say HBAO+ started:\n${log}")
endif()
execute_process(COMMAND ${CHECK} ${WORK} RESULT_VARIABLE code OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "${out}${err}pictures: ${WORK}")
endif()
message(STATUS "${out}")
