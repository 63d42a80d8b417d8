// The D3D12 shaders (Shaders/D3D: the project's GLSL compiled to DXBC at build time) run on native
// D3D12, libvkd3d-utils over Vulkan (lavapipe here), and compared with the CPU reference pass by
// pass under the conformance suite's tolerances (Tests/Unit/ConformanceChecks.h). This is a
// minimal harness, not a backend: the core validates and plans the frame, fills the constants
// (BuildFrameConstants) and resolves each pass's slots (ResolveBindings); the harness binds them
// through the context's root signature made from the slot table (D3D12RootSignature.h),
// descriptor i of a pass's table being slot i.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "../Unit/ConformanceChecks.h"
#include "../Unit/ReferenceHarness.h"
#include "Core/FrameConstants.h"
#include "Core/PassBindings.h"
#include "Core/ShaderVariants.h"
#include "Core/TargetLayout.h"
#include "D3D12TestDevice.h"
#include "DXBCShaders.h"
#include "HBAOShared.h"
#include "RHI/D3D12/D3D12Conversions.h"
#include "RHI/D3D12/D3D12RootSignature.h"

namespace hbao::testing {
namespace {

using Texture = D3D12TestTexture;
using Buffer = D3D12TestBuffer;

// The context's own root signature (the slot table's), so that the DXBC runs bound as it is
// there.
Com<ID3D12RootSignature> MakeRootSignature(ID3D12Device* device) {
    Com<ID3D12RootSignature> signature;
    const Result r = d3d12::CreateSlotRootSignature(
        device, 1, reinterpret_cast<ID3D12RootSignature**>(signature.Out()));
    if (!r) throw std::runtime_error(std::string("CreateSlotRootSignature: ") + r.detail);
    return signature;
}

// The DXBC a planned pass runs, found as a backend would: the module variant's name and the
// pass's switch values from the core. The output is RGBA32F, the inputs single-sampled.
const dxbc::DxbcShader* ShaderOf(const core::PassPlan& plan, const core::PlannedPass& pass,
                                 std::string* description) {
    const core::PassShader shader = core::ShaderFor(pass.kind);
    description->assign(core::PassName(pass.kind));
    if (shader.name == nullptr) {
        description->append(" has no compute shader");
        return nullptr;
    }
    char variant[core::kVariantNameSize];
    core::ShaderVariantName(shader, "rgba32f", false, false, variant);
    const core::SwitchValues values = core::PassSwitchValues(plan.features, pass);
    description->append(" (").append(variant).append(", switches");
    for (uint32_t i = 0; i < core::kSwitchCount; ++i) {
        char assignment[32];
        std::snprintf(assignment, sizeof(assignment), " %u=%d", i, values.values[i]);
        description->append(assignment);
    }
    description->append(")");
    return dxbc::FindDxbc(variant, values.values);
}

struct CaseSpec {
    const char* name;
    scenes::Camera camera;
    Parameters parameters;
    RunOptions options;
    bool fusedBlur = false;
};

// Everything one frame's passes use on the GPU, and what they left there.
struct D3D12Frame {
    core::FrameSetup setup;
    core::TargetLayout layout;
    std::vector<Texture> targets;  // in layout order
    Buffer tiles;
    Texture output;
};

class D3D12Shaders : public ::testing::Test {
protected:
    static constexpr uint32_t kWidth = 96, kHeight = 64;

    static CaseSpec Case(const char* name) {
        CaseSpec c{name,
                   scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4}, 60,
                                  double(kWidth) / kHeight, 0.1, 100),
                   Parameters{}, RunOptions{}};
        c.parameters.radius = 2.5f;
        c.parameters.depthStorage = DepthStorage::FP32;
        c.options.render.width = kWidth;
        c.options.render.height = kHeight;
        return c;
    }

