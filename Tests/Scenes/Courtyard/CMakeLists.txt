# Courtyard: the mini-engine's bundled default glTF scene. courtyard.gltf and courtyard.bin are
# checked in, and are make_courtyard.py's output; the tests keep it that way, and check the
# file's structure with the standard library alone (the C++ loader has its own tests).
# HBAO_DEBIAN_PYTHON3 (/usr/bin/python3) is set by Tests/CMakeLists.txt.
add_test(NAME Scenes.CourtyardIsTheGeneratorsOutput
         COMMAND ${CMAKE_COMMAND}
                 -DPYTHON=${HBAO_DEBIAN_PYTHON3}
                 -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/make_courtyard.py
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/regenerated
                 -DCOMMITTED_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareWithGenerator.cmake)
add_test(NAME Scenes.CourtyardIsValidGltf
         COMMAND ${HBAO_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_courtyard.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/courtyard.gltf)
set_tests_properties(Scenes.CourtyardIsTheGeneratorsOutput Scenes.CourtyardIsValidGltf
                     PROPERTIES TIMEOUT 60)
