// The D3D11 context's own behaviour, beside the conformance suite (which runs on it through
// D3D11BackendUnderTest.cpp), under wine: CreateContext checks its arguments; bad input is refused
// naming the field; every piece of device context state RenderAO touches is as the application
// left it afterwards, on the compute path and on the composite's; the output is right although
// the application left its depth buffer bound as the depth-stencil view; repeated frames and a
// resize sequence create no D3D11 object after the first frame at each size; Release leaves no
// object of its own alive.
#include <gtest/gtest.h>
#include <hbao/D3D11.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "D3D11TestDevice.h"
#include "ProceduralScene.h"
#include "TypedUavLoadsDevice.h"

namespace hbao::testing {
namespace {

#include "D3D12TestShaders.inc"

using scenes::Convention;

constexpr uint32_t kWidth = 48, kHeight = 32;

D3D11TestDevice& Device() {
    static D3D11TestDevice device;
    return device;
}

// A frame of the courtyard: its depth (a typeless depth buffer) and an RGBA32F output that both
// paths can write (a render target with unordered access, cleared to white).
struct Frame {
    D3D11TestTexture depth, output;
    d3d11::InputData input;
    d3d11::OutputData out;
};

Frame MakeFrame(D3D11TestDevice& d, uint32_t width = kWidth, uint32_t height = kHeight) {
    const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                       double(width) / height, 0.1, 100);
    const auto scene = scenes::Render(scenes::Courtyard(), camera, {width, height, 1, 0.0f, 1.0f});
    Frame f;
    f.depth = d.MakeDepth(width, height, scene.hardwareDepth.texels.data());
    f.output = d.MakeRenderTarget(DXGI_FORMAT_R32G32B32A32_FLOAT, width, height, 1, true);
    const float white[4] = {1, 1, 1, 1};
    d.Clear(f.output, white);
    f.input.depth.projection = scenes::ToProjection(camera);
    f.input.depthTexture = {f.depth.shaderResourceView.Get(), {width, height, 1}};
    f.out.target.renderTargetView = f.output.renderTargetView.Get();
    f.out.target.info = {width, height, 1};
    return f;
}

// The AO of an output cleared to white: its red channel.
std::vector<float> RedChannel(const std::vector<float>& rgba) {
    std::vector<float> red(rgba.size() / 4);
    for (size_t i = 0; i < red.size(); ++i)
        red[i] = rgba[4 * i];
    return red;
}

d3d11::Context* MakeContext(D3D11TestDevice& d, bool timestamps = false) {
    d3d11::ContextCreateInfo info;
    info.device = d.Device();
    info.enableTimestamps = timestamps;
    d3d11::Context* context = nullptr;
    const Result r = d3d11::CreateContext(info, &context);
    EXPECT_TRUE(r) << StatusName(r.status) << ": " << r.detail;
    return context;
}

TEST(D3D11Context, CreateContextChecksItsArguments) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    struct Bad {
        const char* name;
        std::function<void(d3d11::ContextCreateInfo&)> mutate;
        Status status;
        const char* field;
    };
    const Bad cases[] = {
        {"null device", [](auto& i) { i.device = nullptr; }, Status::NullArgument, "device"},
        {"no calls in flight", [](auto& i) { i.maxCallsInFlight = 0; }, Status::ParameterOutOfRange,
         "maxCallsInFlight"},
        {"blur passes out of range", [](auto& i) { i.blurPasses = static_cast<BlurPasses>(7); },
         Status::ParameterOutOfRange, "blurPasses"},
    };
    const unsigned long references = d.DeviceReferences();
    for (const Bad& c : cases) {
        d3d11::ContextCreateInfo info;
        info.device = d.Device();
        c.mutate(info);
        d3d11::Context* context = reinterpret_cast<d3d11::Context*>(1);
        const Result r = d3d11::CreateContext(info, &context);
        EXPECT_EQ(r.status, c.status) << c.name << ": " << StatusName(r.status) << ": " << r.detail;
        EXPECT_NE(std::string(r.detail).find(c.field), std::string::npos)
            << c.name << ": " << r.detail;
        EXPECT_EQ(context, nullptr) << c.name;
    }
    EXPECT_EQ(d.DeviceReferences(), references) << "a failed CreateContext kept an object";
}

