# HBAO+ in OGRE 1.12 (GL3Plus render system): hbao_ogre, the custom composition pass "HBAOPlus"
# and its compositor, material and GLSL (Media/). Built only where OGRE 1.12 and GLX are found
# (Debian: libogre-1.12-dev); installed as the package's optional component Ogre.
find_package(OGRE 1.12 QUIET CONFIG)
find_package(OpenGL QUIET COMPONENTS GLX)
if(NOT OGRE_FOUND OR NOT OpenGL_GLX_FOUND)
    message(STATUS "HBAO+: OGRE 1.12 (Debian: libogre-1.12-dev) or GLX not found: the OGRE "
                   "integration is not built")
    return()
endif()
set(HBAO_OGRE_MEDIA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/Media CACHE INTERNAL "")
set(HBAO_OGRE_PLUGIN_DIR ${OGRE_PLUGIN_DIR} CACHE INTERNAL "")

add_library(hbao_ogre STATIC Source/OgreHBAO.cpp Source/OgreProjection.cpp)
target_include_directories(hbao_ogre PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Public>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hbao_ogre PUBLIC hbao_plugin OgreMain PRIVATE OpenGL::GLX
                      $<BUILD_INTERFACE:hbao_warnings>)
