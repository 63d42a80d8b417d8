// The Windows build's D3D12 check, run under wine (Tests/Windows/CMakeLists.txt): a real D3D12
// runtime runs the first pass of a default frame, LinearizeDepth, from the DXBC that hbao_dxbc
// embeds, with the constants and bindings the core gives every backend, and its two targets
// (the view depths and the 16 quarter-resolution slices) are compared with the CPU reference
// under the conformance suite's depth tolerance (2e-4 relative, sky in the same places). The
// depth holds a slanted plane and a band of sky. Exit status 0: every texel agreed.
//
// It is built against MinGW's d3d12.h; WIDL_EXPLICIT_AGGREGATE_RETURNS makes the methods that
// return a structure (GetCPUDescriptorHandleForHeapStart, ...) take the hidden result pointer
// that the Windows ABI gives them. MinGW's import libraries define none of the IID_ID3D12*
// interface identifiers, so initguid.h makes d3d12.h define them here, in the only source file.
#include <windows.h>

#include <initguid.h>

#include <d3d12.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "Core/FrameConstants.h"
#include "Core/FrameSetup.h"
#include "Core/PassBindings.h"
#include "Core/ShaderVariants.h"
#include "Core/TargetLayout.h"
#include "DXBCShaders.h"
#include "HBAOShared.h"
#include "Reference/Passes.h"

