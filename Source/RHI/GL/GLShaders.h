// The GLSL the GL backend compiles: the same sources as the Vulkan SPIR-V (Shaders/), embedded as
// text, with their includes expanded here and, in place of their #version line, the path's
// header (#version and extensions) and a prologue of defines (HBAO_GL, the switch values, the
// resource-type variant).
#pragma once

#include <string>
#include <string_view>

namespace hbao::gl {

// False (with the missing file's name in *error) when a source or one of its includes is not
// embedded.
bool BuildShaderSource(std::string_view file, std::string_view header, std::string_view prologue,
                       std::string* source, std::string* error);

}  // namespace hbao::gl
