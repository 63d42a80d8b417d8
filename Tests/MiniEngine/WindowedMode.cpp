// The windowed mode, for a person tuning the AO: a GLFW window showing the frame's AO over the
// lit image (or the AO, the lit image, the normals), an orbit/fly camera, and a Dear ImGui panel
// with every r.HBAO.* variable as a control, a console line taking the plugin's commands, and
// the per-pass GPU timings. On Vulkan or OpenGL (--rhi gl): this file is the part both share,
// WindowPresenter.h the part that is not (VulkanWindowPresenter.cpp, GLWindowPresenter.cpp).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/ConsoleVariables.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "PngWriter.h"
#include "WindowPresenter.h"

namespace hbao::mini {

namespace {

// The window: without a client API for Vulkan, with a GL 4.5 core debug context for OpenGL.
struct GlfwSession {
    GLFWwindow* window = nullptr;
    GlfwSession(uint32_t width, uint32_t height, bool openGL) {
        glfwSetErrorCallback(
            [](int, const char* what) { std::fprintf(stderr, "GLFW: %s\n", what); });
        if (!glfwInit())
            throw std::runtime_error(
                "--window: GLFW could not start (no display? run under xvfb-run, or set "
                "DISPLAY)");
        if (openGL) {
            glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
            glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
            glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
            glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
        } else {
            if (!glfwVulkanSupported()) {
                glfwTerminate();
                throw std::runtime_error("--window: GLFW finds no Vulkan loader");
            }
            glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        }
        glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
        window = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height),
                                  "HBAO+ mini-engine", nullptr, nullptr);
        if (window == nullptr) {
            glfwTerminate();
            throw std::runtime_error(openGL ? "--window: glfwCreateWindow failed (an OpenGL 4.5 "
                                              "core context, above)"
                                            : "--window: glfwCreateWindow failed");
        }
    }
    ~GlfwSession() {
        glfwDestroyWindow(window);
        glfwTerminate();
    }
};

// Dear ImGui's context, for the backends WindowPresenter starts and shuts down within it.
struct ImGuiSession {
    ImGuiSession() {
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
        ImGui::StyleColorsDark();
    }
    ~ImGuiSession() { ImGui::DestroyContext(); }
};

// Orbit (left drag, wheel) around a target; fly (W/A/S/D/Q/E) moves eye and target together.
struct OrbitCamera {
    glm::dvec3 target{0.0};
    double distance = 10.0, yaw = 0.0, pitch = 0.0;
    double yfov = 1.0472, nearPlane = 0.05, farPlane = 0.0;

    void StartFrom(const ViewCamera& camera, const GltfScene& scene) {
        const glm::dvec3 centre = (scene.boundsMin + scene.boundsMax) * 0.5;
        // Orbit around the point of the view axis nearest the scene's centre.
        distance = std::max(glm::dot(centre - camera.eye, camera.forward), 1.0);
        target = camera.eye + camera.forward * distance;
        yaw = std::atan2(-camera.forward.x, -camera.forward.z);
        pitch = std::asin(std::clamp(-camera.forward.y, -1.0, 1.0));
    }
    glm::dvec3 Eye() const {
        const glm::dvec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                              std::cos(yaw) * std::cos(pitch));
        return target + back * distance;
    }
    ViewCamera View(double aspect) const {
        ViewCamera c = LookAtCamera(Eye(), target, yfov, aspect, nearPlane, farPlane);
        c.name = "orbit";
        return c;
    }
};

constexpr float kPanelMargin = 8.0f;
constexpr float kPanelWidth = 300.0f;  // Tests/SceneTests/ScreenshotCheck.cpp knows this too

struct PanelState {
    int shown = 0;  // 0 AO over lit, 1 AO, 2 lit, 3 normals
    char commandLine[256] = {};
    std::vector<std::string> consoleLog;
};

void Execute(FrameEngine& engine, PanelState& panel, const std::string& line) {
    const plugin::CommandResult r =
        plugin::ExecuteCommand(engine.Plugin().Console(), line, plugin::SetBy::Console);
    panel.consoleLog.push_back(std::string("> ").append(line));
    if (!r.output.empty()) panel.consoleLog.push_back(r.output);
    if (panel.consoleLog.size() > 200)
        panel.consoleLog.erase(panel.consoleLog.begin(), panel.consoleLog.end() - 200);
}