namespace {

using namespace hbao;

void Check(HRESULT hr, const char* what) {
    if (SUCCEEDED(hr)) return;
    char text[160];
    std::snprintf(text, sizeof(text), "%s failed: HRESULT 0x%08lx", what,
                  static_cast<unsigned long>(hr));
    throw std::runtime_error(text);
}

// Owns one COM reference.
template <typename T>
class Com {
public:
    Com() = default;
    Com(const Com&) = delete;
    Com& operator=(const Com&) = delete;
    ~Com() {
        if (p_ != nullptr) p_->Release();
    }
    T* operator->() const { return p_; }
    T* Get() const { return p_; }
    void** Out() { return reinterpret_cast<void**>(&p_); }

private:
    T* p_ = nullptr;
};

constexpr uint32_t kWidth = 64, kHeight = 40;
constexpr double kNear = 0.1, kFar = 100.0;

D3D12_HEAP_PROPERTIES Heap(D3D12_HEAP_TYPE type) {
    D3D12_HEAP_PROPERTIES properties = {};
    properties.Type = type;
    return properties;
}

void MakeBuffer(ID3D12Device* device, D3D12_HEAP_TYPE type, uint64_t bytes,
                D3D12_RESOURCE_STATES state, Com<ID3D12Resource>* buffer,
                bool unorderedAccess = false) {
    D3D12_RESOURCE_DESC desc = {};
    desc.Dimension = D3D12_RESOURCE_DIMENSION_BUFFER;
    desc.Width = bytes;
    desc.Height = 1;
    desc.DepthOrArraySize = 1;
    desc.MipLevels = 1;
    desc.SampleDesc.Count = 1;
    desc.Layout = D3D12_TEXTURE_LAYOUT_ROW_MAJOR;
    desc.Flags =
        unorderedAccess ? D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS : D3D12_RESOURCE_FLAG_NONE;
    const D3D12_HEAP_PROPERTIES heap = Heap(type);
    Check(device->CreateCommittedResource(&heap, D3D12_HEAP_FLAG_NONE, &desc, state, nullptr,
                                          IID_ID3D12Resource, buffer->Out()),
          "CreateCommittedResource (buffer)");
}

struct Texture {
    Com<ID3D12Resource> resource;
    uint32_t width = 0, height = 0, layers = 1;
    D3D12_RESOURCE_STATES state = D3D12_RESOURCE_STATE_COPY_DEST;
    // Rows 256-byte aligned, layers 512-byte aligned, as a placed footprint needs.
    uint32_t RowPitch() const { return (width * 4 + 255) / 256 * 256; }
    uint64_t LayerBytes() const { return (uint64_t{RowPitch()} * height + 511) / 512 * 512; }
};

// Every texture here is R32_FLOAT: the depth, and the targets with FP32 depth storage.
void MakeTexture(ID3D12Device* device, uint32_t width, uint32_t height, uint32_t layers,
                 Texture* t) {
    t->width = width;
    t->height = height;
    t->layers = layers;
    D3D12_RESOURCE_DESC desc = {};
    desc.Dimension = D3D12_RESOURCE_DIMENSION_TEXTURE2D;
    desc.Width = width;
    desc.Height = height;
    desc.DepthOrArraySize = static_cast<UINT16>(layers);
    desc.MipLevels = 1;
    desc.Format = DXGI_FORMAT_R32_FLOAT;
    desc.SampleDesc.Count = 1;
    desc.Flags = D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS;
    const D3D12_HEAP_PROPERTIES heap = Heap(D3D12_HEAP_TYPE_DEFAULT);
    Check(device->CreateCommittedResource(&heap, D3D12_HEAP_FLAG_NONE, &desc, t->state, nullptr,
                                          IID_ID3D12Resource, t->resource.Out()),
          "CreateCommittedResource (texture)");
}

void Transition(ID3D12GraphicsCommandList* list, Texture& t, D3D12_RESOURCE_STATES to) {
    if (t.state == to) return;
    D3D12_RESOURCE_BARRIER barrier = {};
    barrier.Type = D3D12_RESOURCE_BARRIER_TYPE_TRANSITION;
    barrier.Transition.pResource = t.resource.Get();
    barrier.Transition.Subresource = D3D12_RESOURCE_BARRIER_ALL_SUBRESOURCES;
    barrier.Transition.StateBefore = t.state;
    barrier.Transition.StateAfter = to;
    list->ResourceBarrier(1, &barrier);
    t.state = to;
}

void CopyLayer(ID3D12GraphicsCommandList* list, Texture& t, uint32_t layer, ID3D12Resource* linear,
               uint64_t offset, bool toTexture) {
    D3D12_TEXTURE_COPY_LOCATION buffer = {}, texture = {};
    buffer.pResource = linear;
    buffer.Type = D3D12_TEXTURE_COPY_TYPE_PLACED_FOOTPRINT;
    buffer.PlacedFootprint.Offset = offset;
    buffer.PlacedFootprint.Footprint = {DXGI_FORMAT_R32_FLOAT, t.width, t.height, 1, t.RowPitch()};
    texture.pResource = t.resource.Get();
    texture.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
    texture.SubresourceIndex = layer;
    if (toTexture) {
        list->CopyTextureRegion(&texture, 0, 0, 0, &buffer, nullptr);
    } else {
        list->CopyTextureRegion(&buffer, 0, 0, 0, &texture, nullptr);
    }
}

D3D12_DESCRIPTOR_RANGE_TYPE RangeTypeOf(core::SlotAccess access) {
    switch (access) {
        case core::SlotAccess::UniformBuffer:
            return D3D12_DESCRIPTOR_RANGE_TYPE_CBV;
        case core::SlotAccess::Sampled:
            return D3D12_DESCRIPTOR_RANGE_TYPE_SRV;
        case core::SlotAccess::StorageImage:
        case core::SlotAccess::StorageBuffer:
            break;
    }
    return D3D12_DESCRIPTOR_RANGE_TYPE_UAV;
}

// One descriptor table over every slot of the core's slot table (register = slot, as spirv-cross
// numbers them), and a point clamp-to-edge static sampler beside each sampled slot.
void MakeRootSignature(ID3D12Device* device, Com<ID3D12RootSignature>* signature) {
    std::vector<D3D12_DESCRIPTOR_RANGE> ranges;
    std::vector<D3D12_STATIC_SAMPLER_DESC> samplers;
    for (uint32_t slot = 0; slot < core::kSlotCount; ++slot) {
        const D3D12_DESCRIPTOR_RANGE_TYPE type = RangeTypeOf(core::Slot(slot).access);
        if (!ranges.empty() && ranges.back().RangeType == type) {
            ++ranges.back().NumDescriptors;
        } else {
            ranges.push_back({type, 1, slot, 0, slot});
        }
        if (core::Slot(slot).access == core::SlotAccess::Sampled) {
            D3D12_STATIC_SAMPLER_DESC s = {};
            s.Filter = D3D12_FILTER_MIN_MAG_MIP_POINT;
            s.AddressU = s.AddressV = s.AddressW = D3D12_TEXTURE_ADDRESS_MODE_CLAMP;
            s.ComparisonFunc = D3D12_COMPARISON_FUNC_NEVER;
            s.MaxLOD = D3D12_FLOAT32_MAX;
            s.ShaderRegister = slot;
            s.ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
            samplers.push_back(s);
        }
    }
    D3D12_ROOT_PARAMETER table = {};
    table.ParameterType = D3D12_ROOT_PARAMETER_TYPE_DESCRIPTOR_TABLE;
    table.DescriptorTable.NumDescriptorRanges = static_cast<UINT>(ranges.size());
    table.DescriptorTable.pDescriptorRanges = ranges.data();
    table.ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
    D3D12_ROOT_SIGNATURE_DESC desc = {};
    desc.NumParameters = 1;
    desc.pParameters = &table;
    desc.NumStaticSamplers = static_cast<UINT>(samplers.size());
    desc.pStaticSamplers = samplers.data();
    Com<ID3DBlob> blob, error;
    Check(D3D12SerializeRootSignature(&desc, D3D_ROOT_SIGNATURE_VERSION_1,
                                      reinterpret_cast<ID3DBlob**>(blob.Out()),
                                      reinterpret_cast<ID3DBlob**>(error.Out())),
          "D3D12SerializeRootSignature");
    Check(device->CreateRootSignature(0, blob->GetBufferPointer(), blob->GetBufferSize(),
                                      IID_ID3D12RootSignature, signature->Out()),
          "CreateRootSignature");
}

// A D3D perspective projection (clip = P * (x, y, z, 1), depth 0 at the near plane).
Projection D3DPerspective() {
    Projection p;
    const double yScale = 1.0 / std::tan(0.5 * 60.0 * 3.14159265358979 / 180.0);
    const double xScale = yScale * kHeight / kWidth;
    const double q = kFar / (kFar - kNear);
    const double rows[16] = {xScale, 0, 0, 0, 0, yScale, 0, 0, 0, 0, q, -q * kNear, 0, 0, 1, 0};
    for (int i = 0; i < 16; ++i)
        p.matrix.m[i] = static_cast<float>(rows[i]);
    p.matrix.layout = MatrixLayout::RowMajor;
    p.clipDepthRange = ClipDepthRange::ZeroToOne;
    p.ndcYAtFirstRow = NdcYAtFirstRow::PlusOne;
    return p;
}

// A plane slanted in depth from 0.5 m to 40 m across the image, and sky (depth 1) in the top rows.
std::vector<float> HardwareDepths() {
    std::vector<float> depths(size_t{kWidth} * kHeight);
    const double q = kFar / (kFar - kNear);
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            const double z = 0.5 + 39.5 * (x + 0.5 * y) / (kWidth + 0.5 * kHeight);
            depths[size_t{y} * kWidth + x] = y < 3 ? 1.0f : static_cast<float>(q - q * kNear / z);
        }
    }
    return depths;
}

