# The shared constant header is an interface library: the core includes it as C++, and the
# shader build (with the Vulkan backend) compiles it as GLSL.
add_library(hbao_shader_interface INTERFACE)
target_include_directories(hbao_shader_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
