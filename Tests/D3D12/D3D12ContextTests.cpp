// The D3D12 context's own behaviour, beside the conformance suite (which runs on it through
// D3D12BackendUnderTest.cpp), on native D3D12 from libvkd3d-utils over lavapipe with the Khronos
// validation layer under vkd3d: CreateContext checks its arguments; bad input is refused, naming
// the field, before anything is recorded; the application's views and states are honoured;
// calls in flight do not overwrite each other; a repeated frame creates no D3D12 object and
// makes no C++ allocation; timestamps are ready only once the GPU resolved them; Release leaves
// nothing alive.
#include <gtest/gtest.h>
#include <hbao/D3D12.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "../Vulkan/AllocationCounter.h"
#include "D3D12TestDevice.h"
#include "ProceduralScene.h"

namespace hbao::testing {
namespace {

using scenes::Convention;

constexpr uint32_t kWidth = 48, kHeight = 32, kCalls = 4;

// A frame of the courtyard: its depth (R32F, a shader resource) and an RGBA32F output that both
// paths can write (a render target, cleared, with unordered access).
struct Frame {
    D3D12TestTexture depth, output;
    d3d12::InputData input;
    d3d12::OutputData out;
};

Frame MakeFrame(D3D12TestDevice& d, uint32_t width = kWidth, uint32_t height = kHeight) {
    const auto camera = scenes::LookAt(Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                       double(width) / height, 0.1, 100);
    const auto scene = scenes::Render(scenes::Courtyard(), camera, {width, height, 1, 0.0f, 1.0f});
    Frame f;
    f.depth = d.MakeTexture(DXGI_FORMAT_R32_FLOAT, width, height, 1, 1, D3D12_RESOURCE_FLAG_NONE);
    d.Upload(f.depth, scene.hardwareDepth.texels.data());
    d.Transition(f.depth, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
    f.output = d.MakeTexture(
        DXGI_FORMAT_R32G32B32A32_FLOAT, width, height, 1, 1,
        D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET | D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS);
    const float clear[4] = {1, 1, 1, 1};
    d.Clear(f.output, clear);
    f.input.depth.projection = scenes::ToProjection(camera);
    f.input.depthTexture = {f.depth.resource.Get(), {}, f.depth.state, {width, height, 1}};
    f.out.target.resource = f.output.resource.Get();
    f.out.target.state = f.output.state;
    f.out.target.info = {width, height, 1};
    return f;
}

D3D12TestDevice& Device() {
    return ProcessD3D12TestDevice();
}

void ExpectNoValidationMessages(D3D12TestDevice& d) {
    for (const std::string& m : d.TakeMessages())
        ADD_FAILURE() << "validation: " << m;
}

// The AO of an output: its red channel, which is the AO where the output was white.
std::vector<float> RedChannel(const std::vector<float>& rgba) {
    std::vector<float> red(rgba.size() / 4);
    for (size_t i = 0; i < red.size(); ++i)
        red[i] = rgba[4 * i];
    return red;
}

TEST(D3D12Context, CreateContextChecksItsArguments) {
    D3D12TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12LentHeaps heaps(d.Device(), kCalls);
    struct Bad {
        const char* name;
        std::function<void(d3d12::ContextCreateInfo&)> mutate;
        Status status;
        const char* field;
    };
    const Bad cases[] = {
        {"null device", [](auto& i) { i.device = nullptr; }, Status::NullArgument, "device"},
        {"no calls in flight", [](auto& i) { i.maxCallsInFlight = 0; }, Status::ParameterOutOfRange,
         "maxCallsInFlight"},
        {"more calls than the range holds", [](auto& i) { i.maxCallsInFlight = kCalls + 1; },
         Status::D3D12InsufficientDescriptors, "shaderVisibleCbvSrvUav.count"},
        {"node mask 0", [](auto& i) { i.nodeMask = 0; }, Status::D3D12InvalidNodeMask, "nodeMask"},
        {"a second node", [](auto& i) { i.nodeMask = 2; }, Status::D3D12InvalidNodeMask,
         "nodeMask"},
        {"no view heap", [](auto& i) { i.shaderVisibleCbvSrvUav.heap = nullptr; },
         Status::NullArgument, "shaderVisibleCbvSrvUav.heap"},
        {"an RTV heap for views",
         [&heaps](auto& i) { i.shaderVisibleCbvSrvUav.heap = heaps.rtvs.Get(); },
         Status::D3D12InvalidHeapType, "shaderVisibleCbvSrvUav.heap"},
        {"a view heap for RTVs",
         [&heaps](auto& i) { i.renderTargetViews.heap = heaps.views.Get(); },
         Status::D3D12InvalidHeapType, "renderTargetViews.heap"},
        {"range past the heap", [](auto& i) { i.shaderVisibleCbvSrvUav.baseIndex = 1; },
         Status::D3D12InsufficientDescriptors, "shaderVisibleCbvSrvUav"},
        {"timestamps without a queue",
         [](auto& i) {
             i.enableTimestamps = true;
             i.timestampQueue = nullptr;
         },
         Status::NullArgument, "timestampQueue"},
        {"blur passes out of range", [](auto& i) { i.blurPasses = static_cast<BlurPasses>(7); },
         Status::ParameterOutOfRange, "blurPasses"},
    };
    const unsigned long references = d.DeviceReferences();
    for (const Bad& c : cases) {
        d3d12::ContextCreateInfo info = heaps.Info();
        c.mutate(info);
        d3d12::Context* context = reinterpret_cast<d3d12::Context*>(1);
        const Result r = d3d12::CreateContext(info, &context);
        EXPECT_EQ(r.status, c.status) << c.name << ": " << StatusName(r.status) << ": " << r.detail;
        EXPECT_NE(std::string(r.detail).find(c.field), std::string::npos)
            << c.name << ": " << r.detail;
        EXPECT_EQ(context, nullptr) << c.name;
        EXPECT_EQ(d.DeviceReferences(), references) << c.name << ": a failed creation left "
                                                    << "objects alive";
    }
    // A shader-visible range is needed: the same heap type without the flag is refused.
    D3D12_DESCRIPTOR_HEAP_DESC cpuOnly = {};
    cpuOnly.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    cpuOnly.NumDescriptors = d3d12::CbvSrvUavDescriptorCount(kCalls);
    Com<ID3D12DescriptorHeap> notVisible;
    Check(d.Device()->CreateDescriptorHeap(&cpuOnly, Iid<ID3D12DescriptorHeap>(), notVisible.Out()),
          "CreateDescriptorHeap");
    d3d12::ContextCreateInfo info = heaps.Info();
    info.shaderVisibleCbvSrvUav.heap = notVisible.Get();
    d3d12::Context* context = nullptr;
    const Result r = d3d12::CreateContext(info, &context);
    EXPECT_EQ(r.status, Status::D3D12InvalidHeapType) << r.detail;
    EXPECT_NE(std::string(r.detail).find("SHADER_VISIBLE"), std::string::npos) << r.detail;
    ExpectNoValidationMessages(d);
}

// Each bad input is a status naming the field, and nothing is recorded: the call count stays,
// the command list runs afterwards without a validation message, and a good call then works.
TEST(D3D12Context, BadInputIsRefusedNamingTheFieldAndRecordsNothing) {
    D3D12TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    // The context lends an RTV range, so that its calls work whichever way the runtime has the
    // output written (vkd3d 1.2 here loads it from a typed UAV; wine's vkd3d 1.14 draws every
    // output through the composite); a second one lends none, for the composite it must refuse.
    D3D12LentHeaps heaps(d.Device(), kCalls);
    d3d12::Context* context = nullptr;
    Result r = d3d12::CreateContext(heaps.Info(), &context);
    ASSERT_TRUE(r.Ok()) << r.detail;
    D3D12LentHeaps ownHeaps(d.Device(), kCalls);  // two contexts never share a lent range
    d3d12::ContextCreateInfo withoutRtvs = ownHeaps.Info();
    withoutRtvs.renderTargetViews = {};
    d3d12::Context* contextWithoutRtvs = nullptr;
    r = d3d12::CreateContext(withoutRtvs, &contextWithoutRtvs);
    ASSERT_TRUE(r.Ok()) << r.detail;
    Frame f = MakeFrame(d);
    D3D12TestBuffer notATexture = d.MakeBuffer(D3D12_HEAP_TYPE_DEFAULT, 4096, false);
    D3D12TestTexture depthArray =
        d.MakeTexture(DXGI_FORMAT_R32_FLOAT, kWidth, kHeight, 2, 1, D3D12_RESOURCE_FLAG_NONE);
    D3D12TestTexture small =
        d.MakeTexture(DXGI_FORMAT_R32_FLOAT, kWidth / 2, kHeight, 1, 1, D3D12_RESOURCE_FLAG_NONE);
    D3D12TestTexture uavOnly = d.MakeTexture(DXGI_FORMAT_R32G32B32A32_FLOAT, kWidth, kHeight, 1, 1,
                                             D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS);
    D3D12TestTexture renderTarget = d.MakeTexture(DXGI_FORMAT_R32G32B32A32_FLOAT, kWidth, kHeight,
                                                  1, 1, D3D12_RESOURCE_FLAG_ALLOW_RENDER_TARGET);
    struct Bad {
        const char* name;
        std::function<void(d3d12::InputData&, d3d12::OutputData&, Parameters&)> mutate;
        Status status;
        const char* field;
        bool withoutRtvRange = false;  // on the context that lends no RTV range
    };
    const Bad cases[] = {
        {"null depth", [](auto& i, auto&, auto&) { i.depthTexture.resource = nullptr; },
         Status::NullArgument, "input.depthTexture.resource"},
        {"normals enabled without a texture",
         [](auto& i, auto&, auto&) { i.normals.enable = true; }, Status::NullArgument,
         "input.normalTexture.resource"},
        {"null output", [](auto&, auto& o, auto&) { o.target.resource = nullptr; },
         Status::NullArgument, "output.target.resource"},
        {"depth smaller than its info",
         [&small](auto& i, auto&, auto&) { i.depthTexture.resource = small.resource.Get(); },
         Status::InvalidDepthTextureResolution, "input.depthTexture.info"},
        {"depth of another sample count",
         [](auto& i, auto&, auto&) { i.depthTexture.info.sampleCount = 4; },
         Status::InvalidDepthTextureSampleCount, "input.depthTexture.info"},
        {"a buffer as depth",
         [&notATexture](auto& i, auto&, auto&) {
             i.depthTexture.resource = notATexture.resource.Get();
         },
         Status::UnsupportedTextureFormat, "input.depthTexture.resource"},
        {"a depth array without a view",
         [&depthArray](auto& i, auto&, auto&) {
             i.depthTexture.resource = depthArray.resource.Get();
         },
         Status::UnsupportedTextureFormat, "input.depthTexture.shaderResourceView"},
        {"a depth state no resource can be in",
         [](auto& i, auto&, auto&) {
             i.depthTexture.state =
                 D3D12_RESOURCE_STATE_RENDER_TARGET | D3D12_RESOURCE_STATE_COPY_DEST;
         },
         Status::InvalidImageLayout, "input.depthTexture.state"},
        {"the output is the depth",
         [](auto& i, auto& o, auto&) { o.target.resource = i.depthTexture.resource; },
         Status::OutputAliasesInput, "input.depthTexture"},
        {"output smaller than its info", [](auto&, auto& o, auto&) { o.target.info.width *= 2; },
         Status::InvalidOutputTextureResolution, "output.target.info"},
        {"an output state no resource can be in",
         [](auto&, auto& o, auto&) {
             o.target.state = D3D12_RESOURCE_STATE_UNORDERED_ACCESS |
                              D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE;
         },
         Status::InvalidImageLayout, "output.target.state"},
        {"a custom blend into an output without render target",
         [&uavOnly](auto&, auto& o, auto&) {
             o.target.resource = uavOnly.resource.Get();
             o.desc.blendMode = BlendMode::Custom;
         },
         Status::UnsupportedTextureFormat, "ALLOW_RENDER_TARGET"},
        {"a composite without an RTV to write",
         [&renderTarget](auto&, auto& o, auto&) {
             o.target.resource = renderTarget.resource.Get();
         },
         Status::D3D12InsufficientDescriptors, "output.target.renderTargetView", true},
        {"parameters out of range", [](auto&, auto&, auto& p) { p.radius = -1.0f; },
         Status::ParameterOutOfRange, "radius"},
        {"a combination of switches not prebuilt",
         [](auto&, auto&, auto& p) {
             p.stepCount = StepCount::Eight;
             p.depthThreshold = DepthThreshold{true, 20.0f, 3.0f};
             p.backgroundAO = BackgroundAO{true, 12.0f};
         },
         Status::ParameterOutOfRange, "PrebuiltSwitches.txt"},
    };
    for (const Bad& c : cases) {
        d3d12::InputData input = f.input;
        d3d12::OutputData output = f.out;
        Parameters parameters;
        c.mutate(input, output, parameters);
        d3d12::Context* on = c.withoutRtvRange ? contextWithoutRtvs : context;
        const uint64_t calls = on->GetStatistics().renderCalls;
        r = on->RenderAO(d.List(), input, parameters, output);
        EXPECT_EQ(r.status, c.status) << c.name << ": " << StatusName(r.status) << ": " << r.detail;
        EXPECT_NE(std::string(r.detail).find(c.field), std::string::npos)
            << c.name << ": " << r.detail;
        EXPECT_EQ(on->GetStatistics().renderCalls, calls) << c.name;
    }
    r = context->RenderAO(nullptr, f.input, Parameters{}, f.out);
    EXPECT_EQ(r.status, Status::NullArgument) << r.detail;
    EXPECT_NE(std::string(r.detail).find("commandList"), std::string::npos) << r.detail;
    d.Submit();
    ExpectNoValidationMessages(d);
    r = context->RenderAO(d.List(), f.input, Parameters{}, f.out);
    EXPECT_TRUE(r.Ok()) << r.detail;
    d.Submit();
    const std::vector<float> ao = RedChannel(d.Read(f.output, 0));
    EXPECT_LT(*std::min_element(ao.begin(), ao.end()), 1.0f - 2.0f / 255)
        << "the good call drew AO";
    ExpectNoValidationMessages(d);
    contextWithoutRtvs->Release();
    context->Release();
}

// An application's own views (an SRV in a CPU-only heap, an RTV of its choosing) give what the
// context's own views give, and the inputs and the output are back in the states declared: the
// test's barriers after the call start from those states, and vkd3d's layouts would disagree
// with the validation layer otherwise.
TEST(D3D12Context, ApplicationViewsAndDeclaredStatesAreHonoured) {
    D3D12TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12LentHeaps heaps(d.Device(), kCalls);
    d3d12::Context* context = nullptr;
    Result r = d3d12::CreateContext(heaps.Info(), &context);
    ASSERT_TRUE(r.Ok()) << r.detail;

    Frame own = MakeFrame(d);
    r = context->RenderAO(d.List(), own.input, Parameters{}, own.out);
    ASSERT_TRUE(r.Ok()) << r.detail;
    d.Submit();
    const std::vector<float> expected = d.Read(own.output, 0);

    // The same frame with the application's SRV, the depth declared in COPY_SOURCE and the
    // output in COPY_DEST (states the passes cannot use: both are moved and moved back).
    Frame given = MakeFrame(d);
    D3D12_DESCRIPTOR_HEAP_DESC cpu = {};
    cpu.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    cpu.NumDescriptors = 1;
    Com<ID3D12DescriptorHeap> cpuHeap;
    Check(d.Device()->CreateDescriptorHeap(&cpu, Iid<ID3D12DescriptorHeap>(), cpuHeap.Out()),
          "CreateDescriptorHeap");
    D3D12_SHADER_RESOURCE_VIEW_DESC view = {};
    view.Format = DXGI_FORMAT_R32_FLOAT;
    view.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;
    view.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    view.Texture2D.MipLevels = 1;
    const D3D12_CPU_DESCRIPTOR_HANDLE srv = cpuHeap->GetCPUDescriptorHandleForHeapStart();
    d.Device()->CreateShaderResourceView(given.depth.resource.Get(), &view, srv);
    d.Transition(given.depth, D3D12_RESOURCE_STATE_COPY_SOURCE);
    d.Transition(given.output, D3D12_RESOURCE_STATE_COPY_DEST);
    d.Submit();
    d3d12::InputData input = given.input;
    input.depthTexture.shaderResourceView.ptr = srv.ptr;
    input.depthTexture.state = D3D12_RESOURCE_STATE_COPY_SOURCE;
    d3d12::OutputData output = given.out;
    output.target.state = D3D12_RESOURCE_STATE_COPY_DEST;
    r = context->RenderAO(d.List(), input, Parameters{}, output);
    ASSERT_TRUE(r.Ok()) << r.detail;
    d.Submit();
    EXPECT_EQ(d.Read(given.output, 0), expected) << "the application's SRV reads the same depth";
    d.Transition(given.depth, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
    d.Submit();
    ExpectNoValidationMessages(d);

    // The graphics composite (a custom blend of the AO over the output) through the
    // application's RTV, declared with its format, and through one the context makes.
    std::vector<float> composites[2];
    for (int withView = 0; withView < 2; ++withView) {
        Frame c = MakeFrame(d);
        d3d12::OutputData blended = c.out;
        blended.desc.blendMode = BlendMode::Custom;
        blended.desc.customBlend = CustomBlendState{};  // dest * AO
        Com<ID3D12DescriptorHeap> rtvHeap;
        if (withView == 1) {
            D3D12_DESCRIPTOR_HEAP_DESC rtv = {};
            rtv.Type = D3D12_DESCRIPTOR_HEAP_TYPE_RTV;
            rtv.NumDescriptors = 1;
            Check(
                d.Device()->CreateDescriptorHeap(&rtv, Iid<ID3D12DescriptorHeap>(), rtvHeap.Out()),
                "CreateDescriptorHeap");
            const D3D12_CPU_DESCRIPTOR_HANDLE handle =
                rtvHeap->GetCPUDescriptorHandleForHeapStart();
            d.Device()->CreateRenderTargetView(c.output.resource.Get(), nullptr, handle);
            blended.target.renderTargetView.ptr = handle.ptr;
            blended.target.renderTargetViewFormat = DXGI_FORMAT_R32G32B32A32_FLOAT;
        }
        r = context->RenderAO(d.List(), c.input, Parameters{}, blended);
        ASSERT_TRUE(r.Ok()) << r.detail;
        d.Submit();
        composites[withView] = d.Read(c.output, 0);
    }
    EXPECT_EQ(composites[0], composites[1]);
    // Over a white output, dest * AO is the AO of the compute path. The composite draws the AO
    // from an FP16 target (2^-11 relative) raised to the power exponent (2 by default), where
    // the compute path raises the blur's float: they agree to 2 parts in 1024, not exactly.
    for (size_t i = 0; i < expected.size(); i += 4)
        ASSERT_NEAR(composites[0][i], expected[i], 2.0 / 1024) << "texel " << i / 4;
    ExpectNoValidationMessages(d);
    context->Release();
}

// Calls recorded into one list before it runs each keep their constants and descriptors: three
// views of different radii in one submission give what each gives alone.
TEST(D3D12Context, CallsInFlightDoNotOverwriteEachOther) {
    D3D12TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12LentHeaps heaps(d.Device(), kCalls);
    d3d12::Context* context = nullptr;
    Result r = d3d12::CreateContext(heaps.Info(), &context);
    ASSERT_TRUE(r.Ok()) << r.detail;
    const float radii[3] = {0.5f, 1.5f, 4.0f};
    std::vector<float> alone[3];
    for (int i = 0; i < 3; ++i) {
        Frame f = MakeFrame(d);
        Parameters p;
        p.radius = radii[i];
        ASSERT_TRUE(context->RenderAO(d.List(), f.input, p, f.out).Ok());
        d.Submit();
        alone[i] = d.Read(f.output, 0);
    }
    EXPECT_NE(alone[0], alone[2]) << "the radii give different AO";
    Frame frames[3] = {MakeFrame(d), MakeFrame(d), MakeFrame(d)};
    for (int i = 0; i < 3; ++i) {
        Parameters p;
        p.radius = radii[i];
        r = context->RenderAO(d.List(), frames[i].input, p, frames[i].out);
        ASSERT_TRUE(r.Ok()) << r.detail;
    }
    d.Submit();
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(d.Read(frames[i].output, 0), alone[i]) << "view " << i;
    ExpectNoValidationMessages(d);
    context->Release();
}

// Timestamps recorded but not yet run are not ready; once the GPU resolved them, they are.
TEST(D3D12Context, TimingsAreReadyOnlyOnceResolved) {
    D3D12TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12LentHeaps heaps(d.Device(), kCalls);
    d3d12::ContextCreateInfo info = heaps.Info();
    info.enableTimestamps = true;
    info.timestampQueue = d.Queue();
    d3d12::Context* context = nullptr;
    Result r = d3d12::CreateContext(info, &context);
    ASSERT_TRUE(r.Ok()) << r.detail;
    Frame f = MakeFrame(d);
    for (uint32_t call = 0; call < kCalls + 2; ++call) {
        r = context->RenderAO(d.List(), f.input, Parameters{}, f.out);
        ASSERT_TRUE(r.Ok()) << r.detail;
        PassTimings timings;
        ASSERT_TRUE(context->GetCallTimings(call, &timings).Ok());
        EXPECT_FALSE(timings.valid) << "call " << call << " is recorded, not run";
        d.Submit();
        ASSERT_TRUE(context->GetCallTimings(call, &timings).Ok());
        EXPECT_TRUE(timings.valid) << "call " << call << " ran";
        EXPECT_EQ(timings.call, call);
        EXPECT_GT(timings.totalMilliseconds, 0.0) << "call " << call;
    }
    ExpectNoValidationMessages(d);
    context->Release();
}

// Steady state: after the first calls, a frame records with no D3D12 object made (every object
// holds a reference on the device) and no C++ allocation. On a device without the validation
// layer, whose C++ allocates as it records.
TEST(D3D12Context, RepeatedFramesCreateNothingAndAllocateNothing) {
    D3D12TestDevice d(false);
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12LentHeaps heaps(d.Device(), kCalls);
    d3d12::Context* context = nullptr;
    Result r = d3d12::CreateContext(heaps.Info(), &context);
    ASSERT_TRUE(r.Ok()) << r.detail;
    Frame f = MakeFrame(d);
    d3d12::OutputData blended = f.out;
    blended.desc.blendMode = BlendMode::Custom;
    for (int warm = 0; warm < 2; ++warm) {
        ASSERT_TRUE(context->RenderAO(d.List(), f.input, Parameters{}, f.out).Ok());
        ASSERT_TRUE(context->RenderAO(d.List(), f.input, Parameters{}, blended).Ok());
        d.Submit();
    }
    const ContextStatistics before = context->GetStatistics();
    const unsigned long references = d.DeviceReferences();
    StartCountingAllocations();
    r = context->RenderAO(d.List(), f.input, Parameters{}, f.out);
    const Result composite = context->RenderAO(d.List(), f.input, Parameters{}, blended);
    const size_t allocations = StopCountingAllocations();
    ASSERT_TRUE(r.Ok()) << r.detail;
    ASSERT_TRUE(composite.Ok()) << composite.detail;
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(d.DeviceReferences(), references) << "a D3D12 object was made";
    const ContextStatistics after = context->GetStatistics();
    EXPECT_EQ(after.pipelinesCreated, before.pipelinesCreated);
    EXPECT_EQ(after.imagesCreated, before.imagesCreated);
    EXPECT_EQ(after.memoryAllocations, before.memoryAllocations);
    d.Submit();
    context->Release();
}

// Release frees every object the context made, after a life of several sizes, both output paths,
// timestamps and retired target sets: the device's references are back to what they were, and
// the validation layer reports nothing (it reports Vulkan objects left when the device goes).
TEST(D3D12Context, ReleaseLeavesNothingAlive) {
    D3D12TestDevice& d = Device();
    ASSERT_TRUE(d.ok()) << d.error();
    D3D12LentHeaps heaps(d.Device(), kCalls);
    const unsigned long references = d.DeviceReferences();
    d3d12::ContextCreateInfo info = heaps.Info();
    info.enableTimestamps = true;
    info.timestampQueue = d.Queue();
    d3d12::Context* context = nullptr;
    Result r = d3d12::CreateContext(info, &context);
    ASSERT_TRUE(r.Ok()) << r.detail;
    EXPECT_GT(d.DeviceReferences(), references) << "the context holds objects";
    ASSERT_TRUE(context->PreCreateTargets(Parameters{}, 40, 24).Ok());
    // More sizes than the target cache keeps, so that sets retire while calls are in flight.
    for (uint32_t size = 0; size < 10; ++size) {
        Frame f = MakeFrame(d, 24 + 4 * size, 16 + 2 * size);
        ASSERT_TRUE(context->RenderAO(d.List(), f.input, Parameters{}, f.out).Ok());
        d3d12::OutputData blended = f.out;
        blended.desc.blendMode = BlendMode::Custom;
        ASSERT_TRUE(context->RenderAO(d.List(), f.input, Parameters{}, blended).Ok());
        d.Submit();
    }
    EXPECT_GT(context->GetAllocatedGpuMemoryBytes(), 0u);
    context->Release();
    EXPECT_EQ(d.DeviceReferences(), references) << "objects of the context are still alive";
    ExpectNoValidationMessages(d);
}

}  // namespace
}  // namespace hbao::testing