// The worst relative difference and the texels where only one side is sky.
struct Agreement {
    double worst = 0.0;
    size_t skyMismatches = 0, sky = 0, count = 0;
};

void Compare(float gpu, double cpu, Agreement* a) {
    const bool gpuSky = !(gpu < 1e30f), cpuSky = reference::IsSky(cpu);
    ++a->count;
    if (gpuSky != cpuSky) {
        ++a->skyMismatches;
    } else if (cpuSky) {
        ++a->sky;
    } else {
        a->worst = std::max(a->worst, std::abs(gpu - cpu) / cpu);
    }
}

bool Report(const char* what, const Agreement& a) {
    const bool ok = a.count > 0 && a.skyMismatches == 0 && a.worst < 2e-4 && a.sky > 0;
    std::printf("%s %-10s %zu texels (%zu sky): max relative diff %.2e, sky mismatches %zu\n",
                ok ? "ok  " : "FAIL", what, a.count, a.sky, a.worst, a.skyMismatches);
    return ok;
}

int Run() {
    // The frame, planned and filled by the core as a D3D backend does.
    core::FrameDesc frame;
    frame.depth.projection = D3DPerspective();
    frame.depthTexture = {kWidth, kHeight, 1};
    frame.outputTexture = {kWidth, kHeight, 1};
    Parameters parameters;
    parameters.depthStorage = DepthStorage::FP32;
    core::FrameSetup setup;
    const Result prepared = core::PrepareFrame(frame, parameters, &setup);
    if (!prepared.Ok()) throw std::runtime_error(std::string("PrepareFrame: ") + prepared.detail);
    const core::PassPlan& plan = setup.plan;
    const core::PlannedPass& pass = plan.passes[0];
    if (plan.count == 0 || pass.kind != core::PassKind::LinearizeDepth)
        throw std::runtime_error("the plan does not start with LinearizeDepth");
    const core::TargetLayout layout = core::BuildTargetLayout(plan);
    shader::HBAOFrameConstants constants;
    core::BuildFrameConstants(setup, frame.output, &constants);

    char variant[core::kVariantNameSize];
    core::ShaderVariantName(core::ShaderFor(pass.kind), "rgba32f", false, false, variant);
    const dxbc::DxbcShader* shader =
        dxbc::FindDxbc(variant, core::PassSwitchValues(plan.features, pass).values);
    if (shader == nullptr) throw std::runtime_error(std::string("no DXBC for ") + variant);
    std::printf("LinearizeDepth: DXBC %s, %zu bytes; %u x %u x %u groups\n", shader->variant,
                shader->size, pass.groups[0], pass.groups[1], pass.groups[2]);

    Com<ID3D12Device> device;
    Check(D3D12CreateDevice(nullptr, D3D_FEATURE_LEVEL_11_0, IID_ID3D12Device, device.Out()),
          "D3D12CreateDevice");
    D3D12_COMMAND_QUEUE_DESC queueDesc = {};
    queueDesc.Type = D3D12_COMMAND_LIST_TYPE_DIRECT;
    Com<ID3D12CommandQueue> queue;
    Check(device->CreateCommandQueue(&queueDesc, IID_ID3D12CommandQueue, queue.Out()),
          "CreateCommandQueue");
    Com<ID3D12CommandAllocator> allocator;
    Check(device->CreateCommandAllocator(D3D12_COMMAND_LIST_TYPE_DIRECT, IID_ID3D12CommandAllocator,
                                         allocator.Out()),
          "CreateCommandAllocator");
    Com<ID3D12RootSignature> signature;
    MakeRootSignature(device.Get(), &signature);
    D3D12_COMPUTE_PIPELINE_STATE_DESC pipelineDesc = {};
    pipelineDesc.pRootSignature = signature.Get();
    pipelineDesc.CS = {shader->code, shader->size};
    Com<ID3D12PipelineState> pipeline;
    Check(
        device->CreateComputePipelineState(&pipelineDesc, IID_ID3D12PipelineState, pipeline.Out()),
        "CreateComputePipelineState");
    Com<ID3D12GraphicsCommandList> list;
    Check(device->CreateCommandList(0, D3D12_COMMAND_LIST_TYPE_DIRECT, allocator.Get(),
                                    pipeline.Get(), IID_ID3D12GraphicsCommandList, list.Out()),
          "CreateCommandList");

    // The depth, the pass's targets, a stand-in for every declared slot it does not use, the
    // tile buffer (nearest keys reset high, farthest low) and the constants.
    Texture depth, standInSampled, standInStorage;
    MakeTexture(device.Get(), kWidth, kHeight, 1, &depth);
    MakeTexture(device.Get(), 1, 1, 1, &standInSampled);
    MakeTexture(device.Get(), 1, 1, 1, &standInStorage);
    // The targets in R32F, which with FP32 depth storage are the depths LinearizeDepth writes;
    // the later passes' targets are not made (binding one fails below).
    std::vector<Texture> targets(layout.count);
    for (uint32_t i = 0; i < layout.count; ++i) {
        const core::InternalTarget& t = layout.targets[i];
        if (t.format == core::TargetFormat::R32F)
            MakeTexture(device.Get(), t.width, t.height, t.layers, &targets[i]);
    }
    const std::vector<float> depths = HardwareDepths();
    Com<ID3D12Resource> upload;
    MakeBuffer(device.Get(), D3D12_HEAP_TYPE_UPLOAD, depth.LayerBytes(),
               D3D12_RESOURCE_STATE_GENERIC_READ, &upload);
    uint8_t* mapped = nullptr;
    Check(upload->Map(0, nullptr, reinterpret_cast<void**>(&mapped)), "Map (upload)");
    for (uint32_t y = 0; y < kHeight; ++y)
        std::memcpy(mapped + size_t{y} * depth.RowPitch(), &depths[size_t{y} * kWidth], kWidth * 4);
    upload->Unmap(0, nullptr);
    CopyLayer(list.Get(), depth, 0, upload.Get(), 0, true);

    const uint32_t tileWords = std::max(2 * plan.tileCount, 1u);
    std::vector<uint32_t> tileReset(tileWords, 0u);
    std::fill(tileReset.begin(), tileReset.begin() + plan.tileCount, 0xffffffffu);
    Com<ID3D12Resource> tiles, tileUpload, constantBuffer;
    MakeBuffer(device.Get(), D3D12_HEAP_TYPE_DEFAULT, 4ull * tileWords,
               D3D12_RESOURCE_STATE_COPY_DEST, &tiles, true);
    MakeBuffer(device.Get(), D3D12_HEAP_TYPE_UPLOAD, 4ull * tileWords,
               D3D12_RESOURCE_STATE_GENERIC_READ, &tileUpload);
    Check(tileUpload->Map(0, nullptr, reinterpret_cast<void**>(&mapped)), "Map (tiles)");
    std::memcpy(mapped, tileReset.data(), 4ull * tileWords);
    tileUpload->Unmap(0, nullptr);
    list->CopyBufferRegion(tiles.Get(), 0, tileUpload.Get(), 0, 4ull * tileWords);
    D3D12_RESOURCE_BARRIER toUnordered = {};
    toUnordered.Type = D3D12_RESOURCE_BARRIER_TYPE_TRANSITION;
    toUnordered.Transition.pResource = tiles.Get();
    toUnordered.Transition.Subresource = D3D12_RESOURCE_BARRIER_ALL_SUBRESOURCES;
    toUnordered.Transition.StateBefore = D3D12_RESOURCE_STATE_COPY_DEST;
    toUnordered.Transition.StateAfter = D3D12_RESOURCE_STATE_UNORDERED_ACCESS;
    list->ResourceBarrier(1, &toUnordered);

    const uint64_t constantBytes = (sizeof(constants) + 255) / 256 * 256;
    MakeBuffer(device.Get(), D3D12_HEAP_TYPE_UPLOAD, constantBytes,
               D3D12_RESOURCE_STATE_GENERIC_READ, &constantBuffer);
    Check(constantBuffer->Map(0, nullptr, reinterpret_cast<void**>(&mapped)), "Map (constants)");
    std::memcpy(mapped, &constants, sizeof(constants));
    constantBuffer->Unmap(0, nullptr);

    D3D12_DESCRIPTOR_HEAP_DESC heapDesc = {};
    heapDesc.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    heapDesc.NumDescriptors = core::kSlotCount;
    heapDesc.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
    Com<ID3D12DescriptorHeap> heap;
    Check(device->CreateDescriptorHeap(&heapDesc, IID_ID3D12DescriptorHeap, heap.Out()),
          "CreateDescriptorHeap");
    const UINT increment =
        device->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
    const auto handle = [&](uint32_t slot) {
        D3D12_CPU_DESCRIPTOR_HANDLE h = heap->GetCPUDescriptorHandleForHeapStart();
        h.ptr += SIZE_T{slot} * increment;
        return h;
    };
    const auto bindTexture = [&](uint32_t slot, Texture& t) {
        const bool array = core::Slot(slot).shape == core::SlotShape::Array2D;
        if (core::Slot(slot).access == core::SlotAccess::Sampled) {
            D3D12_SHADER_RESOURCE_VIEW_DESC view = {};
            view.Format = DXGI_FORMAT_R32_FLOAT;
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
            Transition(list.Get(), t, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
        } else {
            D3D12_UNORDERED_ACCESS_VIEW_DESC view = {};
            view.Format = DXGI_FORMAT_R32_FLOAT;
            view.ViewDimension =
                array ? D3D12_UAV_DIMENSION_TEXTURE2DARRAY : D3D12_UAV_DIMENSION_TEXTURE2D;
            if (array) view.Texture2DArray.ArraySize = t.layers;
            device->CreateUnorderedAccessView(t.resource.Get(), nullptr, &view, handle(slot));
            Transition(list.Get(), t, D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
        }
    };
    const auto bindTiles = [&](uint32_t slot) {
        D3D12_UNORDERED_ACCESS_VIEW_DESC view = {};
        view.ViewDimension = D3D12_UAV_DIMENSION_BUFFER;
        view.Buffer.NumElements = tileWords;
        view.Buffer.StructureByteStride = 4;  // RWStructuredBuffer<uint> (fixup_hlsl.py)
        device->CreateUnorderedAccessView(tiles.Get(), nullptr, &view, handle(slot));
    };
    // A slot the shader declares but the pass does not use still holds a valid descriptor.
    const auto bindStandIn = [&](uint32_t slot) {
        const core::SlotAccess access = core::Slot(slot).access;
        if (access == core::SlotAccess::StorageBuffer) {
            bindTiles(slot);
        } else if (access == core::SlotAccess::Sampled) {
            bindTexture(slot, standInSampled);
        } else if (access == core::SlotAccess::StorageImage) {
            bindTexture(slot, standInStorage);
        }
    };
    for (uint32_t slot = 0; slot < core::kSlotCount; ++slot)
        bindStandIn(slot);
    const core::PassBindingList bindings = core::ResolveBindings(plan, layout, pass, false);
    for (uint32_t i = 0; i < bindings.count; ++i) {
        const core::PassBinding& b = bindings.bindings[i];
        switch (b.resource) {
            case core::Resource::Constants: {
                D3D12_CONSTANT_BUFFER_VIEW_DESC view = {constantBuffer->GetGPUVirtualAddress(),
                                                        static_cast<UINT>(constantBytes)};
                device->CreateConstantBufferView(&view, handle(b.slot));
                break;
            }
            case core::Resource::InputDepth:
                bindTexture(b.slot, depth);
                break;
            case core::Resource::Target: {
                const core::InternalTarget* t = layout.Find(b.target);
                if (t == nullptr || targets[size_t(t - layout.targets)].resource.Get() == nullptr)
                    throw std::runtime_error(std::string("LinearizeDepth binds the target ") +
                                             core::TargetName(b.target));
                bindTexture(b.slot, targets[size_t(t - layout.targets)]);
                break;
            }
            case core::Resource::Tiles:
                bindTiles(b.slot);
                break;
            case core::Resource::StandIn:
                bindStandIn(b.slot);
                break;
            default:
                throw std::runtime_error(std::string("LinearizeDepth binds ") +
                                         core::ResourceName(b.resource));
        }
    }
    list->SetComputeRootSignature(signature.Get());
    ID3D12DescriptorHeap* heaps[] = {heap.Get()};
    list->SetDescriptorHeaps(1, heaps);
    list->SetComputeRootDescriptorTable(0, heap->GetGPUDescriptorHandleForHeapStart());
    list->Dispatch(pass.groups[0], pass.groups[1], pass.groups[2]);

    // Every layer of both targets back, in one readback buffer.
    const core::InternalTarget* viewDepth = layout.Find(core::TargetId::ViewDepth);
    const core::InternalTarget* sliceDepth = layout.Find(core::TargetId::SliceDepth);
    if (viewDepth == nullptr || sliceDepth == nullptr)
        throw std::runtime_error("the layout has no ViewDepth or SliceDepth");
    Texture& view = targets[size_t(viewDepth - layout.targets)];
    Texture& slices = targets[size_t(sliceDepth - layout.targets)];
    const uint64_t sliceOffset = view.LayerBytes();
    Com<ID3D12Resource> readback;
    MakeBuffer(device.Get(), D3D12_HEAP_TYPE_READBACK, sliceOffset + 16 * slices.LayerBytes(),
               D3D12_RESOURCE_STATE_COPY_DEST, &readback);
    Transition(list.Get(), view, D3D12_RESOURCE_STATE_COPY_SOURCE);
    Transition(list.Get(), slices, D3D12_RESOURCE_STATE_COPY_SOURCE);
    CopyLayer(list.Get(), view, 0, readback.Get(), 0, false);
    for (uint32_t s = 0; s < 16; ++s)
        CopyLayer(list.Get(), slices, s, readback.Get(), sliceOffset + s * slices.LayerBytes(),
                  false);
    Check(list->Close(), "Close");
    ID3D12CommandList* lists[] = {list.Get()};
    queue->ExecuteCommandLists(1, lists);
    Com<ID3D12Fence> fence;
    Check(device->CreateFence(0, D3D12_FENCE_FLAG_NONE, IID_ID3D12Fence, fence.Out()),
          "CreateFence");
    Check(queue->Signal(fence.Get(), 1), "Signal");
    const HANDLE event = CreateEventW(nullptr, FALSE, FALSE, nullptr);
    if (event == nullptr) throw std::runtime_error("CreateEventW failed");
    const HRESULT set = fence->SetEventOnCompletion(1, event);
    const DWORD waited = SUCCEEDED(set) ? WaitForSingleObject(event, 60000) : WAIT_FAILED;
    CloseHandle(event);
    Check(set, "SetEventOnCompletion");
    if (waited != WAIT_OBJECT_0) throw std::runtime_error("the GPU did not finish in 60 s");

    // The reference of the same pass from the same setup and depths.
    reference::Image<float> depthImage(kWidth, kHeight);
    depthImage.texels = depths;
    const reference::Image<double> cpuView =
        reference::LinearizeDepth(setup, DepthType::HardwareDepths, depthImage);
    const reference::SliceImages<double> cpuSlices = reference::DeinterleaveDepth(setup, cpuView);

    Check(readback->Map(0, nullptr, reinterpret_cast<void**>(&mapped)), "Map (readback)");
    const auto at = [&](uint64_t offset, const Texture& t, uint32_t x, uint32_t y) {
        float v;
        std::memcpy(&v, mapped + offset + uint64_t{y} * t.RowPitch() + 4ull * x, 4);
        return v;
    };
    Agreement viewAgreement, sliceAgreement;
    for (uint32_t y = 0; y < kHeight; ++y)
        for (uint32_t x = 0; x < kWidth; ++x)
            Compare(at(0, view, x, y), cpuView.At(x, y), &viewAgreement);
    for (uint32_t s = 0; s < 16; ++s)
        for (uint32_t y = 0; y < slices.height; ++y)
            for (uint32_t x = 0; x < slices.width; ++x)
                Compare(at(sliceOffset + s * slices.LayerBytes(), slices, x, y),
                        cpuSlices.At(s, x, y), &sliceAgreement);
    D3D12_RANGE nothingWritten = {0, 0};
    readback->Unmap(0, &nothingWritten);
    const bool viewOk = Report("ViewDepth", viewAgreement);
    const bool slicesOk = Report("SliceDepth", sliceAgreement);
    return viewOk && slicesOk ? 0 : 1;
}

}  // namespace

int main() {
    try {
        return Run();
    } catch (const std::exception& e) {
        std::printf("FAIL %s\n", e.what());
        return 1;
    }
}