TEST(D3D11Context, BadInputIsRefusedNamingTheField) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    d3d11::Context* context = MakeContext(d);
    ASSERT_NE(context, nullptr);
    Frame f = MakeFrame(d);
    const Parameters parameters;
    // The output's own texture as the depth input.
    D3D11TestTexture wrongSize = d.MakeRenderTarget(DXGI_FORMAT_R32_FLOAT, 8, 8, 1, false);
    // A texture of two mips, viewed at the second as a render target; and a texture array.
    D3D11_TEXTURE2D_DESC mips{kWidth * 2,
                              kHeight * 2,
                              2,
                              1,
                              DXGI_FORMAT_R32G32B32A32_FLOAT,
                              {1, 0},
                              D3D11_USAGE_DEFAULT,
                              D3D11_BIND_RENDER_TARGET,
                              0,
                              0};
    ComRef<ID3D11Texture2D> mipped;
    CheckHr(d.Device()->CreateTexture2D(&mips, nullptr, mipped.Out()), "CreateTexture2D (mips)");
    D3D11_RENDER_TARGET_VIEW_DESC mipView{};
    mipView.Format = DXGI_FORMAT_R32G32B32A32_FLOAT;
    mipView.ViewDimension = D3D11_RTV_DIMENSION_TEXTURE2D;
    mipView.Texture2D.MipSlice = 1;
    ComRef<ID3D11RenderTargetView> secondMip;
    CheckHr(d.Device()->CreateRenderTargetView(mipped.Get(), &mipView, secondMip.Out()),
            "CreateRenderTargetView (second mip)");
    const std::vector<uint32_t> words(size_t{kWidth} * kHeight, 7u);
    D3D11TestTexture integers = d.MakeTexture(DXGI_FORMAT_R32_UINT, kWidth, kHeight, words.data());
    D3D11_TEXTURE2D_DESC layers{kWidth,
                                kHeight,
                                1,
                                2,
                                DXGI_FORMAT_R32_FLOAT,
                                {1, 0},
                                D3D11_USAGE_DEFAULT,
                                D3D11_BIND_SHADER_RESOURCE,
                                0,
                                0};
    ComRef<ID3D11Texture2D> array;
    CheckHr(d.Device()->CreateTexture2D(&layers, nullptr, array.Out()), "CreateTexture2D (array)");
    ComRef<ID3D11ShaderResourceView> arrayView;
    CheckHr(d.Device()->CreateShaderResourceView(array.Get(), nullptr, arrayView.Out()),
            "CreateShaderResourceView (array)");
    struct Bad {
        const char* name;
        std::function<void(d3d11::InputData&, d3d11::OutputData&)> mutate;
        Status status;
        const char* field;
    };
    const Bad cases[] = {
        {"no depth", [](auto& i, auto&) { i.depthTexture.shaderResourceView = nullptr; },
         Status::NullArgument, "input.depthTexture.shaderResourceView"},
        {"no output", [](auto&, auto& o) { o.target.renderTargetView = nullptr; },
         Status::NullArgument, "output.target.renderTargetView"},
        {"depth smaller than its info",
         [&](auto& i, auto&) {
             i.depthTexture.shaderResourceView = wrongSize.shaderResourceView.Get();
         },
         Status::InvalidDepthTextureResolution, "input.depthTexture.shaderResourceView"},
        {"depth sample count", [](auto& i, auto&) { i.depthTexture.info.sampleCount = 4; },
         Status::UnsupportedTextureFormat, "input.depthTexture.shaderResourceView"},
        {"output is an input",
         [&](auto& i, auto&) {
             i.depthTexture.shaderResourceView = f.output.shaderResourceView.Get();
         },
         Status::OutputAliasesInput, "input.depthTexture.shaderResourceView"},
        {"normals enabled without a view", [](auto& i, auto&) { i.normals.enable = true; },
         Status::NullArgument, "input.normalTexture.shaderResourceView"},
        {"output view of the second mip",
         [&](auto&, auto& o) { o.target.renderTargetView = secondMip.Get(); },
         Status::UnsupportedTextureFormat, "output.target.renderTargetView"},
        {"depth viewed as integers",
         [&](auto& i, auto&) {
             i.depthTexture.shaderResourceView = integers.shaderResourceView.Get();
         },
         Status::UnsupportedTextureFormat, "input.depthTexture.shaderResourceView"},
        {"depth view of an array",
         [&](auto& i, auto&) { i.depthTexture.shaderResourceView = arrayView.Get(); },
         Status::UnsupportedTextureFormat, "input.depthTexture.shaderResourceView"},
    };
    for (const Bad& c : cases) {
        d3d11::InputData input = f.input;
        d3d11::OutputData output = f.out;
        c.mutate(input, output);
        const Result r = context->RenderAO(d.Context(), input, parameters, output);
        EXPECT_EQ(r.status, c.status) << c.name << ": " << StatusName(r.status) << ": " << r.detail;
        EXPECT_NE(std::string(r.detail).find(c.field), std::string::npos)
            << c.name << ": " << r.detail;
    }
    EXPECT_EQ(context->GetStatistics().renderCalls, 0u) << "a refused call counted as run";
    context->Release();
}

