// Checks a screenshot of the windowed mode against the headless render of the same view: the
// window must show the frame (right of the panel, within the scene tests' tolerance) and the
// Dear ImGui panel over it (top left, clearly unlike the frame there).
// Usage: hbao_screenshot_check SCREENSHOT.png HEADLESS_AO_OVER_LIT.png
#include <cstdio>
#include <string>

#include "ImageCompare.h"
#include "PngReader.h"

using namespace hbao;

namespace {

// Tests/MiniEngine/WindowedMode.cpp: the panel is 300 pixels wide, 8 from the top left corner.
constexpr uint32_t kPanelRight = 8 + 300;

scenetests::Image<scenetests::Float4> Crop(const scenetests::Image<scenetests::Float4>& image,
                                           uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
    scenetests::Image<scenetests::Float4> out(x1 - x0, y1 - y0);
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = x0; x < x1; ++x)
            out.At(x - x0, y - y0) = image.At(x, y);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s SCREENSHOT.png HEADLESS.png\n", argv[0]);
        return 2;
    }
    scenetests::Image<scenetests::Float4> shot, frame;
    std::string error;
    if (!mini::ReadPng(argv[1], &shot, &error) || !mini::ReadPng(argv[2], &frame, &error)) {
        std::fprintf(stderr, "error: %s\n", error.c_str());
        return 1;
    }
    if (shot.width != frame.width || shot.height != frame.height || shot.width <= kPanelRight + 8) {
        std::fprintf(stderr, "error: the screenshot is %ux%u, the frame %ux%u\n", shot.width,
                     shot.height, frame.width, frame.height);
        return 1;
    }
    const scenetests::Tolerance tolerance;  // the scene tests' 5/255 on all but 0.1 %
    const auto outside =
        scenetests::Compare(Crop(shot, kPanelRight + 8, 0, shot.width, shot.height),
                            Crop(frame, kPanelRight + 8, 0, frame.width, frame.height), tolerance);
    if (!outside.Passes(tolerance)) {
        std::fprintf(stderr, "error: beside the panel the window does not show the frame: %s\n",
                     outside.Describe(tolerance).c_str());
        return 1;
    }
    const auto panel = scenetests::Compare(Crop(shot, 16, 16, kPanelRight - 8, 120),
                                           Crop(frame, 16, 16, kPanelRight - 8, 120), tolerance);
    if (static_cast<double>(panel.pixelsOver) < 0.5 * static_cast<double>(panel.pixels)) {
        std::fprintf(stderr, "error: no panel over the frame at the top left: %s\n",
                     panel.Describe(tolerance).c_str());
        return 1;
    }
    std::printf("the window shows the frame (%s) and the panel (%.0f %% of its area differs)\n",
                outside.Describe(tolerance).c_str(),
                100.0 * static_cast<double>(panel.pixelsOver) / static_cast<double>(panel.pixels));
    return 0;
}
