#include "D3D12SceneRun.h"

#include <hbao/D3D12.h>

#include <cmath>
#include <exception>
#include <vector>

#include "D3D12TestDevice.h"

namespace hbao::scenetests {

using testing::D3D12TestDevice;
using testing::D3D12TestTexture;

namespace {
constexpr uint32_t kCallsInFlight = 4;
}  // namespace

struct D3D12SceneRunner::State {
    D3D12TestDevice device;
    std::unique_ptr<testing::D3D12LentHeaps> heaps;
    d3d12::Context* context = nullptr;
    ~State() {
        if (context != nullptr) context->Release();
    }
};

D3D12SceneRunner::D3D12SceneRunner() : state_(std::make_unique<State>()) {
    State& s = *state_;
    if (!s.device.ok()) {
        error_ = s.device.error();
        return;
    }
    try {
        s.heaps = std::make_unique<testing::D3D12LentHeaps>(s.device.Device(), kCallsInFlight);
        d3d12::ContextCreateInfo info = s.heaps->Info();
        // The blur as the plugin's Vulkan context runs it on lavapipe (BlurPasses::Auto there).
        info.blurPasses = BlurPasses::Two;
        const Result r = d3d12::CreateContext(info, &s.context);
        if (!r) error_ = std::string(StatusName(r.status)) + ": " + r.detail;
    } catch (const std::exception& e) {
        error_ = e.what();
    }
}

D3D12SceneRunner::~D3D12SceneRunner() = default;

bool D3D12SceneRunner::Render(const D3D12SceneInputs& in, mini::Image<mini::Float4>* out,
                              std::string* why) {
    if (!error_.empty()) {
        *why = error_;
        return false;
    }
    State& s = *state_;
    D3D12TestDevice& d = s.device;
    const mini::FrameImages& images = *in.images;
    const uint32_t w = images.depth.width, h = images.depth.height;
    try {
        const auto depthTexture = [&](const mini::Image<double>& depth) {
            std::vector<float> texels(depth.texels.begin(), depth.texels.end());
            D3D12TestTexture t =
                d.MakeTexture(DXGI_FORMAT_D32_FLOAT, w, h, 1, 1, D3D12_RESOURCE_FLAG_NONE);
            d.Upload(t, texels.data());
            d.Transition(t, D3D12_RESOURCE_STATE_DEPTH_READ |
                                D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
            return t;
        };
        D3D12TestTexture depth = depthTexture(images.depth);
        D3D12TestTexture second = depthTexture(images.secondDepth);
        d3d12::InputData input;
        input.depth.type = DepthType::HardwareDepths;
        input.depth.projection = in.projection;
        input.depthTexture = {depth.resource.Get(), {}, depth.state, {w, h, 1}};
        input.secondDepthTexture = {second.resource.Get(), {}, second.state, {w, h, 1}};
        D3D12TestTexture normals;
        if (in.givenNormals) {
            normals =
                d.MakeTexture(DXGI_FORMAT_R32G32B32A32_FLOAT, w, h, 1, 1, D3D12_RESOURCE_FLAG_NONE);
            d.Upload(normals, images.normals.texels.data());
            d.Transition(normals, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
            input.normals.enable = true;
            input.normals.worldToView = in.worldToView;
            input.normalTexture = {normals.resource.Get(), {}, normals.state, {w, h, 1}};
        }
        // RGBA8, as the mini-engine's outputs; the main view starts as the lit image.
        D3D12TestTexture output = d.MakeTexture(
            DXGI_FORMAT_R8G8B8A8_UNORM, w, h, 1, 1,
            D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET | D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS);
        if (in.view == D3D12SceneInputs::View::Composite) {
            std::vector<uint8_t> lit(size_t{w} * h * 4);
            for (size_t i = 0; i < images.lit.texels.size(); ++i) {
                const mini::Float4& t = images.lit.texels[i];
                const float channels[4] = {t.r, t.g, t.b, t.a};
                for (int c = 0; c < 4; ++c)
                    lit[4 * i + c] = static_cast<uint8_t>(std::lround(channels[c] * 255.0f));
            }
            d.Upload(output, lit.data());
            d.Transition(output, D3D12_RESOURCE_STATE_RENDER_TARGET);
            d.Submit();
        } else {
            const float black[4] = {0, 0, 0, 1};
            d.Clear(output, black);
        }
        d3d12::OutputData target;
        target.desc.blendMode = in.view == D3D12SceneInputs::View::Composite
                                    ? BlendMode::MultiplyRGB
                                    : BlendMode::OverwriteRGB;
        target.desc.renderMask = in.renderMask;
        target.target.resource = output.resource.Get();
        target.target.state = output.state;
        target.target.info = {w, h, 1};
        const Result r = s.context->RenderAO(d.List(), input, in.parameters, target);
        d.Submit();
        if (!r) {
            *why = std::string("D3D12: ") + StatusName(r.status) + ": " + r.detail;
            return false;
        }
        const std::vector<float> rgba = d.Read(output, 0);
        *out = mini::Image<mini::Float4>(w, h);
        for (size_t i = 0; i < out->texels.size(); ++i)
            out->texels[i] = {rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]};
        const std::vector<std::string> messages = d.TakeMessages();
        if (!messages.empty()) {
            *why = "validation layer under vkd3d: " + messages.front();
            return false;
        }
        return true;
    } catch (const std::exception& e) {
        *why = e.what();
        return false;
    }
}

}  // namespace hbao::scenetests