// Everything StateGuard saves, as the device context reports it.
struct Snapshot {
    std::vector<void*> objects;
    std::vector<float> numbers;
    static Snapshot Of(ID3D11DeviceContext* c) {
        Snapshot s;
        auto keep = [&s](IUnknown* object) {
            s.objects.push_back(object);
            if (object != nullptr) object->Release();
        };
        ID3D11ComputeShader* cs = nullptr;
        c->CSGetShader(&cs, nullptr, nullptr);
        keep(cs);
        ID3D11PixelShader* ps = nullptr;
        c->PSGetShader(&ps, nullptr, nullptr);
        keep(ps);
        ID3D11VertexShader* vs = nullptr;
        c->VSGetShader(&vs, nullptr, nullptr);
        keep(vs);
        ID3D11GeometryShader* gs = nullptr;
        c->GSGetShader(&gs, nullptr, nullptr);
        keep(gs);
        ID3D11Buffer* buffers[2] = {};
        c->CSGetConstantBuffers(0, 1, &buffers[0]);
        c->PSGetConstantBuffers(0, 1, &buffers[1]);
        keep(buffers[0]);
        keep(buffers[1]);
        ID3D11ShaderResourceView* views[32] = {};
        c->CSGetShaderResources(0, 16, views);
        c->PSGetShaderResources(0, 16, views + 16);
        for (ID3D11ShaderResourceView* v : views)
            keep(v);
        ID3D11SamplerState* samplers[32] = {};
        c->CSGetSamplers(0, 16, samplers);
        c->PSGetSamplers(0, 16, samplers + 16);
        for (ID3D11SamplerState* v : samplers)
            keep(v);
        ID3D11UnorderedAccessView* uavs[8] = {};
        c->CSGetUnorderedAccessViews(0, 8, uavs);
        for (ID3D11UnorderedAccessView* v : uavs)
            keep(v);
        ID3D11RenderTargetView* rtvs[8] = {};
        ID3D11DepthStencilView* dsv = nullptr;
        ID3D11UnorderedAccessView* pixelUavs[8] = {};
        c->OMGetRenderTargetsAndUnorderedAccessViews(8, rtvs, &dsv, 0, 8, pixelUavs);
        for (ID3D11RenderTargetView* v : rtvs)
            keep(v);
        keep(dsv);
        for (ID3D11UnorderedAccessView* v : pixelUavs)
            keep(v);
        ID3D11BlendState* blend = nullptr;
        float factor[4] = {};
        UINT mask = 0;
        c->OMGetBlendState(&blend, factor, &mask);
        keep(blend);
        ID3D11DepthStencilState* depth = nullptr;
        UINT ref = 0;
        c->OMGetDepthStencilState(&depth, &ref);
        keep(depth);
        ID3D11RasterizerState* raster = nullptr;
        c->RSGetState(&raster);
        keep(raster);
        ID3D11InputLayout* layout = nullptr;
        c->IAGetInputLayout(&layout);
        keep(layout);
        D3D11_PRIMITIVE_TOPOLOGY topology{};
        c->IAGetPrimitiveTopology(&topology);
        D3D11_VIEWPORT viewports[4] = {};
        UINT viewportCount = 4;
        c->RSGetViewports(&viewportCount, viewports);
        D3D11_RECT scissors[4] = {};
        UINT scissorCount = 4;
        c->RSGetScissorRects(&scissorCount, scissors);
        s.numbers = {factor[0],          factor[1],  factor[2],       factor[3],
                     float(mask),        float(ref), float(topology), float(viewportCount),
                     float(scissorCount)};
        for (UINT i = 0; i < viewportCount; ++i)
            s.numbers.insert(s.numbers.end(),
                             {viewports[i].TopLeftX, viewports[i].TopLeftY, viewports[i].Width,
                              viewports[i].Height, viewports[i].MinDepth, viewports[i].MaxDepth});
        for (UINT i = 0; i < scissorCount; ++i)
            s.numbers.insert(s.numbers.end(),
                             {float(scissors[i].left), float(scissors[i].top),
                              float(scissors[i].right), float(scissors[i].bottom)});
        return s;
    }
};