void DrawPanel(FrameEngine& engine, PanelState& panel, const PassTimings& timings,
               const ViewCamera& camera) {
    // Top left, a third of the width at most, never taller than the window: the frame stays
    // visible beside it.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, display.y - 2 * kPanelMargin),
                             ImGuiCond_FirstUseEver);
    ImGui::Begin("HBAO+");
    ImGui::PushItemWidth(kPanelWidth * 0.4f);
    const char* shownNames[] = {"AO over lit", "AO", "lit", "normals (debug view)"};
    ImGui::Combo("show", &panel.shown, shownNames, 4);
    ImGui::Text("camera %s", camera.name.c_str());
    if (ImGui::CollapsingHeader("GPU time", ImGuiTreeNodeFlags_DefaultOpen)) {
        if (!timings.valid) ImGui::TextUnformatted("(no timestamps yet)");
        for (uint32_t i = 0; i < timings.count; ++i)
            ImGui::Text("%-16s %7.3f ms", timings.passes[i].pass, timings.passes[i].milliseconds);
        if (timings.valid) ImGui::Text("%-16s %7.3f ms", "total", timings.totalMilliseconds);
    }
    if (ImGui::CollapsingHeader("r.HBAO.*", ImGuiTreeNodeFlags_DefaultOpen)) {
        const plugin::ViewSettings settings = engine.Plugin().Console().Snapshot();
        for (const plugin::ConsoleVariable& v : plugin::ConsoleVariables()) {
            const double value = v.get(settings);
            std::string set;
            switch (v.type) {
                case plugin::ValueType::Bool: {
                    bool on = value != 0.0;
                    if (ImGui::Checkbox(v.name, &on)) set.assign(1, on ? '1' : '0');
                    break;
                }
                case plugin::ValueType::Choice: {
                    int current = 0;
                    for (size_t i = 0; i < v.choices.size(); ++i)
                        if (v.choices[i].value == value) current = static_cast<int>(i);
                    if (ImGui::BeginCombo(v.name, v.choices[current].text)) {
                        for (size_t i = 0; i < v.choices.size(); ++i)
                            if (ImGui::Selectable(v.choices[i].text, int(i) == current))
                                set = v.choices[i].text;
                        ImGui::EndCombo();
                    }
                    break;
                }
                case plugin::ValueType::Int:
                case plugin::ValueType::Float: {
                    float f = static_cast<float>(value);
                    // Unbounded ranges get a drag without limits; the console refuses the rest.
                    const float lo = std::isfinite(v.minimum) ? float(v.minimum) : 0.0f;
                    const float hi = std::isfinite(v.maximum) ? float(v.maximum) : 0.0f;
                    const float speed = std::isfinite(v.maximum) && std::isfinite(v.minimum)
                                            ? float(v.maximum - v.minimum) / 200.0f
                                            : 0.01f;
                    if (ImGui::DragFloat(v.name, &f, speed, lo, hi, "%.3f"))
                        set = std::to_string(f);
                    break;
                }
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", v.help);
            if (!set.empty()) Execute(engine, panel, std::string(v.name) + " " + set);
        }
    }
    if (ImGui::CollapsingHeader("Console", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::BeginChild("log", ImVec2(0, 100), true);
        for (const std::string& line : panel.consoleLog)
            ImGui::TextWrapped("%s", line.c_str());
        ImGui::SetScrollHereY(1.0f);
        ImGui::EndChild();
        if (ImGui::InputText("command", panel.commandLine, sizeof(panel.commandLine),
                             ImGuiInputTextFlags_EnterReturnsTrue)) {
            Execute(engine, panel, panel.commandLine);
            panel.commandLine[0] = '\0';
        }
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

// True when the user moved the camera.
bool MoveCamera(GLFWwindow* window, OrbitCamera& orbit, double dt, glm::dvec2& lastCursor) {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    const glm::dvec2 cursor(x, y), delta = cursor - lastCursor;
    lastCursor = cursor;
    if (ImGui::GetIO().WantCaptureMouse || ImGui::GetIO().WantCaptureKeyboard) return false;
    bool moved = false;
    if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS &&
        (delta.x != 0.0 || delta.y != 0.0)) {
        moved = true;
        orbit.yaw -= delta.x * 0.005;
        orbit.pitch = std::clamp(orbit.pitch + delta.y * 0.005, -1.5, 1.5);
    }
    const glm::dvec3 forward = glm::normalize(orbit.target - orbit.Eye());
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.0, 1.0, 0.0)));
    const double speed = std::max(orbit.distance, 1.0) * dt;
    glm::dvec3 move(0.0);
    if (glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS) move += forward;
    if (glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS) move -= forward;
    if (glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS) move += right;
    if (glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS) move -= right;
    if (glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0;
    if (glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0;
    orbit.target += move * speed;
    return moved || move != glm::dvec3(0.0);
}

double g_scroll = 0.0;

}  // namespace

