// The windowed mode on OpenGL (--window --rhi gl): GLMiniEngine on the GLFW window's GL 4.5
// core debug context (its entry points through glfwGetProcAddress, its KHR_debug messages
// collected), the image shown blitted into the default framebuffer, Dear ImGui's OpenGL3
// backend drawing the panel over it, glfwSwapBuffers to present; --screenshot reads the back
// buffer (glReadPixels) before the swap.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "GLMiniEngine.h"
#include "WindowPresenter.h"

namespace hbao::mini {

namespace {

void* GlfwGetProcAddress(const char* name, void*) {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

class GLWindow final : public WindowPresenter {
public:
    GLWindow(const MainOptions& o, GLFWwindow* window) : window_(window) {
        glfwMakeContextCurrent(window);
        glfwSwapInterval(1);
        readPixels_ = reinterpret_cast<PFNGLREADPIXELSPROC>(glfwGetProcAddress("glReadPixels"));
        if (readPixels_ == nullptr)
            throw std::runtime_error("--window: the OpenGL context has no glReadPixels");
        const PluginStartup startup = MakeEngineOptions(o, false, {});
        engine_ = std::make_unique<GLMiniEngine>(startup, &GlfwGetProcAddress, nullptr);
        try {
            glfwBackend_ = ImGui_ImplGlfw_InitForOpenGL(window, true);
            // GLSL 4.10 core and later: the backend's layout(location) shaders.
            glBackend_ = ImGui_ImplOpenGL3_Init("#version 450 core");
            if (!glfwBackend_ || !glBackend_)
                throw std::runtime_error(
                    "--window: Dear ImGui's GLFW or OpenGL3 backend did not start");
        } catch (...) {
            Close();
            throw;
        }
    }
    ~GLWindow() override { Close(); }

    FrameEngine& Engine() override { return *engine_; }
    void NewImGuiFrame() override { ImGui_ImplOpenGL3_NewFrame(); }

    Result Present(const FrameRequest& request, ShownImage shown,
                   const std::string& screenshotPath) override {
        const FrameResult frame = engine_->RenderFrame(request);
        const GLFrameTargets* t = engine_->Targets();
        if (t == nullptr) return frame.status;
        const hbao::testing::GLFunctions& gl = engine_->gl();
        int width = 0, height = 0;
        glfwGetFramebufferSize(window_, &width, &height);
        const GLuint source = shown == ShownImage::Ao        ? t->aoFramebuffer
                              : shown == ShownImage::Normals ? t->debugNormalsFramebuffer
                                                             : t->compositeFramebuffer;
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, source);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        gl.Disable(GL_SCISSOR_TEST);
        // Row 0 of the engine's textures is the image's top row (GLSceneRenderer.h), row 0 of
        // the default framebuffer its bottom one: the blit turns the image over.
        gl.BlitFramebuffer(0, 0, GLint(t->width), GLint(t->height), 0, height, width, 0,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        gl.Viewport(0, 0, width, height);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!screenshotPath.empty()) {
            std::vector<uint8_t> texels(size_t{4} * size_t(width) * size_t(height));
            gl.ReadBuffer(GL_BACK);
            gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
            readPixels_(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
            WriteScreenshot(screenshotPath, uint32_t(width), uint32_t(height), texels.data(), false,
                            true);
        }
        glfwSwapBuffers(window_);
        return frame.status;
    }

    void Close() override {
        if (glBackend_) ImGui_ImplOpenGL3_Shutdown();
        if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
        glBackend_ = glfwBackend_ = false;
    }

private:
    GLFWwindow* window_;
    PFNGLREADPIXELSPROC readPixels_ = nullptr;
    std::unique_ptr<GLMiniEngine> engine_;
    bool glfwBackend_ = false, glBackend_ = false;
};

}  // namespace

std::unique_ptr<WindowPresenter> StartGLWindow(const MainOptions& options, GLFWwindow* window) {
    return std::make_unique<GLWindow>(options, window);
}

}  // namespace hbao::mini