TEST(D3D11Context, RestoresEveryPieceOfStateItTouches) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    ID3D11Device* device = d.Device();
    ID3D11DeviceContext* c = d.Context();
    d3d11::Context* context = MakeContext(d);
    ASSERT_NE(context, nullptr);
    Frame f = MakeFrame(d);

    // Distinctive state of every kind the call touches, as an engine mid-frame would leave it:
    // its own shaders, buffers, views and states in every slot the library uses, two viewports and
    // scissor rectangles, a blend factor and sample mask, a stencil reference, a point topology,
    // and its depth buffer (the AO's input) still bound as the depth-stencil view.
    ComRef<ID3D11ComputeShader> cs;
    CheckHr(
        device->CreateComputeShader(kTestReadSamples, sizeof(kTestReadSamples), nullptr, cs.Out()),
        "CreateComputeShader");
    ComRef<ID3D11PixelShader> ps;
    CheckHr(
        device->CreatePixelShader(kTestWriteSample, sizeof(kTestWriteSample), nullptr, ps.Out()),
        "CreatePixelShader");
    ComRef<ID3D11VertexShader> vs;
    CheckHr(device->CreateVertexShader(kTestFullScreen, sizeof(kTestFullScreen), nullptr, vs.Out()),
            "CreateVertexShader");
    D3D11_BUFFER_DESC bd{256, D3D11_USAGE_DEFAULT, D3D11_BIND_CONSTANT_BUFFER, 0, 0, 0};
    ComRef<ID3D11Buffer> cb;
    CheckHr(device->CreateBuffer(&bd, nullptr, cb.Out()), "CreateBuffer");
    D3D11_BUFFER_DESC ud{256,
                         D3D11_USAGE_DEFAULT,
                         D3D11_BIND_UNORDERED_ACCESS,
                         0,
                         D3D11_RESOURCE_MISC_BUFFER_ALLOW_RAW_VIEWS,
                         0};
    ComRef<ID3D11Buffer> ub;
    CheckHr(device->CreateBuffer(&ud, nullptr, ub.Out()), "CreateBuffer");
    D3D11_UNORDERED_ACCESS_VIEW_DESC uv{};
    uv.Format = DXGI_FORMAT_R32_TYPELESS;
    uv.ViewDimension = D3D11_UAV_DIMENSION_BUFFER;
    uv.Buffer.NumElements = 64;
    uv.Buffer.Flags = D3D11_BUFFER_UAV_FLAG_RAW;
    ComRef<ID3D11UnorderedAccessView> uavs[8], pixelUav[2];
    for (auto& u : uavs)
        CheckHr(device->CreateUnorderedAccessView(ub.Get(), &uv, u.Out()), "CreateUAV");
    ComRef<ID3D11Buffer> pixelBuffer[2];
    for (int i = 0; i < 2; ++i) {
        CheckHr(device->CreateBuffer(&ud, nullptr, pixelBuffer[i].Out()), "CreateBuffer");
        CheckHr(device->CreateUnorderedAccessView(pixelBuffer[i].Get(), &uv, pixelUav[i].Out()),
                "CreateUAV");
    }
    // A render target, and another texture for the shader resource slots (one texture bound both
    // ways would be unbound from the one by the other).
    D3D11TestTexture other = d.MakeRenderTarget(DXGI_FORMAT_R8G8B8A8_UNORM, 16, 16, 1, false);
    const std::vector<float> texels(16 * 16, 0.5f);
    D3D11TestTexture read = d.MakeTexture(DXGI_FORMAT_R32_FLOAT, 16, 16, texels.data());
    D3D11_SAMPLER_DESC sd{};
    sd.Filter = D3D11_FILTER_MIN_MAG_MIP_LINEAR;
    sd.AddressU = sd.AddressV = sd.AddressW = D3D11_TEXTURE_ADDRESS_MIRROR;
    sd.MaxLOD = 3.0f;
    ComRef<ID3D11SamplerState> sampler;
    CheckHr(device->CreateSamplerState(&sd, sampler.Out()), "CreateSamplerState");
    D3D11_BLEND_DESC blendDesc{};
    blendDesc.RenderTarget[0].RenderTargetWriteMask = D3D11_COLOR_WRITE_ENABLE_GREEN;
    ComRef<ID3D11BlendState> blend;
    CheckHr(device->CreateBlendState(&blendDesc, blend.Out()), "CreateBlendState");
    D3D11_DEPTH_STENCIL_DESC dd{};
    dd.DepthEnable = TRUE;
    dd.DepthWriteMask = D3D11_DEPTH_WRITE_MASK_ALL;
    dd.DepthFunc = D3D11_COMPARISON_GREATER;
    ComRef<ID3D11DepthStencilState> depthState;
    CheckHr(device->CreateDepthStencilState(&dd, depthState.Out()), "CreateDepthStencilState");
    D3D11_RASTERIZER_DESC rd{};
    rd.FillMode = D3D11_FILL_WIREFRAME;
    rd.CullMode = D3D11_CULL_FRONT;
    rd.ScissorEnable = TRUE;
    ComRef<ID3D11RasterizerState> raster;
    CheckHr(device->CreateRasterizerState(&rd, raster.Out()), "CreateRasterizerState");
    D3D11_DEPTH_STENCIL_VIEW_DESC dv{};
    dv.Format = DXGI_FORMAT_D32_FLOAT;
    dv.ViewDimension = D3D11_DSV_DIMENSION_TEXTURE2D;
    ComRef<ID3D11DepthStencilView> dsv;
    CheckHr(device->CreateDepthStencilView(f.depth.texture.Get(), &dv, dsv.Out()),
            "CreateDepthStencilView");

    const auto setState = [&]() {
        c->CSSetShader(cs.Get(), nullptr, 0);
        c->PSSetShader(ps.Get(), nullptr, 0);
        c->VSSetShader(vs.Get(), nullptr, 0);
        ID3D11Buffer* buffers[] = {cb.Get()};
        c->CSSetConstantBuffers(0, 1, buffers);
        c->PSSetConstantBuffers(0, 1, buffers);
        ID3D11ShaderResourceView* views[16];
        ID3D11SamplerState* samplers[16];
        for (int i = 0; i < 16; ++i) {
            views[i] = read.shaderResourceView.Get();
            samplers[i] = sampler.Get();
        }
        c->CSSetShaderResources(0, 16, views);
        c->PSSetShaderResources(0, 16, views);
        c->CSSetSamplers(0, 16, samplers);
        c->PSSetSamplers(0, 16, samplers);
        ID3D11UnorderedAccessView* bound[8];
        for (int i = 0; i < 8; ++i)
            bound[i] = uavs[i].Get();
        c->CSSetUnorderedAccessViews(0, 8, bound, nullptr);
        // The render target in slot 0, pixel shader UAVs in slots 2 and 3 (the library's draw
        // binds slot 0 only).
        ID3D11RenderTargetView* rtv = other.renderTargetView.Get();
        ID3D11UnorderedAccessView* pixelUavs[2] = {pixelUav[0].Get(), pixelUav[1].Get()};
        const UINT counts[2] = {~0u, ~0u};
        c->OMSetRenderTargetsAndUnorderedAccessViews(1, &rtv, dsv.Get(), 2, 2, pixelUavs, counts);
        const float factor[4] = {0.1f, 0.2f, 0.3f, 0.4f};
        c->OMSetBlendState(blend.Get(), factor, 0x0000f00fu);
        c->OMSetDepthStencilState(depthState.Get(), 7);
        c->RSSetState(raster.Get());
        const D3D11_VIEWPORT viewports[2] = {{1, 2, 10, 11, 0.25f, 0.75f}, {3, 4, 5, 6, 0, 1}};
        c->RSSetViewports(2, viewports);
        const D3D11_RECT scissors[2] = {{1, 2, 3, 4}, {5, 6, 7, 8}};
        c->RSSetScissorRects(2, scissors);
        c->IASetPrimitiveTopology(D3D11_PRIMITIVE_TOPOLOGY_POINTLIST);
    };

    // A radius that occludes much of this small view, so that a wrong depth shows.
    Parameters parameters;
    parameters.radius = 4.0f;
    // The compute path (an RGBA32F output with unordered access), then the composite's (a custom
    // blend), each against a reference call made with no state of the application's bound.
    for (const bool composite : {false, true}) {
        SCOPED_TRACE(composite ? "the composite writes the output" : "compute writes the output");
        d3d11::OutputData out = f.out;
        if (composite) {
            out.desc.blendMode = BlendMode::Custom;
            out.desc.customBlend.blendEnable = false;
            out.desc.customBlend.writeMask = 0xF;
        }
        const float white[4] = {1, 1, 1, 1};
        c->ClearState();
        d.Clear(f.output, white);
        Result r = context->RenderAO(c, f.input, parameters, out);
        ASSERT_TRUE(r) << r.detail;
        const std::vector<float> alone = RedChannel(d.Read(f.output.texture.Get(), 0));

        d.Clear(f.output, white);
        setState();
        const Snapshot before = Snapshot::Of(c);
        r = context->RenderAO(c, f.input, parameters, out);
        ASSERT_TRUE(r) << r.detail;
        const Snapshot after = Snapshot::Of(c);
        ASSERT_EQ(before.objects.size(), after.objects.size());
        for (size_t i = 0; i < before.objects.size(); ++i)
            EXPECT_EQ(before.objects[i], after.objects[i]) << "binding " << i << " changed";
        EXPECT_EQ(before.numbers, after.numbers) << "a value of the fixed-function state changed";
        c->ClearState();
        const std::vector<float> withState = RedChannel(d.Read(f.output.texture.Get(), 0));
        // Not the same as the output that call wrote only if something the application had
        // bound (its depth-stencil view over the input, above all) reached the passes.
        EXPECT_EQ(withState, alone);
        double mean = 0;
        for (float v : alone)
            mean += v;
        mean /= double(alone.size());
        EXPECT_GT(mean, 0.2) << "the AO is black: the depth was not read";
        EXPECT_LT(mean, 0.95) << "the AO is white: nothing was occluded";
    }
    context->Release();
}

