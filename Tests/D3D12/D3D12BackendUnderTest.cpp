// The D3D12 backend under test, on the test device's D3D12 (D3D12TestDevice.h: libvkd3d-utils over
// lavapipe with the Khronos validation layer on Linux, d3d12.dll on Windows). The inputs come as
// an engine's would (a depth buffer in DEPTH_READ | NON_PIXEL_SHADER_RESOURCE, the rest shader
// resources), the output as the render target it was cleared as, and the context makes every view
// itself.
#include <hbao/D3D12.h>

#include "../Conformance/BackendUnderTest.h"
#include "D3D12TestDevice.h"
#include "RHI/D3D12/D3D12Context.h"

namespace hbao::testing {
namespace {

DXGI_FORMAT ToDxgi(OutputFormat f) {
    switch (f) {
        case OutputFormat::RGBA32F:
            return DXGI_FORMAT_R32G32B32A32_FLOAT;
        case OutputFormat::RGBA16F:
            return DXGI_FORMAT_R16G16B16A16_FLOAT;
        case OutputFormat::RGBA8:
            return DXGI_FORMAT_R8G8B8A8_UNORM;
    }
    return DXGI_FORMAT_UNKNOWN;
}

class D3D12Backend final : public BackendUnderTest {
public:
    D3D12Backend() {
        if (device_.ok())
            heaps_ = std::make_unique<D3D12LentHeaps>(device_.Device(), kCallsInFlight);
    }
    ~D3D12Backend() override {
        ReleaseFrame();
        ReleaseContext();
    }
    std::string Name() const override { return "D3D12"; }
    std::string Describe() const override { return D3D12TestDevice::Runtime(); }
    std::string DeviceError() const override {
        return device_.ok() || device_.validationLayerTakenByTheProcess() ? "" : device_.error();
    }
    // Where the Vulkan backends' tests loaded the validation layer first, vkd3d cannot load its
    // own: the suites' main runs each backend's tests in a process of their own for that
    // (OneBackendAProcess.cpp), and CTest runs one test a process anyway.
    std::string NotRunnableHere() const override {
        return device_.validationLayerTakenByTheProcess() ? device_.error() : "";
    }
    bool ComputeWritesOutput(OutputFormat f) const override {
        return device_.TypedUavLoads(ToDxgi(f));
    }

    Result CreateContext(const ContextOptions& options) override {
        ReleaseContext();
        d3d12::ContextCreateInfo info = heaps_->Info();
        info.enableTimestamps = options.timestamps;
        info.timestampQueue = device_.Queue();
        info.blurPasses = options.blurPasses;
        return d3d12::CreateContext(info, &context_);
    }
    void ReleaseContext() override {
        if (context_ != nullptr) context_->Release();
        context_ = nullptr;
    }
    ContextBase* Context() override { return context_; }
    Result GetTimings(PassTimings* t) override { return context_->GetTimings(t); }
    Result GetCallTimings(uint64_t call, PassTimings* t) override {
        return context_->GetCallTimings(call, t);
    }
    // Every Submit of the test device waits for its fence.
    void WaitIdle() override {}

