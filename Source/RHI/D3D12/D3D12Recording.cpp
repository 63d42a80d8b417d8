// RenderAO on D3D12: the arguments are checked against what their resources say; the core
// validates the frame and plans it; everything the plan needs is made before the first command,
// so a failure records nothing; then each pass is recorded with its table of the core's slots,
// written into this call's part of the lent descriptor range. Per-call constants, descriptors and
// timestamps each have a slot per call in flight, so several views per frame and several frames
// in flight never overwrite each other.
#include <cstring>

#include "Core/FrameConstants.h"
#include "Core/ResultBuilder.h"
#include "HBAOShared.h"
#include "RHI/D3D12/D3D12ContextImpl.h"
#include "RHI/D3D12/D3D12Conversions.h"

namespace hbao::d3d12 {

using core::Fail;
using core::PassKind;
using core::Success;

namespace {

constexpr D3D12_RESOURCE_STATES kComputeRead = D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE;

D3D12_RESOURCE_BARRIER Transition(ID3D12Resource* resource, D3D12_RESOURCE_STATES from,
                                  D3D12_RESOURCE_STATES to) {
    D3D12_RESOURCE_BARRIER b{};
    b.Type = D3D12_RESOURCE_BARRIER_TYPE_TRANSITION;
    b.Transition.pResource = resource;
    b.Transition.Subresource = D3D12_RESOURCE_BARRIER_ALL_SUBRESOURCES;
    b.Transition.StateBefore = from;
    b.Transition.StateAfter = to;
    return b;
}

ApplicationResources ResourcesOf(const core::PassPlan& plan, const InputData& input,
                                 const OutputData& output, bool composite) {
    ApplicationResources a;
    a.Add(output.target.resource, static_cast<D3D12_RESOURCE_STATES>(output.target.state),
          composite ? D3D12_RESOURCE_STATE_RENDER_TARGET : D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
    // An input is read in NON_PIXEL_SHADER_RESOURCE alone, even from a state that already
    // allows the read (DEPTH_READ | NON_PIXEL_SHADER_RESOURCE): vkd3d gives such combinations a
    // Vulkan layout its shader resource views do not expect, and a barrier to a subset of the
    // states is valid D3D12 everywhere.
    const auto read = [&a](const Texture& t) {
        a.Add(t.resource, static_cast<D3D12_RESOURCE_STATES>(t.state), kComputeRead);
    };
    const bool readsDepth = plan.Contains(PassKind::LinearizeDepth);
    if (readsDepth) read(input.depthTexture);
    if (readsDepth && plan.features.dualLayer && input.secondDepthTexture.resource != nullptr)
        read(input.secondDepthTexture);
    if (plan.features.inputNormals) read(input.normalTexture);
    return a;
}

}  // namespace

Result ContextImpl::RenderAO(ID3D12GraphicsCommandList* commandList, const InputData& input,
                             const Parameters& parameters, const OutputData& output) {
    CallResources call;
    Result r = CheckArguments(commandList, input, output, &call);
    if (!r) return r;
    core::FrameSetup setup;
    r = core::PrepareFrame(ToFrameDesc(input, output, Capabilities(!call.composite)), parameters,
                           &setup);
    if (!r) return r;
    const core::PassPlan& plan = setup.plan;
    call.setup = &setup;
    call.input = &input;
    call.output = &output;
    call.composite = plan.Contains(PassKind::Composite);
    if (call.composite) {
        if (commandList->GetType() != D3D12_COMMAND_LIST_TYPE_DIRECT) {
            return Fail(Status::UnsupportedTextureFormat,
                        "commandList is a COMPUTE list, but the output needs the graphics "
                        "composite (a custom blend, a multisampled output or one the compute "
                        "passes cannot write): record into a DIRECT list");
        }
        r = PrepareComposite(output, &call);
        if (!r) return r;
    }
    call.application = ResourcesOf(plan, input, output, call.composite);
    r = FindOrCreateTargets(core::BuildTargetLayout(plan), plan.tileCount, &call.targets);
    if (!r) return r;
    r = PreparePipelines(call);
    if (!r) return r;

    call.call = statistics_.renderCalls++;
    const uint32_t ringSlot = static_cast<uint32_t>(call.call % info_.maxCallsInFlight);
    call.constants = constants_->GetGPUVirtualAddress() + ringSlot * constantsStride_;
    call.firstDescriptor = ringSlot * core::PassPlan::kMaxPasses * core::kSlotCount;
    coverage_.Begin(call.call, setup, coverageMapped_);
    core::BuildFrameConstants(setup, output.desc,
                              reinterpret_cast<shader::HBAOFrameConstants*>(
                                  constantsMapped_ + ringSlot * constantsStride_));
    targets_.CollectRetired(statistics_.renderCalls,
                            [this](TargetSet& set) { DestroyTargets(set); });
    targets_.MarkUsed(call.targets, call.call);

    RecordEntry(commandList, call);
    for (uint32_t i = 0; i < plan.count; ++i)
        RecordPass(commandList, call, i);
    RecordExit(commandList, call);
    return Success();
}

Result ContextImpl::CheckTexture(const Texture& texture, const char* field, Status sizeStatus,
                                 Status samplesStatus, ResourceFacts* facts) const {
    facts->desc = texture.resource->GetDesc();
    facts->declared = static_cast<D3D12_RESOURCE_STATES>(texture.state);
    const D3D12_RESOURCE_DESC& d = facts->desc;
    if (d.Dimension != D3D12_RESOURCE_DIMENSION_TEXTURE2D) {
        return Fail(Status::UnsupportedTextureFormat,
                    "input.%s.resource is not a 2D texture (D3D12_RESOURCE_DIMENSION %d)", field,
                    static_cast<int>(d.Dimension));
    }
    if (d.Width < texture.info.width || d.Height < texture.info.height) {
        return Fail(sizeStatus, "input.%s.info says %ux%u, but the resource is %llux%u", field,
                    texture.info.width, texture.info.height,
                    static_cast<unsigned long long>(d.Width), d.Height);
    }
    if (d.SampleDesc.Count != texture.info.sampleCount) {
        return Fail(samplesStatus, "input.%s.info says %u sample(s), but the resource has %u",
                    field, texture.info.sampleCount, d.SampleDesc.Count);
    }
    if ((d.Flags & D3D12_RESOURCE_FLAG_DENY_SHADER_RESOURCE) != 0) {
        return Fail(Status::UnsupportedTextureFormat,
                    "input.%s.resource has D3D12_RESOURCE_FLAG_DENY_SHADER_RESOURCE", field);
    }
    if (texture.shaderResourceView.ptr == 0) {
        if (dxgi::ReadableViewFormat(d.Format) == DXGI_FORMAT_UNKNOWN) {
            return Fail(Status::UnsupportedTextureFormat,
                        "input.%s.resource has DXGI_FORMAT %d, which the context cannot view as "
                        "float by itself: give input.%s.shaderResourceView",
                        field, static_cast<int>(d.Format), field);
        }
        if (d.DepthOrArraySize != 1) {
            return Fail(Status::UnsupportedTextureFormat,
                        "input.%s.resource is an array of %u layers: give "
                        "input.%s.shaderResourceView of the layer to read",
                        field, d.DepthOrArraySize, field);
        }
    }
    if (!IsValidResourceState(texture.state)) {
        return Fail(Status::InvalidImageLayout,
                    "input.%s.state = 0x%x: not a D3D12_RESOURCE_STATES a resource can be in (a "
                    "write state combined with another)",
                    field, texture.state);
    }
    return Success();
}

bool ContextImpl::ComputeWritesOutput(const ResourceFacts& output, DXGI_FORMAT* uavFormat) const {
    const int index = dxgi::OutputFormatIndex(output.desc.Format);
    *uavFormat = dxgi::OutputUavFormat(index);
    return index >= 0 && typedUavLoads_[index] && output.desc.SampleDesc.Count == 1 &&
           (output.desc.Flags & D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS) != 0;
}

Result ContextImpl::CheckArguments(ID3D12GraphicsCommandList* commandList, const InputData& input,
                                   const OutputData& output, CallResources* call) const {
    if (commandList == nullptr) return Fail(Status::NullArgument, "commandList is null");
    const D3D12_COMMAND_LIST_TYPE type = commandList->GetType();
    if (type != D3D12_COMMAND_LIST_TYPE_DIRECT && type != D3D12_COMMAND_LIST_TYPE_COMPUTE) {
        return Fail(Status::NullArgument,
                    "commandList is of D3D12_COMMAND_LIST_TYPE %d: a DIRECT or COMPUTE list is "
                    "needed",
                    static_cast<int>(type));
    }
    if (input.depthTexture.resource == nullptr)
        return Fail(Status::NullArgument, "input.depthTexture.resource is null");
    if (input.normals.enable && input.normalTexture.resource == nullptr) {
        return Fail(Status::NullArgument,
                    "input.normalTexture.resource is null, but input.normals.enable is set");
    }
    if (output.target.resource == nullptr)
        return Fail(Status::NullArgument, "output.target.resource is null");
    Result r =
        CheckTexture(input.depthTexture, "depthTexture", Status::InvalidDepthTextureResolution,
                     Status::InvalidDepthTextureSampleCount, &call->depth);
    if (!r) return r;
    if (input.secondDepthTexture.resource != nullptr) {
        r = CheckTexture(input.secondDepthTexture, "secondDepthTexture",
                         Status::InvalidSecondDepthTextureResolution,
                         Status::InvalidSecondDepthTextureSampleCount, &call->secondDepth);
        if (!r) return r;
    }
    if (input.normals.enable) {
        r = CheckTexture(input.normalTexture, "normalTexture",
                         Status::InvalidNormalTextureResolution,
                         Status::InvalidNormalTextureSampleCount, &call->normals);
        if (!r) return r;
    }
    const Texture* inputs[] = {&input.depthTexture, &input.secondDepthTexture,
                               &input.normalTexture};
    const char* names[] = {"depthTexture", "secondDepthTexture", "normalTexture"};
    for (int i = 0; i < 3; ++i) {
        if (inputs[i]->resource == output.target.resource) {
            return Fail(Status::OutputAliasesInput,
                        "output.target.resource is also input.%s.resource: the call would write "
                        "a resource it reads",
                        names[i]);
        }
    }
    ResourceFacts& target = call->target;
    target.desc = output.target.resource->GetDesc();
    target.declared = static_cast<D3D12_RESOURCE_STATES>(output.target.state);
    if (target.desc.Dimension != D3D12_RESOURCE_DIMENSION_TEXTURE2D) {
        return Fail(Status::UnsupportedTextureFormat,
                    "output.target.resource is not a 2D texture (D3D12_RESOURCE_DIMENSION %d)",
                    static_cast<int>(target.desc.Dimension));
    }
    if (target.desc.Width < output.target.info.width ||
        target.desc.Height < output.target.info.height) {
        return Fail(Status::InvalidOutputTextureResolution,
                    "output.target.info says %ux%u, but the resource is %llux%u",
                    output.target.info.width, output.target.info.height,
                    static_cast<unsigned long long>(target.desc.Width), target.desc.Height);
    }
    if (target.desc.SampleDesc.Count != output.target.info.sampleCount) {
        return Fail(Status::InvalidOutputTextureSampleCount,
                    "output.target.info says %u sample(s), but the resource has %u",
                    output.target.info.sampleCount, target.desc.SampleDesc.Count);
    }
    if (!IsValidResourceState(output.target.state)) {
        return Fail(Status::InvalidImageLayout,
                    "output.target.state = 0x%x: not a D3D12_RESOURCE_STATES a resource can be in "
                    "(a write state combined with another)",
                    output.target.state);
    }
    call->composite = !ComputeWritesOutput(target, &call->outputUavFormat);
    return Success();
}

void ContextImpl::RecordTimestamp(ID3D12GraphicsCommandList* list, uint64_t call, PassKind kind) {
    if (queries_ == nullptr) return;
    list->EndQuery(queries_, D3D12_QUERY_TYPE_TIMESTAMP, timestamps_.AfterPass(call, kind));
}

// Entry: the application's resources move to the states the passes use them in; the buffers
// leave COMMON; the tile ranges restart; the lent heap and the root signature are bound.
void ContextImpl::RecordEntry(ID3D12GraphicsCommandList* list, const CallResources& call) {
    const core::PassPlan& plan = call.setup->plan;
    TargetSet& targets = call.targets->set;
    const ApplicationResources& app = call.application;
    D3D12_RESOURCE_BARRIER barriers[ApplicationResources::kMax + 2];
    UINT count = 0;
    for (uint32_t i = 0; i < app.count; ++i)
        if (app.declared[i] != app.used[i])
            barriers[count++] = Transition(app.resource[i], app.declared[i], app.used[i]);
    barriers[count++] = Transition(standInBuffer_, D3D12_RESOURCE_STATE_COMMON,
                                   D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
    if (targets.tiles != nullptr)
        barriers[count++] =
            Transition(targets.tiles, D3D12_RESOURCE_STATE_COMMON, D3D12_RESOURCE_STATE_COPY_DEST);
    list->ResourceBarrier(count, barriers);
    if (targets.tiles != nullptr) {
        list->CopyBufferRegion(targets.tiles, 0, targets.tileReset, 0, targets.tileBytes);
        const D3D12_RESOURCE_BARRIER toUav = Transition(
            targets.tiles, D3D12_RESOURCE_STATE_COPY_DEST, D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
        list->ResourceBarrier(1, &toUav);
    }
    if (queries_ != nullptr) {
        const uint32_t first = timestamps_.Begin(call.call);
        // This slot's previous call is finished (the calls-in-flight contract): its stamps can be
        // cleared, so that GetCallTimings sees which of this call's the GPU has resolved.
        std::memset(timestampsMapped_ + first, 0, (1 + plan.count) * sizeof(uint64_t));
        list->EndQuery(queries_, D3D12_QUERY_TYPE_TIMESTAMP, first);
        // As on Vulkan: lavapipe (under vkd3d too) takes a timestamp at its next flush and runs a
        // dispatch at once, so without a barrier here the start stamp came after LinearizeDepth
        // (0.01 ms for 6 ms of work at 640x360). A barrier is a flush there; on a GPU it waits
        // for nothing, the entry barriers having ordered everything before.
        D3D12_RESOURCE_BARRIER flush{};
        flush.Type = D3D12_RESOURCE_BARRIER_TYPE_UAV;
        flush.UAV.pResource = nullptr;
        list->ResourceBarrier(1, &flush);
    }
    ID3D12DescriptorHeap* heaps[] = {info_.shaderVisibleCbvSrvUav.heap};
    list->SetDescriptorHeaps(1, heaps);
    list->SetComputeRootSignature(rootSignature_);
}

void ContextImpl::WriteInputView(const Texture& texture, const ResourceFacts& facts,
                                 D3D12_CPU_DESCRIPTOR_HANDLE where) {
    if (texture.shaderResourceView.ptr != 0) {
        D3D12_CPU_DESCRIPTOR_HANDLE from{};
        from.ptr = texture.shaderResourceView.ptr;
        device_->CopyDescriptorsSimple(1, where, from, D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
        return;
    }
    D3D12_SHADER_RESOURCE_VIEW_DESC view{};
    view.Format = dxgi::ReadableViewFormat(facts.desc.Format);
    view.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    if (facts.desc.SampleDesc.Count > 1) {
        view.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2DMS;
    } else {
        view.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;
        view.Texture2D.MipLevels = 1;
    }
    device_->CreateShaderResourceView(texture.resource, &view, where);
}

// One slot's descriptor: the resource the core's table resolved, or a null view of the slot's
// type where the pass's shader declares the slot but this pass or variant does not use it.
void ContextImpl::WriteSlot(const CallResources& call, const core::PassBinding* binding,
                            uint32_t slot, D3D12_CPU_DESCRIPTOR_HANDLE where) {
    const core::SlotInfo& info = core::Slot(slot);
    const bool array = info.shape == core::SlotShape::Array2D;
    const auto textureView = [&](ID3D12Resource* resource, DXGI_FORMAT format, uint32_t layers) {
        if (info.access == core::SlotAccess::Sampled) {
            D3D12_SHADER_RESOURCE_VIEW_DESC view{};
            view.Format = format;
            view.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
            if (array) {
                view.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2DARRAY;
                view.Texture2DArray.MipLevels = 1;
                view.Texture2DArray.ArraySize = layers;
            } else {
                view.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;
                view.Texture2D.MipLevels = 1;
            }
            device_->CreateShaderResourceView(resource, &view, where);
        } else {
            D3D12_UNORDERED_ACCESS_VIEW_DESC view{};
            view.Format = format;
            if (array) {
                view.ViewDimension = D3D12_UAV_DIMENSION_TEXTURE2DARRAY;
                view.Texture2DArray.ArraySize = layers;
            } else {
                view.ViewDimension = D3D12_UAV_DIMENSION_TEXTURE2D;
            }
            device_->CreateUnorderedAccessView(resource, nullptr, &view, where);
        }
    };
    const auto bufferView = [&](ID3D12Resource* buffer, uint64_t bytes) {
        D3D12_UNORDERED_ACCESS_VIEW_DESC view{};
        view.Format = DXGI_FORMAT_UNKNOWN;
        view.ViewDimension = D3D12_UAV_DIMENSION_BUFFER;
        view.Buffer.NumElements = static_cast<UINT>(bytes / sizeof(uint32_t));
        view.Buffer.StructureByteStride =
            sizeof(uint32_t);  // StructuredBuffer<uint> (fixup_hlsl.py)
        device_->CreateUnorderedAccessView(buffer, nullptr, &view, where);
    };
    const auto standIn = [&]() {
        if (info.access == core::SlotAccess::StorageBuffer) {
            bufferView(standInBuffer_, 256);
        } else if (info.access == core::SlotAccess::UniformBuffer) {
            const D3D12_CONSTANT_BUFFER_VIEW_DESC view{call.constants,
                                                       static_cast<UINT>(constantsStride_)};
            device_->CreateConstantBufferView(&view, where);
        } else {
            textureView(nullptr,
                        info.shape == core::SlotShape::Output ? DXGI_FORMAT_R8G8B8A8_UNORM
                                                              : DXGI_FORMAT_R32_FLOAT,
                        1);
        }
    };
    if (binding == nullptr) {
        standIn();
        return;
    }
    TargetSet& targets = call.targets->set;
    switch (binding->resource) {
        case core::Resource::Constants:
        case core::Resource::StandIn:
            standIn();
            break;
        case core::Resource::InputDepth:
            WriteInputView(call.input->depthTexture, call.depth, where);
            break;
        case core::Resource::InputSecondDepth:
            WriteInputView(call.input->secondDepthTexture, call.secondDepth, where);
            break;
        case core::Resource::InputNormals:
            WriteInputView(call.input->normalTexture, call.normals, where);
            break;
        case core::Resource::Target: {
            TargetTexture* t = targets.Find(binding->target);
            textureView(t->resource, t->format, t->desc.layers);
            break;
        }
        case core::Resource::Output:
            // With the composite, the compute passes declare the output but never store to it.
            if (call.composite) {
                standIn();
            } else {
                textureView(call.output->target.resource, call.outputUavFormat, 1);
            }
            break;
        case core::Resource::Tiles:
            bufferView(targets.tiles, targets.tileBytes);
            break;
    }
}

D3D12_GPU_DESCRIPTOR_HANDLE ContextImpl::WriteTable(ID3D12GraphicsCommandList* list,
                                                    const CallResources& call, uint32_t index) {
    const core::PassPlan& plan = call.setup->plan;
    const core::PlannedPass& pass = plan.passes[index];
    TargetSet& targets = call.targets->set;
    const core::PassBindingList bindings = core::ResolveBindings(
        plan, call.targets->layout, pass, call.input->secondDepthTexture.resource != nullptr);
    const core::PassBinding* bySlot[core::kSlotCount] = {};
    D3D12_RESOURCE_BARRIER barriers[core::PassBindingList::kMaxBindings];
    UINT barrierCount = 0;
    for (uint32_t i = 0; i < bindings.count; ++i) {
        const core::PassBinding& b = bindings.bindings[i];
        bySlot[b.slot] = &b;
        if (b.resource != core::Resource::Target) continue;
        TargetTexture* t = targets.Find(b.target);
        const bool read = core::Slot(b.slot).access == core::SlotAccess::Sampled;
        const D3D12_RESOURCE_STATES needed = !read ? D3D12_RESOURCE_STATE_UNORDERED_ACCESS
                                             : pass.kind == PassKind::Composite
                                                 ? D3D12_RESOURCE_STATE_PIXEL_SHADER_RESOURCE
                                                 : kComputeRead;
        if (t->state != needed) {
            barriers[barrierCount++] = Transition(t->resource, t->state, needed);
            t->state = needed;
        }
    }
    if (barrierCount > 0) list->ResourceBarrier(barrierCount, barriers);
    const uint32_t first = call.firstDescriptor + index * core::kSlotCount;
    for (uint32_t slot = 0; slot < core::kSlotCount; ++slot) {
        D3D12_CPU_DESCRIPTOR_HANDLE where = lentCpu_;
        where.ptr += SIZE_T{first + slot} * descriptorSize_;
        WriteSlot(call, bySlot[slot], slot, where);
    }
    D3D12_GPU_DESCRIPTOR_HANDLE table = lentGpu_;
    table.ptr += UINT64{first} * descriptorSize_;
    return table;
}

void ContextImpl::RecordPass(ID3D12GraphicsCommandList* list, const CallResources& call,
                             uint32_t index) {
    const core::PlannedPass& pass = call.setup->plan.passes[index];
    const D3D12_GPU_DESCRIPTOR_HANDLE table = WriteTable(list, call, index);
    if (pass.kind == PassKind::Composite) {
        RecordComposite(list, call, table);
        RecordTimestamp(list, call.call, pass.kind);
        return;
    }
    list->SetPipelineState(call.pipelines[index]);
    list->SetComputeRootDescriptorTable(0, table);
    list->Dispatch(pass.groups[0], pass.groups[1], pass.groups[2]);
    RecordTimestamp(list, call.call, pass.kind);
    // The tile ranges are read and written as a UAV by several passes in turn; the targets'
    // transitions order the rest.
    D3D12_RESOURCE_BARRIER between{};
    between.Type = D3D12_RESOURCE_BARRIER_TYPE_UAV;
    between.UAV.pResource = nullptr;
    list->ResourceBarrier(1, &between);
}

// Exit: every target back in UNORDERED_ACCESS and every buffer in COMMON, where the next call
// finds them whichever order the command lists run in; the application's resources back in the
// states it declared; the timestamps resolved.
void ContextImpl::RecordExit(ID3D12GraphicsCommandList* list, const CallResources& call) {
    TargetSet& targets = call.targets->set;
    const ApplicationResources& app = call.application;
    D3D12_RESOURCE_BARRIER
    barriers[core::TargetLayout::kMaxTargets + ApplicationResources::kMax + 2];
    UINT count = 0;
    for (TargetTexture& t : targets.textures) {
        if (t.state != D3D12_RESOURCE_STATE_UNORDERED_ACCESS) {
            barriers[count++] =
                Transition(t.resource, t.state, D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
            t.state = D3D12_RESOURCE_STATE_UNORDERED_ACCESS;
        }
    }
    for (uint32_t i = 0; i < app.count; ++i)
        if (app.declared[i] != app.used[i])
            barriers[count++] = Transition(app.resource[i], app.used[i], app.declared[i]);
    barriers[count++] = Transition(standInBuffer_, D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
                                   D3D12_RESOURCE_STATE_COMMON);
    // A counting call's tile buffer goes to COMMON through COPY_SOURCE, its coverage counters
    // copied into the call's slot on the way.
    uint32_t firstWord = 0;
    const bool counts = targets.tiles != nullptr && coverage_.Find(call.call, &firstWord);
    if (targets.tiles != nullptr)
        barriers[count++] =
            Transition(targets.tiles, D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
                       counts ? D3D12_RESOURCE_STATE_COPY_SOURCE : D3D12_RESOURCE_STATE_COMMON);
    list->ResourceBarrier(count, barriers);
    if (counts) {
        list->CopyBufferRegion(coverageReadback_, uint64_t{firstWord} * sizeof(uint32_t),
                               targets.tiles, uint64_t{2} * targets.tileCount * sizeof(uint32_t),
                               core::CoverageRing::kWords * sizeof(uint32_t));
        const D3D12_RESOURCE_BARRIER toCommon = Transition(
            targets.tiles, D3D12_RESOURCE_STATE_COPY_SOURCE, D3D12_RESOURCE_STATE_COMMON);
        list->ResourceBarrier(1, &toCommon);
    }
    if (queries_ != nullptr) {
        uint32_t first = 0, stamps = 0;
        if (timestamps_.Find(call.call, &first, &stamps)) {
            list->ResolveQueryData(queries_, D3D12_QUERY_TYPE_TIMESTAMP, first, stamps,
                                   timestampReadback_, uint64_t{first} * sizeof(uint64_t));
        }
    }
}

}  // namespace hbao::d3d12