TEST(D3D11Context, RepeatedFramesAndAResizeSequenceCreateNothingAfterTheFirstFrameAtEachSize) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    d3d11::Context* context = MakeContext(d, true);
    ASSERT_NE(context, nullptr);
    Frame small = MakeFrame(d, kWidth, kHeight);
    Frame large = MakeFrame(d, 2 * kWidth, 2 * kHeight);
    ID3D11DeviceContext* c = d.Context();
    const auto run = [&](Frame& f) {
        const Result r = context->RenderAO(c, f.input, Parameters{}, f.out);
        EXPECT_TRUE(r) << r.detail;
    };
    run(small);
    run(large);
    run(small);
    run(large);
    const unsigned long references = d.DeviceReferences();
    const ContextStatistics first = context->GetStatistics();
    for (int i = 0; i < 20; ++i)
        run(i % 3 == 0 ? large : small);
    EXPECT_EQ(d.DeviceReferences(), references) << "a call after the first at its size made a "
                                                   "D3D11 object, or left one alive";
    const ContextStatistics later = context->GetStatistics();
    EXPECT_EQ(later.imagesCreated, first.imagesCreated);
    EXPECT_EQ(later.pipelinesCreated, first.pipelinesCreated);
    EXPECT_EQ(later.memoryAllocations, first.memoryAllocations);
    EXPECT_EQ(later.renderCalls, first.renderCalls + 20);
    // The timestamps and the coverage come back, read without waiting, once the GPU is done.
    (void)d.Read(small.output.texture.Get(), 0);
    PassTimings timings;
    for (int i = 0; i < 1000 && timings.count == 0; ++i) {
        ASSERT_TRUE(context->GetTimings(&timings));
        Sleep(1);
    }
    EXPECT_GT(timings.count, 0u) << "no timings came back";
    CoverageReport coverage;
    for (int i = 0; i < 1000 && !coverage.valid; ++i) {
        ASSERT_TRUE(context->GetCoverage(&coverage));
        Sleep(1);
    }
    ASSERT_TRUE(coverage.valid) << "no coverage came back";
    EXPECT_GT(coverage.coveredPixels, 0u);
    EXPECT_LE(coverage.coveredPixels, coverage.pixels);
    context->Release();
}

