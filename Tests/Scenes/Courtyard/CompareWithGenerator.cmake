# Runs make_courtyard.py into OUT_DIR and compares its output byte for byte with the committed
# courtyard.gltf and courtyard.bin in COMMITTED_DIR, so the committed files cannot drift from the
# script. Run by CTest as Scenes.CourtyardIsTheGeneratorsOutput:
#   cmake -DPYTHON=... -DSCRIPT=.../make_courtyard.py -DOUT_DIR=... -DCOMMITTED_DIR=... -P this
foreach(var PYTHON SCRIPT OUT_DIR COMMITTED_DIR)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "CompareWithGenerator.cmake: -D${var}=... is required")
    endif()
endforeach()

# A fresh folder, so that files left by an earlier run cannot stand in for missing output.
file(REMOVE_RECURSE "${OUT_DIR}")
execute_process(COMMAND "${PYTHON}" "${SCRIPT}" "${OUT_DIR}" RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "${SCRIPT} failed (${result})")
endif()

set(differ "")
foreach(name courtyard.gltf courtyard.bin)
    if(NOT EXISTS "${OUT_DIR}/${name}")
        message(FATAL_ERROR "${SCRIPT} did not write ${name}")
    endif()
    execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files
                            "${OUT_DIR}/${name}" "${COMMITTED_DIR}/${name}"
                    RESULT_VARIABLE result)
    if(NOT result EQUAL 0)
        list(APPEND differ "${name}")
    endif()
endforeach()
if(differ)
    message(FATAL_ERROR "In ${COMMITTED_DIR}, the committed ${differ} not what make_courtyard.py "
                        "writes now (in ${OUT_DIR}). Regenerate and commit:\n"
                        "  python3 Tests/Scenes/Courtyard/make_courtyard.py Tests/Scenes/Courtyard")
endif()
message(STATUS "courtyard.gltf and courtyard.bin are make_courtyard.py's output")