    // Plans the frame with the core, records every pass of the plan with its DXBC from the table,
    // runs them, and leaves the targets to read back.
    void Render(const CaseSpec& c, const ReferenceRun& ref, D3D12Frame* frame) {
        core::FrameDesc desc;
        desc.depth.type = c.options.depthType;
        desc.depth.projection = scenes::ToProjection(c.camera);
        desc.depth.metersToViewSpaceUnits = c.options.metersToViewSpaceUnits;
        desc.depth.viewport = c.options.viewport;
        desc.depthTexture = {kWidth, kHeight, 1};
        if (c.options.inputNormals) {
            desc.normals.enable = true;
            desc.normals.worldToView = scenes::ToMatrix4(c.camera.view);
            desc.normals.decodeScale = 2.0f;
            desc.normals.decodeBias = -1.0f;
            desc.normalTexture = {kWidth, kHeight, 1};
        }
        desc.output = c.options.output;
        desc.outputTexture = {kWidth, kHeight, 1};
        desc.computeWritesMultisampledOutput = false;  // SM 5 has no multisampled UAVs
        desc.computeWritesOutput = true;
        desc.classifiesTiles = true;
        desc.fusedBlur = c.fusedBlur;
        const Result prepared = core::PrepareFrame(desc, c.parameters, &frame->setup);
        ASSERT_TRUE(prepared.Ok()) << StatusName(prepared.status) << ": " << prepared.detail;
        const core::PassPlan& plan = frame->setup.plan;
        ID3D12Device* device = gpu_.Device();
        ID3D12GraphicsCommandList* list = gpu_.List();

        // The pipelines first: a combination the build did not make fails here, named.
        std::vector<Com<ID3D12PipelineState>> pipelines(plan.count);
        for (uint32_t i = 0; i < plan.count; ++i) {
            std::string what;
            const dxbc::DxbcShader* shader = ShaderOf(plan, plan.passes[i], &what);
            ASSERT_NE(shader, nullptr) << "no prebuilt DXBC for " << what
                                       << ": add its switches to Shaders/D3D/PrebuiltSwitches.txt";
            std::printf("    pass %-15s DXBC %s, %zu bytes (sets %s)\n",
                        core::PassName(plan.passes[i].kind), shader->variant, shader->size,
                        shader->sets);
            D3D12_COMPUTE_PIPELINE_STATE_DESC pipeline = {};
            pipeline.pRootSignature = rootSignature_.Get();
            pipeline.CS = {shader->code, shader->size};
            Check(device->CreateComputePipelineState(&pipeline, Iid<ID3D12PipelineState>(),
                                                     pipelines[i].Out()),
                  "CreateComputePipelineState");
        }

        // Inputs, targets, the tile buffer (nearest keys reset high, farthest low) and the output.
        const DXGI_FORMAT r32f = DXGI_FORMAT_R32_FLOAT;
        const DXGI_FORMAT rgba32f = DXGI_FORMAT_R32G32B32A32_FLOAT;
        const D3D12_RESOURCE_FLAGS uav = D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS;
        Texture depth = gpu_.MakeTexture(r32f, kWidth, kHeight, 1, 1, uav);
        gpu_.Upload(depth, ref.scene.hardwareDepth.texels.data());
        Texture normals;
        if (c.options.inputNormals) {
            normals = gpu_.MakeTexture(rgba32f, kWidth, kHeight, 1, 1, uav);
            gpu_.Upload(normals, ref.scene.worldNormals.texels.data());
        }
        frame->layout = core::BuildTargetLayout(plan);
        for (uint32_t i = 0; i < frame->layout.count; ++i) {
            const core::InternalTarget& t = frame->layout.targets[i];
            frame->targets.push_back(gpu_.MakeTexture(dxgi::ToDxgiFormat(t.format), t.width,
                                                      t.height, t.layers, 1, uav));
        }
        const uint32_t tileWords =
            static_cast<uint32_t>(core::TileBufferBytes(plan.tileCount) / sizeof(uint32_t));
        frame->tiles = gpu_.MakeBuffer(D3D12_HEAP_TYPE_DEFAULT, 4ull * tileWords, true);
        std::vector<uint32_t> tileReset(tileWords, 0u);
        std::fill(tileReset.begin(), tileReset.begin() + plan.tileCount, 0xffffffffu);
        gpu_.UploadBuffer(frame->tiles, tileReset.data());
        frame->output = gpu_.MakeTexture(rgba32f, kWidth, kHeight, 1, 1, uav);
        const std::vector<reference::Float4> clear(size_t{kWidth} * kHeight, c.options.outputClear);
        gpu_.Upload(frame->output, clear.data());
        Texture standInSampled = gpu_.MakeTexture(r32f, 1, 1, 1, 1, uav);
        Texture standInStorage = gpu_.MakeTexture(r32f, 1, 1, 1, 1, uav);
        const float zero = 0.0f;
        gpu_.Upload(standInSampled, &zero);
        Buffer standInBuffer = gpu_.MakeBuffer(D3D12_HEAP_TYPE_DEFAULT, 256, true);

        // The constants, filled by the core as every backend fills them.
        shader::HBAOFrameConstants constants;
        core::BuildFrameConstants(frame->setup, desc.output, &constants);
        const uint64_t constantBytes = (sizeof(constants) + 255) / 256 * 256;
        Buffer constantBuffer = gpu_.MakeBuffer(D3D12_HEAP_TYPE_UPLOAD, constantBytes, false);
        void* mapped = nullptr;
        Check(constantBuffer.resource->Map(0, nullptr, &mapped), "ID3D12Resource::Map (constants)");
        std::memcpy(mapped, &constants, sizeof(constants));
        constantBuffer.resource->Unmap(0, nullptr);

        D3D12_DESCRIPTOR_HEAP_DESC heapDesc = {};
        heapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
        heapDesc.NumDescriptors = core::kSlotCount * plan.count;
        heapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
        Com<ID3D12DescriptorHeap> heap;
        Check(device->CreateDescriptorHeap(&heapDesc, Iid<ID3D12DescriptorHeap>(), heap.Out()),
              "CreateDescriptorHeap");
        const UINT increment =
            device->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);

