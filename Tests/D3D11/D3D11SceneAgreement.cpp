// The scene tests' cases through the D3D11 context, on the inputs the Vulkan mini-engine gave the
// plugin for each (the Linux scene tests write them: SceneExport.VulkanFramesForTheD3D11Comparison,
// Tests/SceneTests/SceneFrameFile.h), agreeing with what the plugin drew on Vulkan within 2/255 on
// every pixel: the AO view's AO, the main view's and the debug view's colours. A Windows
// executable, run under wine (Tests/Windows). Exits 77 (a skip, with the reason) where the
// release build has not written the frames.
//   hbao_d3d11_scene_agreement FRAMES_DIR
#include <hbao/D3D11.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "D3D11TestDevice.h"
#include "SceneFrameFile.h"

namespace {

using hbao::scenetests::SceneFrameFile;
using hbao::testing::D3D11TestDevice;
using hbao::testing::D3D11TestTexture;
namespace d3d11 = hbao::d3d11;

// The output, RGBA floats; empty with *why on a refusal.
std::vector<float> Render(D3D11TestDevice& d, d3d11::Context* context, const SceneFrameFile& f,
                          std::string* why) {
    const uint32_t w = f.width, h = f.height;
    D3D11TestTexture depth = d.MakeDepth(w, h, f.depth.data());
    D3D11TestTexture second = d.MakeDepth(w, h, f.secondDepth.data());
    d3d11::InputData input;
    input.depth.type = hbao::DepthType::HardwareDepths;
    input.depth.projection = f.projection;
    input.depthTexture = {depth.shaderResourceView.Get(), {w, h, 1}};
    input.secondDepthTexture = {second.shaderResourceView.Get(), {w, h, 1}};
    D3D11TestTexture normals;
    if (f.givenNormals != 0) {
        normals = d.MakeTexture(DXGI_FORMAT_R32G32B32A32_FLOAT, w, h, f.normals.data());
        input.normals.enable = true;
        input.normals.worldToView = f.worldToView;
        input.normalTexture = {normals.shaderResourceView.Get(), {w, h, 1}};
    }
    // RGBA8, as the mini-engine's outputs; the main view starts as the lit image.
    D3D11TestTexture output = d.MakeRenderTarget(DXGI_FORMAT_R8G8B8A8_UNORM, w, h, 1, true);
    if (f.view == SceneFrameFile::View::Composite) {
        std::vector<uint8_t> lit(f.lit.size());
        for (size_t i = 0; i < lit.size(); ++i)
            lit[i] = static_cast<uint8_t>(std::lround(f.lit[i] * 255.0f));
        d.Context()->UpdateSubresource(output.texture.Get(), 0, nullptr, lit.data(), w * 4, 0);
    } else {
        const float black[4] = {0, 0, 0, 1};
        d.Clear(output, black);
    }
    d3d11::OutputData target;
    target.desc.blendMode = f.view == SceneFrameFile::View::Composite
                                ? hbao::BlendMode::MultiplyRGB
                                : hbao::BlendMode::OverwriteRGB;
    target.desc.renderMask = f.renderMask;
    target.target.renderTargetView = output.renderTargetView.Get();
    target.target.info = {w, h, 1};
    const hbao::Result r = context->RenderAO(d.Context(), input, f.parameters, target);
    if (!r) {
        *why = std::string("D3D11: ") + hbao::StatusName(r.status) + ": " + r.detail;
        return {};
    }
    std::vector<float> rgba = d.Read(output.texture.Get(), 0);
    // Judged as the case is: the AO view's red channel as grey.
    if (f.view == SceneFrameFile::View::AO)
        for (size_t i = 0; i < rgba.size(); i += 4)
            rgba[i + 1] = rgba[i + 2] = rgba[i], rgba[i + 3] = 1.0f;
    return rgba;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: hbao_d3d11_scene_agreement FRAMES_DIR\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::vector<std::filesystem::path> files;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error))
        if (entry.path().extension() == ".frame") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::printf(
            "skipped: no scene frames in %s: the release preset's scene tests write them "
            "(SceneExport.VulkanFramesForTheD3D11Comparison); run those first\n",
            dir.string().c_str());
        return 77;
    }
    D3D11TestDevice d;
    if (!d.ok()) {
        std::fprintf(stderr, "error: %s\n", d.error().c_str());
        return 1;
    }
    std::printf("device: %s\n", d.Describe().c_str());
    d3d11::ContextCreateInfo info;
    info.device = d.Device();
    // The blur as the plugin's Vulkan context runs it on lavapipe (BlurPasses::Auto there).
    info.blurPasses = hbao::BlurPasses::Two;
    d3d11::Context* context = nullptr;
    const hbao::Result made = d3d11::CreateContext(info, &context);
    if (!made) {
        std::fprintf(stderr, "error: CreateContext: %s\n", made.detail);
        return 1;
    }
    int failures = 0;
    double worst = 0.0;
    std::string worstCase;
    try {
        for (const std::filesystem::path& path : files) {
            const std::string name = path.stem().string();
            SceneFrameFile f;
            std::string why;
            if (!hbao::scenetests::ReadSceneFrame(path.string(), &f, &why)) {
                std::printf("FAILED %s: %s\n", name.c_str(), why.c_str());
                ++failures;
                continue;
            }
            const std::vector<float> image = Render(d, context, f, &why);
            if (image.empty()) {
                std::printf("FAILED %s: %s\n", name.c_str(), why.c_str());
                ++failures;
                continue;
            }
            double caseWorst = 0.0;
            size_t where = 0;
            for (size_t i = 0; i < image.size(); ++i) {
                if (i % 4 == 3) continue;  // R, G and B
                const double diff = std::abs(double(image[i]) - double(f.vulkan[i]));
                if (diff > caseWorst) {
                    caseWorst = diff;
                    where = i / 4;
                }
            }
            if (caseWorst > worst) {
                worst = caseWorst;
                worstCase = name;
            }
            if (caseWorst > 2.0 / 255.0 + 1e-6) {
                std::printf("FAILED %s: D3D11 and Vulkan differ by %.2f/255 at (%zu, %zu)\n",
                            name.c_str(), caseWorst * 255.0, where % f.width, where / f.width);
                ++failures;
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        context->Release();
        return 1;
    }
    context->Release();
    std::printf("%zu cases compared: %d failed, the largest difference %.2f/255 (%s)\n",
                files.size(), failures, worst * 255.0, worstCase.c_str());
    return failures == 0 ? 0 : 1;
}
