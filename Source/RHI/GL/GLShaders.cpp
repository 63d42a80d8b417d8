#include "RHI/GL/GLShaders.h"

namespace hbao::gl {
namespace {

struct GlslFile {
    std::string_view name;
    std::string_view text;
};

#define HBAO_GLSL_FILE(name, text) GlslFile{name, text},
constexpr GlslFile kFiles[] = {
#include "GLSLSources.inc"
};
#undef HBAO_GLSL_FILE

const GlslFile* Find(std::string_view name) {
    for (const GlslFile& f : kFiles)
        if (f.name == name) return &f;
    return nullptr;
}

bool StartsWith(std::string_view line, std::string_view prefix) {
    const size_t first = line.find_first_not_of(" \t");
    return first != std::string_view::npos && line.substr(first).substr(0, prefix.size()) == prefix;
}

// Appends the file line by line: #include "X" becomes X's text (every include has a guard, so
// repeats expand to nothing after the first), and the Vulkan-only lines (#version, the include
// extension) are dropped.
bool Append(std::string_view name, std::string* out, std::string* error, int depth) {
    const GlslFile* file = depth < 8 ? Find(name) : nullptr;
    if (file == nullptr) {
        *error = depth < 8 ? "no embedded GLSL source named " + std::string(name)
                           : "includes nested too deep at " + std::string(name);
        return false;
    }
    std::string_view text = file->text;
    while (!text.empty()) {
        const size_t end = text.find('\n');
        const std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        if (StartsWith(line, "#version") || StartsWith(line, "#extension GL_GOOGLE_include")) {
            out->push_back('\n');
            continue;
        }
        if (StartsWith(line, "#include <")) {  // C++ only (HBAOShared.h, under __cplusplus)
            out->push_back('\n');
            continue;
        }
        if (StartsWith(line, "#include")) {
            const size_t open = line.find('"'), close = line.rfind('"');
            if (open == std::string_view::npos || close <= open) {
                *error = "malformed #include in " + std::string(name);
                return false;
            }
            if (!Append(line.substr(open + 1, close - open - 1), out, error, depth + 1))
                return false;
            continue;
        }
        out->append(line);
        out->push_back('\n');
    }
    return true;
}

}  // namespace

bool BuildShaderSource(std::string_view file, std::string_view header, std::string_view prologue,
                       std::string* source, std::string* error) {
    source->assign(header);
    source->append(prologue);
    return Append(file, source, error, 0);
}

}  // namespace hbao::gl