// Run on a deferred context and executed on the immediate one, a call gives what it gives run on
// the immediate context directly, on both output paths; the deferred context's state is as it
// was; such a call reports no timings and no coverage (which would read as valid before its list
// ran).
TEST(D3D11Context, RunsOnADeferredContext) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    d3d11::Context* context = MakeContext(d, /*timestamps=*/true);
    ASSERT_NE(context, nullptr);
    Frame f = MakeFrame(d);
    Parameters parameters;
    parameters.radius = 4.0f;
    ComRef<ID3D11DeviceContext> deferred;
    CheckHr(d.Device()->CreateDeferredContext(0, deferred.Out()), "CreateDeferredContext");
    for (const bool composite : {false, true}) {
        SCOPED_TRACE(composite ? "the composite writes the output" : "compute writes the output");
        d3d11::OutputData out = f.out;
        if (composite) out.desc.blendMode = BlendMode::Custom;
        const float white[4] = {1, 1, 1, 1};
        d.Clear(f.output, white);
        Result r = context->RenderAO(d.Context(), f.input, parameters, out);
        ASSERT_TRUE(r) << r.detail;
        const std::vector<float> immediate = d.Read(f.output.texture.Get(), 0);

        d.Clear(f.output, white);
        deferred->IASetPrimitiveTopology(D3D11_PRIMITIVE_TOPOLOGY_LINESTRIP);
        r = context->RenderAO(deferred.Get(), f.input, parameters, out);
        ASSERT_TRUE(r) << r.detail;
        D3D11_PRIMITIVE_TOPOLOGY topology{};
        deferred->IAGetPrimitiveTopology(&topology);
        EXPECT_EQ(topology, D3D11_PRIMITIVE_TOPOLOGY_LINESTRIP);
        ComRef<ID3D11CommandList> list;
        CheckHr(deferred->FinishCommandList(FALSE, list.Out()), "FinishCommandList");
        d.Context()->ExecuteCommandList(list.Get(), TRUE);
        EXPECT_EQ(d.Read(f.output.texture.Get(), 0), immediate);
        // Neither timed nor counted: the context cannot tell when the list ran.
        const uint64_t call = context->GetStatistics().renderCalls - 1;
        PassTimings timings;
        ASSERT_TRUE(context->GetCallTimings(call, &timings));
        EXPECT_FALSE(timings.valid);
        CoverageReport coverage;
        ASSERT_TRUE(context->GetCallCoverage(call, &coverage));
        EXPECT_FALSE(coverage.valid);
    }
    context->Release();
}

