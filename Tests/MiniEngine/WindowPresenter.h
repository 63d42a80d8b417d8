// The windowed mode's one API-specific piece: what starts the engine on the window, draws a
// frame into it with the Dear ImGui panel over it, and saves a screenshot. WindowedMode.cpp
// holds everything else (the window, the camera, the panel, the loop) once for both RHIs.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "CommandLine.h"
#include "FrameEngine.h"

struct GLFWwindow;

namespace hbao::mini {

// What the window shows (the panel's "show" choice, in its order).
enum class ShownImage { AoOverLit = 0, Ao = 1, Lit = 2, Normals = 3 };

class WindowPresenter {
public:
    virtual ~WindowPresenter() = default;

    // The engine, started on the window's device or context.
    virtual FrameEngine& Engine() = 0;
    // Dear ImGui's renderer backend's part of a new frame (before ImGui_ImplGlfw_NewFrame).
    virtual void NewImGuiFrame() = 0;
    // Renders `request`'s views, shows `shown` over the whole window with ImGui's draw data
    // (ImGui::Render() has run) over it and presents; with a screenshot path, the presented
    // image is also written there as PNG. Returns the engine's status for the frame.
    virtual Result Present(const FrameRequest& request, ShownImage shown,
                           const std::string& screenshotPath) = 0;
    // Shuts Dear ImGui's backends down and lets the window's resources go; the engine stays, so
    // that its driver messages can be read after. The destructor does it if it has not been.
    virtual void Close() = 0;
};

// Writes 8-bit texels, 4 bytes each (RGBA, or BGRA with `bgr`; the fourth is ignored), rows
// from the top (or from the bottom with `bottomUp`), as the --screenshot PNG; throws
// std::runtime_error when the file cannot be written.
void WriteScreenshot(const std::string& path, uint32_t width, uint32_t height,
                     const uint8_t* texels, bool bgr, bool bottomUp);

// Each starts the engine on `window` (made by WindowedMode.cpp for that RHI), then Dear ImGui's
// GLFW and renderer backends on it; Dear ImGui's context must exist. Throw std::runtime_error.
std::unique_ptr<WindowPresenter> StartVulkanWindow(const MainOptions& options, GLFWwindow* window);
std::unique_ptr<WindowPresenter> StartGLWindow(const MainOptions& options, GLFWwindow* window);

}  // namespace hbao::mini
