// The D3D11 backend under test, on the test device's D3D11 under wine (wined3d or DXVK). The
// inputs come as an engine's would (a typeless depth buffer viewed as R32_FLOAT, the rest shader
// resources), the output as the render target it was cleared as.
#include <hbao/D3D11.h>

#include "../Conformance/BackendUnderTest.h"
#include "D3D11TestDevice.h"
#include "RHI/D3D11/D3D11Context.h"
#include "TypedUavLoadsDevice.h"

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

// typedLoads: the context is made on TypedUavLoadsDevice, so the compute passes write every
// single-sampled output (the backend "D3D11TypedLoads", on wined3d).
class D3D11Backend final : public BackendUnderTest {
public:
    explicit D3D11Backend(bool typedLoads) : typedLoads_(typedLoads) {}
    ~D3D11Backend() override {
        ReleaseFrame();
        ReleaseContext();
    }
    std::string Name() const override { return typedLoads_ ? "D3D11TypedLoads" : "D3D11"; }
    std::string Describe() const override { return device_.Describe(); }
    std::string DeviceError() const override { return device_.error(); }
    bool ComputeWritesOutput(OutputFormat f) const override {
        return typedLoads_ || device_.TypedUavLoads(ToDxgi(f));
    }

    Result CreateContext(const ContextOptions& options) override {
        ReleaseContext();
        d3d11::ContextCreateInfo info;
        info.device = device_.Device();
        TypedUavLoadsDevice* loads = nullptr;
        if (typedLoads_) info.device = loads = new TypedUavLoadsDevice(device_.Device());
        info.enableTimestamps = options.timestamps;
        info.blurPasses = options.blurPasses;
        const Result r = d3d11::CreateContext(info, &context_);
        if (loads != nullptr) loads->Release();  // the context holds its own reference
        return r;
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
    // A read-back's Map waits for everything before it; an event query waits for the rest.
    void WaitIdle() override {
        D3D11_QUERY_DESC desc{D3D11_QUERY_EVENT, 0};
        ComRef<ID3D11Query> event;
        CheckHr(device_.Device()->CreateQuery(&desc, event.Out()), "CreateQuery (event)");
        device_.Context()->End(event.Get());
        BOOL done = FALSE;
        while (device_.Context()->GetData(event.Get(), &done, sizeof(done), 0) != S_OK || !done) {
        }
    }

    Result Render(const TestFrame& frame, const Parameters& parameters) override {
        ReleaseFrame();
        const DepthImage& di = frame.depthImage;
        const uint32_t w = di.width, h = di.height;
        d3d11::InputData input;
        input.depth = frame.depth;
        depth_ = Upload(di);
        input.depthTexture = {depth_.shaderResourceView.Get(), {w, h, di.samples}};
        if (frame.secondDepthImage.texels != nullptr) {
            second_ = Upload(frame.secondDepthImage);
            input.secondDepthTexture = {second_.shaderResourceView.Get(),
                                        {w, h, frame.secondDepthImage.samples}};
        }
        if (frame.normalTexels != nullptr) {
            normals_ = device_.MakeTexture(DXGI_FORMAT_R32G32B32A32_FLOAT, w, h,
                                           frame.normalTexels->data());
            input.normals = frame.normals;
            input.normalTexture = {normals_.shaderResourceView.Get(), {w, h, 1}};
        }
        // Single-sampled outputs allow both paths (compute stores, the composite's draw).
        const uint32_t samples = frame.outputSamples;
        out_ = device_.MakeRenderTarget(ToDxgi(frame.outputFormat), w, h, samples, samples == 1);
        const reference::Float4& k = frame.outputClear;
        const float clear[4] = {k.r, k.g, k.b, k.a};
        device_.Clear(out_, clear);
        d3d11::OutputData output;
        output.desc = frame.output;
        output.target.renderTargetView = out_.renderTargetView.Get();
        output.target.info = {w, h, samples};
        return context_->RenderAO(device_.Context(), input, parameters, output);
    }

    void ReleaseFrame() override {
        for (D3D11TestTexture* t : {&depth_, &second_, &normals_, &out_})
            *t = D3D11TestTexture{};
    }

    std::vector<float> ReadOutput() override {
        if (out_.samples > 1) return device_.ReadSamples(out_);
        return device_.Read(out_.texture.Get(), 0);
    }
    std::vector<float> ReadStoredDepth() override {
        if (depth_.samples > 1) {
            std::vector<float> rgba = device_.ReadSamples(depth_), r(rgba.size() / 4);
            for (size_t i = 0; i < r.size(); ++i)
                r[i] = rgba[4 * i];
            return r;
        }
        return device_.Read(depth_.texture.Get(), 0);
    }

    const core::InternalTarget* FindTarget(core::TargetId id) override {
        const d3d11::TargetTexture* t = Target(id);
        return t != nullptr ? &t->desc : nullptr;
    }
    std::vector<float> ReadTarget(core::TargetId id, uint32_t layer) override {
        const d3d11::TargetTexture* t = Target(id);
        if (t == nullptr) return {};
        return device_.Read(t->texture, layer);
    }
    bool ReadTiles(std::vector<uint32_t>* keys, uint32_t* tileCount) override {
        const d3d11::TargetSet* set = d3d11::LastTargetSet(context_);
        if (set == nullptr || set->tiles == nullptr) return false;
        *tileCount = set->tileCount;
        *keys = device_.ReadBuffer(set->tiles);
        return true;
    }

    std::vector<std::string> TakeMessages() override { return {}; }

private:
    // A single-sampled depth is a typeless depth buffer filled by a copy; a multisampled one is an
    // R32F render target drawn sample by sample (D32 or R32F alike: D3D11 copies no multisampled
    // depth).
    D3D11TestTexture Upload(const DepthImage& di) {
        if (di.samples > 1) {
            D3D11TestTexture t = device_.MakeRenderTarget(DXGI_FORMAT_R32_FLOAT, di.width,
                                                          di.height, di.samples, false);
            device_.UploadSamples(t, *di.texels);
            return t;
        }
        if (di.format == DepthFormat::D32)
            return device_.MakeDepth(di.width, di.height, di.texels->data());
        return device_.MakeTexture(DXGI_FORMAT_R32_FLOAT, di.width, di.height, di.texels->data());
    }
    const d3d11::TargetTexture* Target(core::TargetId id) const {
        const d3d11::TargetSet* set = d3d11::LastTargetSet(context_);
        return set != nullptr ? set->Find(id) : nullptr;
    }

    bool typedLoads_;
    D3D11TestDevice device_;
    d3d11::Context* context_ = nullptr;
    D3D11TestTexture depth_, second_, normals_, out_;
};

}  // namespace

std::unique_ptr<BackendUnderTest> MakeD3D11Backend(bool typedLoads) {
    return std::make_unique<D3D11Backend>(typedLoads);
}

}  // namespace hbao::testing