// An sRGB render target view gets the AO encoded as sRGB, as the application's draws into it
// would; a UNORM view of the same texture gets it as it is. (The compute passes, which write
// through a UNORM UAV, take only the UNORM view; both wine drivers load no RGBA8 from typed UAVs,
// so there both views go through the composite.)
TEST(D3D11Context, AnSrgbOutputViewGetsTheAOEncoded) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    d3d11::Context* context = MakeContext(d);
    ASSERT_NE(context, nullptr);
    Frame f = MakeFrame(d);
    D3D11_TEXTURE2D_DESC desc{kWidth,
                              kHeight,
                              1,
                              1,
                              DXGI_FORMAT_R8G8B8A8_TYPELESS,
                              {1, 0},
                              D3D11_USAGE_DEFAULT,
                              D3D11_BIND_RENDER_TARGET | D3D11_BIND_UNORDERED_ACCESS,
                              0,
                              0};
    ComRef<ID3D11Texture2D> texture;
    CheckHr(d.Device()->CreateTexture2D(&desc, nullptr, texture.Out()), "CreateTexture2D");
    Parameters parameters;
    parameters.radius = 4.0f;
    std::vector<float> red[2];
    for (int srgb = 0; srgb < 2; ++srgb) {
        D3D11_RENDER_TARGET_VIEW_DESC view{};
        view.Format = srgb ? DXGI_FORMAT_R8G8B8A8_UNORM_SRGB : DXGI_FORMAT_R8G8B8A8_UNORM;
        view.ViewDimension = D3D11_RTV_DIMENSION_TEXTURE2D;
        ComRef<ID3D11RenderTargetView> rtv;
        CheckHr(d.Device()->CreateRenderTargetView(texture.Get(), &view, rtv.Out()), "RTV");
        const float black[4] = {0, 0, 0, 1};
        d.Context()->ClearRenderTargetView(rtv.Get(), black);
        d3d11::OutputData out = f.out;
        out.target.renderTargetView = rtv.Get();
        const Result r = context->RenderAO(d.Context(), f.input, parameters, out);
        ASSERT_TRUE(r) << r.detail;
        red[srgb] = RedChannel(d.Read(texture.Get(), 0));
    }
    const auto encode = [](double c) {
        return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    };
    size_t grey = 0;
    for (size_t i = 0; i < red[0].size(); ++i) {
        EXPECT_NEAR(red[1][i], encode(red[0][i]), 1.5 / 255.0) << "texel " << i;
        grey += red[0][i] > 0.1f && red[0][i] < 0.9f;
    }
    EXPECT_GT(grey, 10u) << "too few texels between black and white to tell the encodings apart";
    context->Release();
}

// The pass names of a call's timings, waiting (a few seconds at most) until they are back.
std::vector<std::string> PassNames(d3d11::Context* context) {
    PassTimings timings;
    for (int i = 0; i < 5000 && !timings.valid; ++i) {
        if (!context->GetTimings(&timings)) break;
        if (!timings.valid) Sleep(1);
    }
    std::vector<std::string> names;
    for (uint32_t i = 0; i < timings.count; ++i)
        names.push_back(timings.passes[i].pass);
    return names;
}