        for (uint32_t p = 0; p < plan.count; ++p) {
            const core::PlannedPass& pass = plan.passes[p];
            D3D12_CPU_DESCRIPTOR_HANDLE first = heap->GetCPUDescriptorHandleForHeapStart();
            first.ptr += SIZE_T{p} * core::kSlotCount * increment;
            const auto handle = [&](uint32_t slot) {
                D3D12_CPU_DESCRIPTOR_HANDLE h = first;
                h.ptr += SIZE_T{slot} * increment;
                return h;
            };
            // A texture's view in a slot, of the slot's access and shape; its state for the pass.
            const auto bindTexture = [&](uint32_t slot, Texture& t) {
                const core::SlotInfo& info = core::Slot(slot);
                const bool array = info.shape == core::SlotShape::Array2D;
                if (info.access == core::SlotAccess::Sampled) {
                    D3D12_SHADER_RESOURCE_VIEW_DESC view = {};
                    view.Format = t.format.format;
                    view.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
                    view.ViewDimension =
                        array ? D3D12_SRV_DIMENSION_TEXTURE2DARRAY : D3D12_SRV_DIMENSION_TEXTURE2D;
                    if (array) {
                        view.Texture2DArray.MipLevels = 1;
                        view.Texture2DArray.ArraySize = t.layers;
                    } else {
                        view.Texture2D.MipLevels = 1;
                    }
                    device->CreateShaderResourceView(t.resource.Get(), &view, handle(slot));
                    gpu_.Transition(t, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
                } else {
                    D3D12_UNORDERED_ACCESS_VIEW_DESC view = {};
                    view.Format = t.format.format;
                    view.ViewDimension =
                        array ? D3D12_UAV_DIMENSION_TEXTURE2DARRAY : D3D12_UAV_DIMENSION_TEXTURE2D;
                    if (array) view.Texture2DArray.ArraySize = t.layers;
                    device->CreateUnorderedAccessView(t.resource.Get(), nullptr, &view,
                                                      handle(slot));
                    gpu_.Transition(t, D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
                }
            };
            const auto bindBuffer = [&](uint32_t slot, Buffer& b) {
                D3D12_UNORDERED_ACCESS_VIEW_DESC view = {};
                view.Format = DXGI_FORMAT_UNKNOWN;
                view.ViewDimension = D3D12_UAV_DIMENSION_BUFFER;
                view.Buffer.NumElements = static_cast<UINT>(b.bytes / 4);
                view.Buffer.StructureByteStride = 4;  // RWStructuredBuffer<uint> (fixup_hlsl.py)
                device->CreateUnorderedAccessView(b.resource.Get(), nullptr, &view, handle(slot));
                gpu_.Transition(b.resource.Get(), &b.state, D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
            };
            const auto bindStandIn = [&](uint32_t slot) {
                const core::SlotInfo& info = core::Slot(slot);
                if (info.access == core::SlotAccess::StorageBuffer) {
                    bindBuffer(slot, standInBuffer);
                } else if (info.access == core::SlotAccess::Sampled) {
                    bindTexture(slot, standInSampled);
                } else if (info.access == core::SlotAccess::StorageImage) {
                    bindTexture(slot, standInStorage);
                }
            };
            // Slots the pass's shader does not declare still hold a valid descriptor.
            for (uint32_t slot = 0; slot < core::kSlotCount; ++slot)
                bindStandIn(slot);
            const core::PassBindingList bindings =
                core::ResolveBindings(plan, frame->layout, pass, false);
            for (uint32_t i = 0; i < bindings.count; ++i) {
                const core::PassBinding& b = bindings.bindings[i];
                switch (b.resource) {
                    case core::Resource::Constants: {
                        D3D12_CONSTANT_BUFFER_VIEW_DESC view = {
                            constantBuffer.resource->GetGPUVirtualAddress(),
                            static_cast<UINT>(constantBytes)};
                        device->CreateConstantBufferView(&view, handle(b.slot));
                        break;
                    }
                    case core::Resource::InputDepth:
                    case core::Resource::InputSecondDepth:
                        bindTexture(b.slot, depth);
                        break;
                    case core::Resource::InputNormals:
                        bindTexture(b.slot, normals);
                        break;
                    case core::Resource::Target: {
                        const core::InternalTarget* t = frame->layout.Find(b.target);
                        ASSERT_NE(t, nullptr) << core::TargetName(b.target);
                        bindTexture(b.slot, frame->targets[size_t(t - frame->layout.targets)]);
                        break;
                    }
                    case core::Resource::Output:
                        bindTexture(b.slot, frame->output);
                        break;
                    case core::Resource::Tiles:
                        bindBuffer(b.slot, frame->tiles);
                        break;
                    case core::Resource::StandIn:
                        bindStandIn(b.slot);
                        break;
                }
            }
            D3D12_GPU_DESCRIPTOR_HANDLE table = heap->GetGPUDescriptorHandleForHeapStart();
            table.ptr += UINT64{p} * core::kSlotCount * increment;
            list->SetPipelineState(pipelines[p].Get());
            list->SetComputeRootSignature(rootSignature_.Get());
            ID3D12DescriptorHeap* heaps[] = {heap.Get()};
            list->SetDescriptorHeaps(1, heaps);
            list->SetComputeRootDescriptorTable(0, table);
            list->Dispatch(pass.groups[0], pass.groups[1], pass.groups[2]);
            // Each pass reads what the one before wrote.
            D3D12_RESOURCE_BARRIER between = {};
            between.Type = D3D12_RESOURCE_BARRIER_TYPE_UAV;
            list->ResourceBarrier(1, &between);
        }
        gpu_.Submit();
    }

    Texture* TargetOf(D3D12Frame& frame, core::TargetId id) {
        const core::InternalTarget* t = frame.layout.Find(id);
        return t ? &frame.targets[size_t(t - frame.layout.targets)] : nullptr;
    }

    // Renders the case on D3D12 and compares every pass the plan ran with the reference, as the
    // conformance suite compares a backend's targets.
    void RunAndCompare(const CaseSpec& c, std::initializer_list<core::PassKind> expectedPasses) {
        std::printf("  case %s (%ux%u) on D3D12 (vkd3d)\n", c.name, kWidth, kHeight);
        const ReferenceRun ref =
            RunReference(scenes::Courtyard(), c.camera, c.parameters, c.options);
        ASSERT_TRUE(ref.result.Ok()) << ref.result.detail;
        D3D12Frame frame;
        Render(c, ref, &frame);
        if (HasFatalFailure()) return;
        const core::PassPlan& plan = frame.setup.plan;
        for (core::PassKind kind : expectedPasses)
            EXPECT_TRUE(plan.Contains(kind)) << "the plan has no " << core::PassName(kind);
        const reference::Intermediates& p = ref.passes;

        CompareTiles(
            gpu_.ReadBuffer(frame.tiles.resource.Get(), frame.tiles.bytes, frame.tiles.state),
            plan.tileCount, p.viewDepth[0]);
        if (Texture* t = TargetOf(frame, core::TargetId::ViewDepth))
            ExpectSameDepths("ViewDepth", gpu_.Read(*t, 0), p.viewDepth[0].texels);
        if (Texture* t = TargetOf(frame, core::TargetId::SliceDepth)) {
            for (uint32_t slice = 0; slice < 16; ++slice) {
                const std::vector<float> gpu = gpu_.Read(*t, slice);
                std::vector<double> cpu(gpu.size());
                for (uint32_t y = 0; y < t->height; ++y)
                    for (uint32_t x = 0; x < t->width; ++x)
                        cpu[size_t{y} * t->width + x] = p.sliceDepth[0].At(slice, x, y);
                ExpectSameDepths("SliceDepth", gpu, cpu);
            }
        }
        if (Texture* t = TargetOf(frame, core::TargetId::SliceAO)) {
            std::vector<double> gpuAll, cpuAll;
            for (uint32_t slice = 0; slice < 16; ++slice) {
                const std::vector<float> gpu = gpu_.Read(*t, slice);
                for (uint32_t y = 0; y < t->height; ++y) {
                    for (uint32_t x = 0; x < t->width; ++x) {
                        if (4 * x + slice % 4 >= kWidth || 4 * y + slice / 4 >= kHeight) continue;
                        gpuAll.push_back(gpu[size_t{y} * t->width + x]);
                        cpuAll.push_back(p.sliceAO.At(slice, x, y));
                    }
                }
            }
            ExpectConforms("CoarseAO", Compare(gpuAll, cpuAll));
        }
        if (Texture* t = TargetOf(frame, core::TargetId::AO)) {
            const std::vector<float> gpu = gpu_.Read(*t, 0);
            ExpectConforms("Reinterleave", Compare({gpu.begin(), gpu.end()}, p.ao.texels));
        }
        if (Texture* t = TargetOf(frame, core::TargetId::BlurredX)) {
            const std::vector<float> gpu = gpu_.Read(*t, 0);
            ExpectConforms("BlurX", Compare({gpu.begin(), gpu.end()}, p.blurX.texels));
        }
        // The output: the last pass's blend of the final AO (after BlurY, BlurXY or
        // ReinterleaveAO, with the power) over the clear colour, every channel.
        const std::vector<float> gpuOut = gpu_.Read(frame.output, 0);
        std::vector<double> gpuValues(gpuOut.begin(), gpuOut.end()), cpuValues;
        for (const reference::Float4& t : ref.output.texels)
            cpuValues.insert(cpuValues.end(), {t.r, t.g, t.b, t.a});
        ExpectConforms("output", Compare(gpuValues, cpuValues));
    }

    // Each 32x32 tile's nearest and farthest non-sky view depth (order-preserving keys), or the
    // reset values for a tile of sky.
    static void CompareTiles(const std::vector<uint32_t>& keys, uint32_t tileCount,
                             const reference::Image<double>& depth) {
        const uint32_t tilesX = (depth.width + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE;
        const uint32_t tilesY = (depth.height + HBAO_TILE_SIZE - 1) / HBAO_TILE_SIZE;
        ASSERT_EQ(tileCount, tilesX * tilesY);
        const auto decode = [](uint32_t key) {
            const uint32_t bits = (key & 0x80000000u) ? key & 0x7fffffffu : ~key;
            float f;
            std::memcpy(&f, &bits, 4);
            return double(f);
        };
        size_t wrong = 0;
        for (uint32_t tile = 0; tile < tileCount; ++tile) {
            const uint32_t x0 = tile % tilesX * HBAO_TILE_SIZE, y0 = tile / tilesX * HBAO_TILE_SIZE;
            double nearest = INFINITY, farthest = -INFINITY;
            for (uint32_t y = y0; y < std::min(depth.height, y0 + HBAO_TILE_SIZE); ++y) {
                for (uint32_t x = x0; x < std::min(depth.width, x0 + HBAO_TILE_SIZE); ++x) {
                    if (reference::IsSky(depth.At(x, y))) continue;
                    nearest = std::min(nearest, depth.At(x, y));
                    farthest = std::max(farthest, depth.At(x, y));
                }
            }
            if (std::isinf(nearest)) {
                wrong += keys[tile] != 0xffffffffu || keys[tileCount + tile] != 0u;
            } else {
                wrong += std::abs(decode(keys[tile]) - nearest) > 2e-4 * nearest;
                wrong += std::abs(decode(keys[tileCount + tile]) - farthest) > 2e-4 * farthest;
            }
        }
        std::printf("    %-12s %u tiles, %zu wrong\n", "Tiles", tileCount, wrong);
        EXPECT_EQ(wrong, 0u);
    }

    void SetUp() override {
        ASSERT_TRUE(gpu_.ok()) << gpu_.error();
        rootSignature_ = MakeRootSignature(gpu_.Device());
    }
    void TearDown() override {
        for (const std::string& m : gpu_.TakeMessages())
            ADD_FAILURE() << "validation: " << m;
    }

    D3D12TestDevice gpu_;
    Com<ID3D12RootSignature> rootSignature_;
};

// The default frame (FP32 slice depths) with the blur as two passes: LinearizeDepth (view depths,
// slices, tile ranges by atomics), CoarseAO, BlurX and BlurY writing the output.
TEST_F(D3D12Shaders, TwoPassBlurMatchesTheReference) {
    RunAndCompare(Case("defaults-fp32-two-pass-blur"),
                  {core::PassKind::LinearizeDepth, core::PassKind::CoarseAO, core::PassKind::BlurX,
                   core::PassKind::BlurY});
}

// The fused blur: group-shared memory and group barriers, which is why the compiler is vkd3d 2.x.
TEST_F(D3D12Shaders, FusedBlurMatchesTheReference) {
    CaseSpec c = Case("defaults-fp32-fused-blur");
    c.fusedBlur = true;
    RunAndCompare(
        c, {core::PassKind::LinearizeDepth, core::PassKind::CoarseAO, core::PassKind::BlurXY});
}

// No blur: CoarseAO writes the output, multiplied into it (a typed UAV load of RGBA32F), each
// slice texel at its pixel; no ReinterleaveAO.
TEST_F(D3D12Shaders, NoBlurMultiplyMatchesTheReference) {
    CaseSpec c = Case("no-blur-multiply");
    c.parameters.blur.enable = false;
    c.parameters.powerExponent = 3.0f;
    c.options.output.blendMode = BlendMode::MultiplyRGB;
    RunAndCompare(c, {core::PassKind::LinearizeDepth, core::PassKind::CoarseAO});
}

// Clamp to border with foreground and background AO: the combination vkd3d-compiler 2.1
// miscompiled silently until spirv-cross zero-initialises its temporaries; with input normals,
// the depth threshold and reversed Z (the conformance suite's InputNormalsAndDepthFeatures).
TEST_F(D3D12Shaders, ClampToBorderWithForegroundAndBackgroundAOMatchesTheReference) {
    CaseSpec c = Case("normals-fg-bg-threshold-border");
    c.camera = scenes::LookAt(scenes::Convention::ReversedZ, {-2, 3, -6}, {0, 1, 4}, 60,
                              double(kWidth) / kHeight, 0.1, 100);
    c.parameters.foregroundAO = ForegroundAO{true, 6.0f};
    c.parameters.backgroundAO = BackgroundAO{true, 12.0f};
    c.parameters.depthThreshold = DepthThreshold{true, 20.0f, 3.0f};
    c.parameters.depthClampMode = DepthClampMode::ClampToBorder;
    c.options.inputNormals = true;
    c.fusedBlur = true;
    RunAndCompare(
        c, {core::PassKind::LinearizeDepth, core::PassKind::CoarseAO, core::PassKind::BlurXY});
}

// The library's defaults (FP16 slice depths, blur radius 4) are prebuilt for every pass, output
// format and blur mode, and for the normals debug view. (The cases above fail, naming the pass
// and its switches, when a combination they run is not.)
TEST(D3D12ShaderTable, EveryPassOfTheDefaultFrameHasItsDxbc) {
    for (const char* format : {"rgba8", "rgba16f", "rgba32f"}) {
        for (bool fused : {false, true}) {
            for (RenderMask mask : {RenderMask::AmbientOcclusion, RenderMask::DebugNormals}) {
                core::FeatureSwitches features;
                features.blurRadius = 4;
                features.fusedBlur = fused;
                features.renderMask = mask;
                const core::PassPlan plan = core::BuildPassPlan(features, 96, 64);
                for (uint32_t i = 0; i < plan.count; ++i) {
                    const core::PassShader shader = core::ShaderFor(plan.passes[i].kind);
                    ASSERT_NE(shader.name, nullptr) << core::PassName(plan.passes[i].kind);
                    char variant[core::kVariantNameSize];
                    core::ShaderVariantName(shader, format, false, false, variant);
                    EXPECT_NE(dxbc::FindDxbc(
                                  variant, core::PassSwitchValues(features, plan.passes[i]).values),
                              nullptr)
                        << variant << " for " << core::PassName(plan.passes[i].kind);
                }
            }
        }
    }
}

// Every entry is a DXBC container, and a combination the build did not make is not found (rather
// than another combination's code).
TEST(D3D12ShaderTable, EntriesAreDxbcAndUnbuiltCombinationsAreNotFound) {
    size_t count = 0;
    const dxbc::DxbcShader* shaders = dxbc::DxbcShaders(&count);
    ASSERT_GT(count, 0u);
    for (size_t i = 0; i < count; ++i) {
        ASSERT_GE(shaders[i].size, 32u) << shaders[i].variant;
        EXPECT_EQ(std::memcmp(shaders[i].code, "DXBC", 4), 0) << shaders[i].variant;
        uint32_t declaredSize;
        std::memcpy(&declaredSize, shaders[i].code + 24, 4);  // the container's total size
        EXPECT_EQ(declaredSize, shaders[i].size) << shaders[i].variant;
    }
    core::SwitchValues values = core::DefaultSwitchValues();
    EXPECT_NE(dxbc::FindDxbc("CoarseAO_rgba8", values.values), nullptr);
    values[core::SwitchId::HBAO_STEP_COUNT] = 12;  // a step count no set builds
    EXPECT_EQ(dxbc::FindDxbc("CoarseAO_rgba8", values.values), nullptr);
    EXPECT_EQ(dxbc::FindDxbc("BlurAO_rgba8_msout", core::DefaultSwitchValues().values), nullptr);
}

}  // namespace
}  // namespace hbao::testing