void WriteScreenshot(const std::string& path, uint32_t width, uint32_t height,
                     const uint8_t* texels, bool bgr, bool bottomUp) {
    Image<Float4> image(width, height);
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* row = texels + size_t{4} * width * (bottomUp ? height - 1 - y : y);
        for (uint32_t x = 0; x < width; ++x) {
            const uint8_t* p = row + size_t{4} * x;
            const float a = p[0] / 255.0f, b = p[1] / 255.0f, c = p[2] / 255.0f;
            image.At(x, y) = bgr ? Float4{c, b, a, 1.0f} : Float4{a, b, c, 1.0f};
        }
    }
    if (!WriteRgb(path, image)) throw std::runtime_error("--screenshot: cannot write " + path);
}

int RunWindowed(const MainOptions& o) {
    const std::string path = o.scene.empty() ? BundledScenePath() : o.scene;
    GltfScene scene;
    std::string error;
    if (!LoadScene(path, &scene, &error, MakeLoadOptions(o))) {
        std::fprintf(stderr, "error: --scene: %s\n", error.c_str());
        return 2;
    }
    const double aspect = double(o.width) / o.height;
    ViewCamera start;
    if (!ChooseCommandLineCamera(scene, o, aspect, &start, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 2;
    }
    GlfwSession glfw(o.width, o.height, o.rhi == "gl");
    ImGuiSession imgui;
    std::unique_ptr<WindowPresenter> window =
        o.rhi == "gl" ? StartGLWindow(o, glfw.window) : StartVulkanWindow(o, glfw.window);
    FrameEngine& engine = window->Engine();
    if (!RunExecCommands(engine, o.exec)) return 2;
    engine.LoadScene(scene);
    std::printf("  device %s, scene %s; close the window to quit\n", engine.DeviceName().c_str(),
                path.c_str());
    glfwSetScrollCallback(glfw.window, [](GLFWwindow* w, double dx, double dy) {
        ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
        g_scroll += dy;
    });

    OrbitCamera orbit;
    orbit.StartFrom(start, scene);
    orbit.farPlane = 0.0;  // infinite: the orbit may go anywhere
    orbit.nearPlane = std::max(0.01, glm::length(scene.boundsMax - scene.boundsMin) * 1e-4);
    PanelState panel;
    PassTimings timings;
    glm::dvec2 cursor(0.0);
    double lastTime = glfwGetTime();
    int result = 0;
    bool userMoved = false;
    glfwGetCursorPos(glfw.window, &cursor.x, &cursor.y);
    for (uint32_t frame = 0; !glfwWindowShouldClose(glfw.window); ++frame) {
        // With --frames the window closes itself (tests); without, it runs until closed.
        const bool last = o.framesGiven && frame + 1 >= o.frames;
        glfwPollEvents();
        const double now = glfwGetTime();
        userMoved |= MoveCamera(glfw.window, orbit, now - lastTime, cursor);
        lastTime = now;
        if (g_scroll != 0.0) {
            orbit.distance = std::max(orbit.distance * std::pow(0.9, g_scroll), 0.05);
            g_scroll = 0.0;
            userMoved = true;
        }
        // The start camera (the file's, perspective or orthographic) until the user moves it.
        const ViewCamera camera = userMoved ? orbit.View(aspect) : start;

        window->NewImGuiFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        DrawPanel(engine, panel, timings, camera);
        ImGui::Render();

        FrameRequest request;
        request.camera = camera;
        request.width = o.width;
        request.height = o.height;
        request.gbufferNormals = o.normals == "gbuffer";
        const auto shown = static_cast<ShownImage>(panel.shown);
        request.debugNormals = shown == ShownImage::Normals;
        // The lit image is the composite target without the AO multiplied over it.
        if (shown == ShownImage::Lit) request.composite = false;
        const Result status = window->Present(request, shown, last ? o.screenshot : std::string());
        if (!status.Ok()) {
            std::fprintf(stderr, "error: frame %u: %s: %s\n", frame, StatusName(status.status),
                         status.detail);
            result = 1;
            break;
        }
        engine.Plugin().GetTimings(&timings);
        if (last) break;
    }
    window->Close();
    if (ReportValidationMessages(engine)) return 3;
    if (result == 0 && !o.screenshot.empty()) std::printf("wrote %s\n", o.screenshot.c_str());
    return result;
}

}  // namespace hbao::mini