// On a device that loads the output formats from typed UAVs, the compute passes write the output
// through the context's UAV of it (no composite pass in the plan), and what they write is what
// the composite draws on the same device without those loads (within 1/255): the AO in RGB, the
// alpha kept. A
// second output texture gets a UAV of its own; repeated calls make no object. Run on wined3d
// only (WindowsD3D11.ContextTestsUnderWine), through TypedUavLoadsDevice, which says why.
TEST(D3D11Context, ComputeWrittenOutputEqualsTheCompositesWhereTypedLoadsAreReported) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    ASSERT_FALSE(d.TypedUavLoads(DXGI_FORMAT_R32G32B32A32_FLOAT))
        << "the runtime now reports typed UAV loads itself: this test's forwarding device is not "
           "needed any more";
    auto* loads = new TypedUavLoadsDevice(d.Device());
    d3d11::ContextCreateInfo info;
    info.device = loads;
    info.enableTimestamps = true;
    d3d11::Context* compute = nullptr;
    Result r = d3d11::CreateContext(info, &compute);
    loads->Release();  // the context holds its own reference
    ASSERT_TRUE(r) << r.detail;
    d3d11::Context* composite = MakeContext(d, true);
    ASSERT_NE(composite, nullptr);
    Frame f = MakeFrame(d);
    Parameters parameters;
    parameters.radius = 4.0f;
    const float clear[4] = {1, 1, 1, 0.25f};
    d.Clear(f.output, clear);
    ASSERT_TRUE(r = composite->RenderAO(d.Context(), f.input, parameters, f.out)) << r.detail;
    const std::vector<float> drawn = d.Read(f.output.texture.Get(), 0);
    const std::vector<std::string> drawnPasses = PassNames(composite);
    EXPECT_NE(std::find(drawnPasses.begin(), drawnPasses.end(), "Composite"), drawnPasses.end());

    D3D11TestTexture second =
        d.MakeRenderTarget(DXGI_FORMAT_R32G32B32A32_FLOAT, kWidth, kHeight, 1, true);
    for (D3D11TestTexture* target : {&f.output, &second, &f.output}) {
        d.Clear(*target, clear);
        d3d11::OutputData out = f.out;
        out.target.renderTargetView = target->renderTargetView.Get();
        ASSERT_TRUE(r = compute->RenderAO(d.Context(), f.input, parameters, out)) << r.detail;
        const std::vector<std::string> passes = PassNames(compute);
        ASSERT_FALSE(passes.empty());
        EXPECT_EQ(std::find(passes.begin(), passes.end(), "Composite"), passes.end())
            << "the composite ran where the compute passes could write the output";
        const std::vector<float> written = d.Read(target->texture.Get(), 0);
        ASSERT_EQ(written.size(), drawn.size());
        double worst = 0.0;
        for (size_t i = 0; i < written.size(); ++i)
            worst = std::max(worst, double(std::abs(written[i] - drawn[i])));
        // Not bit-equal: the composite draws the blurred AO from the FinalAO target (R16F)
        // before the power exponent, where the compute pass writes its FP32 value; the output
        // tolerance of the conformance suite (1/255) covers that rounding (measured: 0.25/255).
        EXPECT_LE(worst, 1.0 / 255.0) << "the compute-written output differs from the composite's";
    }
    // Both textures have their views now: more calls create nothing.
    const unsigned long references = d.DeviceReferences();
    for (int i = 0; i < 4; ++i) {
        d3d11::OutputData out = f.out;
        out.target.renderTargetView = (i % 2 == 0 ? second : f.output).renderTargetView.Get();
        ASSERT_TRUE(r = compute->RenderAO(d.Context(), f.input, parameters, out)) << r.detail;
    }
    EXPECT_EQ(d.DeviceReferences(), references);
    compute->Release();
    composite->Release();
}

TEST(D3D11Context, ReleaseLeavesNoObjectOfItsOwnAlive) {
    D3D11TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    Frame f = MakeFrame(d);
    const unsigned long references = d.DeviceReferences();
    d3d11::Context* context = MakeContext(d, true);
    ASSERT_NE(context, nullptr);
    Result r = context->RenderAO(d.Context(), f.input, Parameters{}, f.out);
    ASSERT_TRUE(r) << r.detail;
    d3d11::OutputData composite = f.out;
    composite.desc.blendMode = BlendMode::Custom;  // through the composite
    r = context->RenderAO(d.Context(), f.input, Parameters{}, composite);
    ASSERT_TRUE(r) << r.detail;
    EXPECT_GT(d.DeviceReferences(), references);
    context->Release();
    d.Context()->Flush();
    EXPECT_EQ(d.DeviceReferences(), references) << "Release left objects of the context alive";
}

}  // namespace
}  // namespace hbao::testing