    Result Render(const TestFrame& frame, const Parameters& parameters) override {
        ReleaseFrame();
        const DepthImage& di = frame.depthImage;
        const uint32_t w = di.width, h = di.height;
        d3d12::InputData input;
        input.depth = frame.depth;
        depth_ = Upload(di);
        input.depthTexture = {depth_.resource.Get(), {}, depth_.state, {w, h, di.samples}};
        if (frame.secondDepthImage.texels != nullptr) {
            second_ = Upload(frame.secondDepthImage);
            input.secondDepthTexture = {
                second_.resource.Get(), {}, second_.state, {w, h, frame.secondDepthImage.samples}};
        }
        if (frame.normalTexels != nullptr) {
            normals_ = device_.MakeTexture(DXGI_FORMAT_R32G32B32A32_FLOAT, w, h, 1, 1,
                                           D3D12_RESOURCE_FLAG_NONE);
            device_.Upload(normals_, frame.normalTexels->data());
            device_.Transition(normals_, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
            input.normals = frame.normals;
            input.normalTexture = {normals_.resource.Get(), {}, normals_.state, {w, h, 1}};
        }
        // Single-sampled outputs allow both paths (compute stores, the composite's draw).
        const uint32_t samples = frame.outputSamples;
        out_ = device_.MakeTexture(ToDxgi(frame.outputFormat), w, h, 1, samples,
                                   samples > 1 ? D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET
                                               : D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET |
                                                     D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS);
        const reference::Float4& k = frame.outputClear;
        const float clear[4] = {k.r, k.g, k.b, k.a};
        device_.Clear(out_, clear);
        d3d12::OutputData output;
        output.desc = frame.output;
        output.target.resource = out_.resource.Get();
        output.target.state = out_.state;
        output.target.info = {w, h, samples};
        const Result result = context_->RenderAO(device_.List(), input, parameters, output);
        device_.Submit();
        return result;
    }

    void ReleaseFrame() override {
        for (D3D12TestTexture* t : {&depth_, &second_, &normals_, &out_})
            *t = D3D12TestTexture{};
    }

    std::vector<float> ReadOutput() override {
        if (out_.samples > 1) return device_.ReadSamples(out_);
        return device_.Read(out_, 0);
    }
    std::vector<float> ReadStoredDepth() override { return device_.Read(depth_, 0); }

    const core::InternalTarget* FindTarget(core::TargetId id) override {
        const d3d12::TargetTexture* t = Target(id);
        return t != nullptr ? &t->desc : nullptr;
    }
    std::vector<float> ReadTarget(core::TargetId id, uint32_t layer) override {
        const d3d12::TargetTexture* t = Target(id);
        if (t == nullptr) return {};
        return device_.ReadResource(t->resource, t->format, t->desc.width, t->desc.height, layer,
                                    t->state);
    }
    bool ReadTiles(std::vector<uint32_t>* keys, uint32_t* tileCount) override {
        const d3d12::TargetSet* set = d3d12::LastTargetSet(context_);
        if (set == nullptr || set->tiles == nullptr) return false;
        *tileCount = set->tileCount;
        // Every call leaves the tile buffer in COMMON.
        *keys = device_.ReadBuffer(set->tiles, set->tileBytes, D3D12_RESOURCE_STATE_COMMON);
        return true;
    }

    std::vector<std::string> TakeMessages() override { return device_.TakeMessages(); }

private:
    static constexpr uint32_t kCallsInFlight = 8;

    // A single-sampled depth is uploaded by a copy (D32 or R32F); a multisampled one is an R32F
    // render target drawn sample by sample.
    D3D12TestTexture Upload(const DepthImage& di) {
        if (di.samples > 1) {
            D3D12TestTexture t =
                device_.MakeTexture(DXGI_FORMAT_R32_FLOAT, di.width, di.height, 1, di.samples,
                                    D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET);
            device_.UploadSamples(t, *di.texels);
            device_.Transition(t, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
            return t;
        }
        const bool d32 = di.format == DepthFormat::D32;
        D3D12TestTexture t =
            device_.MakeTexture(d32 ? DXGI_FORMAT_D32_FLOAT : DXGI_FORMAT_R32_FLOAT, di.width,
                                di.height, 1, 1, D3D12_RESOURCE_FLAG_NONE);
        device_.Upload(t, di.texels->data());
        // A depth buffer where an engine's depth pre-pass leaves it for reading.
        device_.Transition(t, d32 ? D3D12_RESOURCE_STATE_DEPTH_READ |
                                        D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE
                                  : D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
        return t;
    }
    const d3d12::TargetTexture* Target(core::TargetId id) const {
        const d3d12::TargetSet* set = d3d12::LastTargetSet(context_);
        return set != nullptr ? set->Find(id) : nullptr;
    }

    D3D12TestDevice device_;
    std::unique_ptr<D3D12LentHeaps> heaps_;
    d3d12::Context* context_ = nullptr;
    D3D12TestTexture depth_, second_, normals_, out_;
};

}  // namespace

std::unique_ptr<BackendUnderTest> MakeD3D12Backend() {
    return std::make_unique<D3D12Backend>();
}

}  // namespace hbao::testing
