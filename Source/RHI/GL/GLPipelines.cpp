// The GL context's programs: the embedded GLSL compiled at run time, one program per shader
// variant and switch values (the switches as defines, from the core's one list), made before a
// call records.
#include <cstring>
#include <string>

#include "Core/ResultBuilder.h"
#include "RHI/GL/GLContextImpl.h"
#include "RHI/GL/GLConversions.h"
#include "RHI/GL/GLShaders.h"

namespace hbao::gl {

using core::Fail;
using core::Success;

Result ContextImpl::Compile(GLenum stage, const char* file, const std::string& prologue,
                            GLuint* shader) {
    std::string source, error;
    if (!BuildShaderSource(file, glslHeader_, prologue, &source, &error)) {
        return Fail(Status::GLResourceCreationFailed, "%s", error.c_str());
    }
    *shader = gl_.CreateShader(stage);
    const char* text = source.c_str();
    gl_.ShaderSource(*shader, 1, &text, nullptr);
    gl_.CompileShader(*shader);
    GLint ok = GL_FALSE;
    gl_.GetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[200] = {};
        gl_.GetShaderInfoLog(*shader, sizeof(log), nullptr, log);
        gl_.DeleteShader(*shader);
        *shader = 0;
        return Fail(Status::GLResourceCreationFailed, "compiling %s: %s", file, log);
    }
    return Success();
}

Result ContextImpl::GetProgram(const char* module, bool graphics, bool msaaInput, bool msaaOutput,
                               GLint outputFormat, const core::SwitchValues& switches,
                               CachedProgram* program) {
    for (const CachedProgram& p : programs_) {
        if (std::strcmp(p.module, module) == 0 && p.graphics == graphics &&
            p.msaaInput == msaaInput && p.msaaOutput == msaaOutput &&
            p.outputFormat == outputFormat &&
            std::memcmp(p.switches.values, switches.values, sizeof(switches.values)) == 0) {
            *program = p;
            return Success();
        }
    }
    std::string prologue = "#define HBAO_GL 1\n";
    // Composite.frag is a fragment shader of its own; the passes' .comp files become one on the
    // fragment path.
    const bool composite = std::strcmp(module, "Composite") == 0;
    if (graphics && !composite) prologue += "#define HBAO_FRAGMENT 1\n";
    for (uint32_t i = 0; i < core::kSwitchCount; ++i) {
        const core::SwitchInfo& s = core::Switches()[i];
        const int32_t value = switches.values[i];
        prologue += "#define ";
        prologue += s.name;
        prologue += "_VALUE ";
        prologue += s.isBool ? (value != 0 ? "true" : "false") : std::to_string(value);
        prologue += '\n';
    }
    if (msaaInput) prologue += "#define HBAO_MSAA_INPUT 1\n";
    if (msaaOutput) prologue += "#define HBAO_OUTPUT_MS 1\n";
    if (const char* q = OutputQualifier(outputFormat)) {
        prologue += "#define HBAO_OUTPUT_FORMAT ";
        prologue += q;
        prologue += '\n';
    }
    GLuint stages[2] = {};
    const std::string source = std::string(module) + (composite ? ".frag" : ".comp");
    Result r = Compile(graphics ? GL_FRAGMENT_SHADER : GL_COMPUTE_SHADER, source.c_str(), prologue,
                       &stages[0]);
    if (r && graphics)
        r = Compile(GL_VERTEX_SHADER, "Composite.vert", "#define HBAO_GL 1\n", &stages[1]);
    if (!r) {
        if (stages[0] != 0) gl_.DeleteShader(stages[0]);
        return r;
    }
    const GLuint p = gl_.CreateProgram();
    for (GLuint shader : stages) {
        if (shader == 0) continue;
        gl_.AttachShader(p, shader);
        gl_.DeleteShader(shader);  // freed with the program
    }
    gl_.LinkProgram(p);
    GLint ok = GL_FALSE;
    gl_.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[200] = {};
        gl_.GetProgramInfoLog(p, sizeof(log), nullptr, log);
        gl_.DeleteProgram(p);
        return Fail(Status::GLResourceCreationFailed, "linking %s: %s", module, log);
    }
    CachedProgram cached{module, graphics, msaaInput, msaaOutput, outputFormat, switches, p, -1};
    if (graphics) cached.sliceLocation = gl_.GetUniformLocation(p, "hbaoFragmentSlice");
    programs_.push_back(cached);
    ++statistics_.pipelinesCreated;
    *program = cached;  // a copy: the cache may grow (and move) before the call is recorded
    return CheckErrors("program creation");
}

// Programs for every pass, before recording.
Result ContextImpl::PreparePrograms(CallResources& call) {
    const core::PassPlan& plan = call.setup->plan;
    const bool msaaInput = call.input->depthTexture.info.sampleCount > 1;
    const bool msaaOutput =
        call.output->target.info.sampleCount > 1 && call.outputImage.texture != 0;
    for (uint32_t i = 0; i < plan.count; ++i) {
        const core::PlannedPass& pass = plan.passes[i];
        const bool composite = pass.kind == core::PassKind::Composite;
        const core::PassShader shader =
            composite ? core::PassShader{"Composite", false, false} : core::ShaderFor(pass.kind);
        // Image stores need the output's format qualifier; draws do not.
        const bool stores = compute_ && shader.outputVariant;
        Result r = GetProgram(shader.name, composite || !compute_, shader.inputVariant && msaaInput,
                              stores && msaaOutput, stores ? call.outputImage.format : 0,
                              core::PassSwitchValues(plan.features, pass), &call.programs[i]);
        if (!r) return r;
    }
    return Success();
}

}  // namespace hbao::gl
