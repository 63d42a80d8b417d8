#include "D3D12TestDevice.h"

#ifndef _WIN32
#include <unistd.h>
#endif

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <glm/gtc/packing.hpp>
#include <sstream>
#include <stdexcept>

#include "D3D12TestShaders.inc"

namespace hbao::testing {

void Check(HRESULT hr, const char* what) {
    if (SUCCEEDED(hr)) return;
    char text[160];
    std::snprintf(text, sizeof(text), "%s failed: HRESULT 0x%08x", what, static_cast<unsigned>(hr));
    throw std::runtime_error(text);
}

namespace {

#ifndef _WIN32
// Sets an environment variable for the lifetime of the object, then puts the old value back.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
        const char* old = std::getenv(name);
        had_ = old != nullptr;
        if (had_) old_ = old;
        setenv(name, value.c_str(), 1);
    }
    ~ScopedEnvironment() {
        if (had_) {
            setenv(name_, old_.c_str(), 1);
        } else {
            unsetenv(name_);
        }
    }

private:
    const char* name_;
    bool had_ = false;
    std::string old_;
};
#endif

}  // namespace

const char* D3D12TestDevice::Runtime() {
#ifdef _WIN32
    return "D3D12 (d3d12.dll)";
#else
    return "D3D12 on vkd3d (libvkd3d-utils)";
#endif
}

bool D3D12TestDevice::RuntimeValidates() {
#ifdef _WIN32
    return false;
#else
    return true;
#endif
}

FormatInfo FormatInfoOf(DXGI_FORMAT format) {
    switch (format) {
        case DXGI_FORMAT_R32_FLOAT:
        case DXGI_FORMAT_D32_FLOAT:
            return {format, 4, 1};
        case DXGI_FORMAT_R16_FLOAT:
            return {format, 2, 1};
        case DXGI_FORMAT_R32G32B32A32_FLOAT:
            return {format, 16, 4};
        case DXGI_FORMAT_R16G16_FLOAT:
            return {format, 4, 2};
        case DXGI_FORMAT_R32G32_FLOAT:
            return {format, 8, 2};
        case DXGI_FORMAT_R16G16B16A16_FLOAT:
            return {format, 8, 4};
        case DXGI_FORMAT_R8G8B8A8_UNORM:
            return {format, 4, 4};
        default:
            throw std::runtime_error("FormatInfoOf: a format the tests do not use");
    }
}

uint32_t RowPitchOf(const FormatInfo& format, uint32_t width) {
    const uint32_t a = D3D12_TEXTURE_DATA_PITCH_ALIGNMENT;
    return (width * format.bytesPerTexel + a - 1) / a * a;
}

uint32_t D3D12TestTexture::RowPitch() const {
    return RowPitchOf(format, width);
}

uint64_t D3D12TestTexture::LayerBytes() const {
    const uint64_t a = D3D12_TEXTURE_DATA_PLACEMENT_ALIGNMENT;
    return (uint64_t{RowPitch()} * height + a - 1) / a * a;
}

D3D12TestDevice::D3D12TestDevice(bool validation) {
    try {
#ifdef _WIN32
        // No validation layer to enable under d3d12.dll (RuntimeValidates).
        static_cast<void>(validation);
        Check(
            D3D12CreateDevice(nullptr, D3D_FEATURE_LEVEL_11_0, Iid<ID3D12Device>(), device_.Out()),
            "D3D12CreateDevice");
#else
        if (validation) {
            // The layer reads its settings when vkd3d creates the instance: the variables are
            // set for that call only, so that other Vulkan devices of the process keep theirs.
            char directory[] = "/tmp/hbao-d3d12-validation-XXXXXX";
            if (mkdtemp(directory) == nullptr) throw std::runtime_error("mkdtemp failed");
            const std::string settings = std::string(directory) + "/vk_layer_settings.txt";
            logPath_ = std::string(directory) + "/messages.txt";
            std::ofstream(settings)
                << "khronos_validation.debug_action = VK_DBG_LAYER_ACTION_LOG_MSG\n"
                << "khronos_validation.report_flags = error,warn\n"
                << "khronos_validation.log_filename = " << logPath_ << "\n";
            ScopedEnvironment layers("VK_INSTANCE_LAYERS", "VK_LAYER_KHRONOS_validation");
            ScopedEnvironment path("VK_LAYER_SETTINGS_PATH", settings);
            Check(D3D12CreateDevice(nullptr, D3D_FEATURE_LEVEL_11_0, Iid<ID3D12Device>(),
                                    device_.Out()),
                  "D3D12CreateDevice");
            // The layer reads its settings once per process, when its first instance loads
            // it: after another Vulkan instance of this process it logs elsewhere.
            if (access(logPath_.c_str(), F_OK) != 0) {
                layerNotOurs_ = true;
                throw std::runtime_error(
                    "the Khronos validation layer did not start under vkd3d with this device's "
                    "settings (no log at " +
                    logPath_ +
                    "): another Vulkan instance of this process loaded it first, or it is not "
                    "installed (Debian: vulkan-validationlayers)");
            }
        } else {
            Check(D3D12CreateDevice(nullptr, D3D_FEATURE_LEVEL_11_0, Iid<ID3D12Device>(),
                                    device_.Out()),
                  "D3D12CreateDevice");
        }
#endif
        D3D12_COMMAND_QUEUE_DESC queue = {};
        queue.Type = D3D12_COMMAND_LIST_TYPE_DIRECT;
        Check(device_->CreateCommandQueue(&queue, Iid<ID3D12CommandQueue>(), queue_.Out()),
              "CreateCommandQueue");
        Check(device_->CreateCommandAllocator(D3D12_COMMAND_LIST_TYPE_DIRECT,
                                              Iid<ID3D12CommandAllocator>(), allocator_.Out()),
              "CreateCommandAllocator");
        Check(device_->CreateCommandList(0, D3D12_COMMAND_LIST_TYPE_DIRECT, allocator_.Get(),
                                         nullptr, Iid<ID3D12GraphicsCommandList>(), list_.Out()),
              "CreateCommandList");
        Check(device_->CreateFence(0, D3D12_FENCE_FLAG_NONE, Iid<ID3D12Fence>(), fence_.Out()),
              "CreateFence");
        MakeSampleHelpers();
    } catch (const std::exception& e) {
        error_ = e.what();
    }
}

D3D12TestDevice::~D3D12TestDevice() = default;

bool D3D12TestDevice::TypedUavLoads(DXGI_FORMAT format) const {
    D3D12_FEATURE_DATA_D3D12_OPTIONS options = {};
    if (SUCCEEDED(
            device_->CheckFeatureSupport(D3D12_FEATURE_D3D12_OPTIONS, &options, sizeof(options))) &&
        options.TypedUAVLoadAdditionalFormats) {
        return true;
    }
    D3D12_FEATURE_DATA_FORMAT_SUPPORT support = {};
    support.Format = format;
    return SUCCEEDED(device_->CheckFeatureSupport(D3D12_FEATURE_FORMAT_SUPPORT, &support,
                                                  sizeof(support))) &&
           (support.Support2 & D3D12_FORMAT_SUPPORT2_UAV_TYPED_LOAD) != 0;
}

unsigned long D3D12TestDevice::DeviceReferences() const {
    device_->AddRef();
    return device_->Release();
}

std::vector<std::string> D3D12TestDevice::TakeMessages() {
    std::vector<std::string> messages;
    if (logPath_.empty()) return messages;
    std::ifstream log(logPath_);
    log.seekg(static_cast<std::streamoff>(logRead_));
    std::stringstream text;
    text << log.rdbuf();
    const std::string all = text.str();
    logRead_ += all.size();
    // The layer writes one message a paragraph: its first line names the severity.
    std::istringstream lines(all);
    for (std::string line; std::getline(lines, line);) {
        if (line.find("(ERROR / ") != std::string::npos ||
            line.find("(WARN / ") != std::string::npos) {
            messages.push_back(line);
        }
    }
    return messages;
}

void D3D12TestDevice::Submit() {
    Check(list_->Close(), "ID3D12GraphicsCommandList::Close");
    ID3D12CommandList* lists[] = {list_.Get()};
    queue_->ExecuteCommandLists(1, lists);
    Check(queue_->Signal(fence_.Get(), ++fenceValue_), "ID3D12CommandQueue::Signal");
#ifdef _WIN32
    HANDLE event = CreateEventW(nullptr, FALSE, FALSE, nullptr);
    if (event == nullptr) throw std::runtime_error("CreateEventW failed");
    const HRESULT set = fence_->SetEventOnCompletion(fenceValue_, event);
    const DWORD waited = SUCCEEDED(set) ? WaitForSingleObject(event, INFINITE) : WAIT_FAILED;
    CloseHandle(event);
    Check(set, "ID3D12Fence::SetEventOnCompletion");
    if (waited != WAIT_OBJECT_0) throw std::runtime_error("WaitForSingleObject (fence) failed");
#else
    HANDLE event = vkd3d_create_event();
    if (event == nullptr) throw std::runtime_error("vkd3d_create_event failed");
    const HRESULT set = fence_->SetEventOnCompletion(fenceValue_, event);
    const unsigned waited = SUCCEEDED(set) ? vkd3d_wait_event(event, VKD3D_INFINITE) : 0;
    vkd3d_destroy_event(event);
    Check(set, "ID3D12Fence::SetEventOnCompletion");
    if (waited != VKD3D_WAIT_OBJECT_0) throw std::runtime_error("vkd3d_wait_event failed");
#endif
    Check(allocator_->Reset(), "ID3D12CommandAllocator::Reset");
    Check(list_->Reset(allocator_.Get(), nullptr), "ID3D12GraphicsCommandList::Reset");
}

D3D12TestBuffer D3D12TestDevice::MakeBuffer(D3D12_HEAP_TYPE heap, uint64_t bytes,
                                            bool unorderedAccess) {
    D3D12TestBuffer b;
    b.bytes = bytes;
    b.state = heap == D3D12_HEAP_TYPE_UPLOAD     ? D3D12_RESOURCE_STATE_GENERIC_READ
              : heap == D3D12_HEAP_TYPE_READBACK ? D3D12_RESOURCE_STATE_COPY_DEST
                                                 : D3D12_RESOURCE_STATE_COMMON;
    D3D12_HEAP_PROPERTIES properties = {};
    properties.Type = heap;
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
    Check(device_->CreateCommittedResource(&properties, D3D12_HEAP_FLAG_NONE, &desc, b.state,
                                           nullptr, Iid<ID3D12Resource>(), b.resource.Out()),
          "CreateCommittedResource (buffer)");
    return b;
}

D3D12TestTexture D3D12TestDevice::MakeTexture(DXGI_FORMAT format, uint32_t width, uint32_t height,
                                              uint32_t layers, uint32_t samples,
                                              D3D12_RESOURCE_FLAGS flags) {
    D3D12TestTexture t;
    t.format = FormatInfoOf(format);
    t.width = width;
    t.height = height;
    t.layers = layers;
    t.samples = samples;
    const bool depth = format == DXGI_FORMAT_D32_FLOAT;
    t.state = depth ? D3D12_RESOURCE_STATE_DEPTH_WRITE : D3D12_RESOURCE_STATE_COPY_DEST;
    D3D12_HEAP_PROPERTIES properties = {};
    properties.Type = D3D12_HEAP_TYPE_DEFAULT;
    D3D12_RESOURCE_DESC desc = {};
    desc.Dimension = D3D12_RESOURCE_DIMENSION_TEXTURE2D;
    desc.Width = width;
    desc.Height = height;
    desc.DepthOrArraySize = static_cast<UINT16>(layers);
    desc.MipLevels = 1;
    desc.Format = format;
    desc.SampleDesc.Count = samples;
    desc.Layout = D3D12_TEXTURE_LAYOUT_UNKNOWN;
    desc.Flags =
        flags | (depth ? D3D12_RESOURCE_FLAG_ALLOW_DEPTH_STENCIL : D3D12_RESOURCE_FLAG_NONE);
    Check(device_->CreateCommittedResource(&properties, D3D12_HEAP_FLAG_NONE, &desc, t.state,
                                           nullptr, Iid<ID3D12Resource>(), t.resource.Out()),
          "CreateCommittedResource (texture)");
    return t;
}

void D3D12TestDevice::Transition(ID3D12Resource* resource, D3D12_RESOURCE_STATES* state,
                                 D3D12_RESOURCE_STATES to) {
    if (*state == to) return;
    D3D12_RESOURCE_BARRIER barrier = {};
    barrier.Type = D3D12_RESOURCE_BARRIER_TYPE_TRANSITION;
    barrier.Transition.pResource = resource;
    barrier.Transition.Subresource = D3D12_RESOURCE_BARRIER_ALL_SUBRESOURCES;
    barrier.Transition.StateBefore = *state;
    barrier.Transition.StateAfter = to;
    list_->ResourceBarrier(1, &barrier);
    *state = to;
}

void D3D12TestDevice::Copy(ID3D12Resource* resource, const FormatInfo& format, uint32_t width,
                           uint32_t height, uint32_t layer, ID3D12Resource* staging,
                           uint64_t stagingOffset, bool toTexture) {
    D3D12_TEXTURE_COPY_LOCATION linear = {}, texture = {};
    linear.pResource = staging;
    linear.Type = D3D12_TEXTURE_COPY_TYPE_PLACED_FOOTPRINT;
    linear.PlacedFootprint.Offset = stagingOffset;
    linear.PlacedFootprint.Footprint = {format.format, width, height, 1, RowPitchOf(format, width)};
    texture.pResource = resource;
    texture.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
    texture.SubresourceIndex = layer;
    if (toTexture) {
        list_->CopyTextureRegion(&texture, 0, 0, 0, &linear, nullptr);
    } else {
        list_->CopyTextureRegion(&linear, 0, 0, 0, &texture, nullptr);
    }
}

void D3D12TestDevice::Upload(D3D12TestTexture& t, const void* texels) {
    D3D12TestBuffer staging = MakeBuffer(D3D12_HEAP_TYPE_UPLOAD, t.LayerBytes() * t.layers, false);
    uint8_t* mapped = nullptr;
    Check(staging.resource->Map(0, nullptr, reinterpret_cast<void**>(&mapped)),
          "ID3D12Resource::Map (upload)");
    const size_t row = size_t{t.width} * t.format.bytesPerTexel;
    for (uint32_t layer = 0; layer < t.layers; ++layer)
        for (uint32_t y = 0; y < t.height; ++y)
            std::memcpy(mapped + layer * t.LayerBytes() + y * t.RowPitch(),
                        static_cast<const uint8_t*>(texels) + (size_t{layer} * t.height + y) * row,
                        row);
    staging.resource->Unmap(0, nullptr);
    Transition(t, D3D12_RESOURCE_STATE_COPY_DEST);
    for (uint32_t layer = 0; layer < t.layers; ++layer)
        Copy(t.resource.Get(), t.format, t.width, t.height, layer, staging.resource.Get(),
             layer * t.LayerBytes(), true);
    Submit();
}

std::vector<float> D3D12TestDevice::Read(D3D12TestTexture& t, uint32_t layer) {
    return ReadResource(t.resource.Get(), t.format.format, t.width, t.height, layer, t.state);
}

std::vector<float> D3D12TestDevice::ReadResource(ID3D12Resource* resource, DXGI_FORMAT format,
                                                 uint32_t width, uint32_t height, uint32_t layer,
                                                 D3D12_RESOURCE_STATES state) {
    const FormatInfo info = FormatInfoOf(format);
    const uint32_t pitch = RowPitchOf(info, width);
    D3D12TestBuffer staging = MakeBuffer(D3D12_HEAP_TYPE_READBACK, uint64_t{pitch} * height, false);
    D3D12_RESOURCE_STATES current = state;
    Transition(resource, &current, D3D12_RESOURCE_STATE_COPY_SOURCE);
    Copy(resource, info, width, height, layer, staging.resource.Get(), 0, false);
    Transition(resource, &current, state);
    Submit();
    void* pointer = nullptr;
    D3D12_RANGE range = {0, static_cast<SIZE_T>(staging.bytes)};
    Check(staging.resource->Map(0, &range, &pointer), "ID3D12Resource::Map (readback)");
    const uint8_t* mapped = static_cast<const uint8_t*>(pointer);
    const uint32_t channels = info.channels;
    std::vector<float> values(size_t{width} * height * channels);
    const uint32_t bytesPerValue = info.bytesPerTexel / channels;
    for (uint32_t y = 0; y < height; ++y) {
        const uint8_t* row = mapped + size_t{y} * pitch;
        for (size_t i = 0; i < size_t{width} * channels; ++i) {
            float& v = values[size_t{y} * width * channels + i];
            if (bytesPerValue == 1) {
                v = static_cast<float>(row[i]) / 255.0f;
            } else if (bytesPerValue == 2) {
                uint16_t h;
                std::memcpy(&h, row + 2 * i, 2);
                v = glm::unpackHalf1x16(h);
            } else {
                std::memcpy(&v, row + 4 * i, 4);
            }
        }
    }
    D3D12_RANGE nothingWritten = {0, 0};
    staging.resource->Unmap(0, &nothingWritten);
    return values;
}

void D3D12TestDevice::UploadBuffer(D3D12TestBuffer& b, const void* data) {
    D3D12TestBuffer staging = MakeBuffer(D3D12_HEAP_TYPE_UPLOAD, b.bytes, false);
    void* mapped = nullptr;
    Check(staging.resource->Map(0, nullptr, &mapped), "ID3D12Resource::Map (upload)");
    std::memcpy(mapped, data, b.bytes);
    staging.resource->Unmap(0, nullptr);
    Transition(b.resource.Get(), &b.state, D3D12_RESOURCE_STATE_COPY_DEST);
    list_->CopyBufferRegion(b.resource.Get(), 0, staging.resource.Get(), 0, b.bytes);
    Submit();
}

std::vector<uint32_t> D3D12TestDevice::ReadBuffer(ID3D12Resource* buffer, uint64_t bytes,
                                                  D3D12_RESOURCE_STATES state) {
    D3D12TestBuffer staging = MakeBuffer(D3D12_HEAP_TYPE_READBACK, bytes, false);
    D3D12_RESOURCE_STATES current = state;
    Transition(buffer, &current, D3D12_RESOURCE_STATE_COPY_SOURCE);
    list_->CopyBufferRegion(staging.resource.Get(), 0, buffer, 0, bytes);
    Transition(buffer, &current, state);
    Submit();
    void* mapped = nullptr;
    D3D12_RANGE range = {0, static_cast<SIZE_T>(bytes)};
    Check(staging.resource->Map(0, &range, &mapped), "ID3D12Resource::Map (readback)");
    std::vector<uint32_t> words(bytes / 4);
    std::memcpy(words.data(), mapped, words.size() * 4);
    D3D12_RANGE nothingWritten = {0, 0};
    staging.resource->Unmap(0, &nothingWritten);
    return words;
}

// The helpers' root signature: the size at b0 (root constants), then one table of t0, t1, u0.
void D3D12TestDevice::MakeSampleHelpers() {
    D3D12_DESCRIPTOR_RANGE ranges[2] = {{D3D12_DESCRIPTOR_RANGE_TYPE_SRV, 2, 0, 0, 0},
                                        {D3D12_DESCRIPTOR_RANGE_TYPE_UAV, 1, 0, 0, 2}};
    D3D12_ROOT_PARAMETER parameters[2] = {};
    parameters[0].ParameterType = D3D12_ROOT_PARAMETER_TYPE_32BIT_CONSTANTS;
    parameters[0].Constants = {0, 0, 4};
    parameters[0].ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
    parameters[1].ParameterType = D3D12_ROOT_PARAMETER_TYPE_DESCRIPTOR_TABLE;
    parameters[1].DescriptorTable = {2, ranges};
    parameters[1].ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
    D3D12_ROOT_SIGNATURE_DESC desc = {};
    desc.NumParameters = 2;
    desc.pParameters = parameters;
    Com<ID3DBlob> blob, error;
    Check(D3D12SerializeRootSignature(&desc, D3D_ROOT_SIGNATURE_VERSION_1,
                                      reinterpret_cast<ID3DBlob**>(blob.Out()),
                                      reinterpret_cast<ID3DBlob**>(error.Out())),
          "D3D12SerializeRootSignature (test helpers)");
    Check(device_->CreateRootSignature(0, blob->GetBufferPointer(), blob->GetBufferSize(),
                                       Iid<ID3D12RootSignature>(), helperSignature_.Out()),
          "CreateRootSignature (test helpers)");
    D3D12_COMPUTE_PIPELINE_STATE_DESC compute = {};
    compute.pRootSignature = helperSignature_.Get();
    compute.CS = {kTestReadSamples, sizeof(kTestReadSamples)};
    Check(device_->CreateComputePipelineState(&compute, Iid<ID3D12PipelineState>(),
                                              readSamples_.Out()),
          "CreateComputePipelineState (ReadSamples)");
    D3D12_DESCRIPTOR_HEAP_DESC heap = {};
    heap.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    heap.NumDescriptors = 3;
    heap.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
    Check(device_->CreateDescriptorHeap(&heap, Iid<ID3D12DescriptorHeap>(), helperHeap_.Out()),
          "CreateDescriptorHeap (test helpers)");
    heap.Type = D3D12_DESCRIPTOR_HEAP_TYPE_RTV;
    heap.NumDescriptors = 1;
    heap.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_NONE;
    Check(device_->CreateDescriptorHeap(&heap, Iid<ID3D12DescriptorHeap>(), rtvHeap_.Out()),
          "CreateDescriptorHeap (test RTV)");
}

void D3D12TestDevice::Clear(D3D12TestTexture& t, const float colour[4]) {
    D3D12_RENDER_TARGET_VIEW_DESC view = {};
    view.Format = t.format.format;
    view.ViewDimension =
        t.samples > 1 ? D3D12_RTV_DIMENSION_TEXTURE2DMS : D3D12_RTV_DIMENSION_TEXTURE2D;
    const D3D12_CPU_DESCRIPTOR_HANDLE rtv = rtvHeap_->GetCPUDescriptorHandleForHeapStart();
    device_->CreateRenderTargetView(t.resource.Get(), &view, rtv);
    Transition(t, D3D12_RESOURCE_STATE_RENDER_TARGET);
    list_->ClearRenderTargetView(rtv, colour, 0, nullptr);
    Submit();
}

void D3D12TestDevice::UploadSamples(D3D12TestTexture& t, const std::vector<float>& values) {
    const size_t count = size_t{t.width} * t.height * t.samples;
    if (values.size() != count || t.format.format != DXGI_FORMAT_R32_FLOAT)
        throw std::runtime_error("UploadSamples: one R32F value per sample");
    D3D12TestBuffer staging = MakeBuffer(D3D12_HEAP_TYPE_UPLOAD, count * 4, false);
    void* mapped = nullptr;
    Check(staging.resource->Map(0, nullptr, &mapped), "ID3D12Resource::Map (samples)");
    std::memcpy(mapped, values.data(), count * 4);
    staging.resource->Unmap(0, nullptr);
    WritePipeline* write = nullptr;
    for (WritePipeline& w : writeSamples_)
        if (w.samples == t.samples) write = &w;
    if (write == nullptr) {
        writeSamples_.push_back({t.samples, {}});
        write = &writeSamples_.back();
        D3D12_GRAPHICS_PIPELINE_STATE_DESC desc = {};
        desc.pRootSignature = helperSignature_.Get();
        desc.VS = {kTestFullScreen, sizeof(kTestFullScreen)};
        desc.PS = {kTestWriteSample, sizeof(kTestWriteSample)};
        desc.BlendState.RenderTarget[0].RenderTargetWriteMask = D3D12_COLOR_WRITE_ENABLE_ALL;
        desc.SampleMask = 0xffffffffu;
        desc.RasterizerState.FillMode = D3D12_FILL_MODE_SOLID;
        desc.RasterizerState.CullMode = D3D12_CULL_MODE_NONE;
        desc.PrimitiveTopologyType = D3D12_PRIMITIVE_TOPOLOGY_TYPE_TRIANGLE;
        desc.NumRenderTargets = 1;
        desc.RTVFormats[0] = DXGI_FORMAT_R32_FLOAT;
        desc.SampleDesc.Count = t.samples;
        Check(device_->CreateGraphicsPipelineState(&desc, Iid<ID3D12PipelineState>(),
                                                   write->pipeline.Out()),
              "CreateGraphicsPipelineState (WriteSample)");
    }
    D3D12_SHADER_RESOURCE_VIEW_DESC view = {};
    view.Format = DXGI_FORMAT_UNKNOWN;
    view.ViewDimension = D3D12_SRV_DIMENSION_BUFFER;
    view.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    view.Buffer.NumElements = static_cast<UINT>(count);
    view.Buffer.StructureByteStride = 4;
    const D3D12_CPU_DESCRIPTOR_HANDLE table = helperHeap_->GetCPUDescriptorHandleForHeapStart();
    device_->CreateShaderResourceView(staging.resource.Get(), &view, table);
    const UINT increment =
        device_->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
    // The pixel shader reads no image: a null view of any dimension will do (vkd3d makes no null
    // multisampled one).
    D3D12_SHADER_RESOURCE_VIEW_DESC none = {};
    none.Format = DXGI_FORMAT_R32G32B32A32_FLOAT;
    none.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2D;
    none.Texture2D.MipLevels = 1;
    none.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    device_->CreateShaderResourceView(nullptr, &none, {table.ptr + increment});
    D3D12_UNORDERED_ACCESS_VIEW_DESC noUav = {};
    noUav.ViewDimension = D3D12_UAV_DIMENSION_BUFFER;
    noUav.Format = DXGI_FORMAT_R32_FLOAT;
    device_->CreateUnorderedAccessView(nullptr, nullptr, &noUav, {table.ptr + 2 * increment});

    D3D12_RENDER_TARGET_VIEW_DESC rtvDesc = {};
    rtvDesc.Format = DXGI_FORMAT_R32_FLOAT;
    rtvDesc.ViewDimension = D3D12_RTV_DIMENSION_TEXTURE2DMS;
    const D3D12_CPU_DESCRIPTOR_HANDLE rtv = rtvHeap_->GetCPUDescriptorHandleForHeapStart();
    device_->CreateRenderTargetView(t.resource.Get(), &rtvDesc, rtv);
    Transition(t, D3D12_RESOURCE_STATE_RENDER_TARGET);
    ID3D12DescriptorHeap* heaps[] = {helperHeap_.Get()};
    list_->SetDescriptorHeaps(1, heaps);
    list_->SetGraphicsRootSignature(helperSignature_.Get());
    const uint32_t size[4] = {t.width, t.height, t.samples, 0};
    list_->SetGraphicsRoot32BitConstants(0, 4, size, 0);
    list_->SetGraphicsRootDescriptorTable(1, helperHeap_->GetGPUDescriptorHandleForHeapStart());
    list_->SetPipelineState(write->pipeline.Get());
    list_->IASetPrimitiveTopology(D3D_PRIMITIVE_TOPOLOGY_TRIANGLELIST);
    const D3D12_VIEWPORT viewport = {0, 0, float(t.width), float(t.height), 0, 1};
    const D3D12_RECT scissor = {0, 0, LONG(t.width), LONG(t.height)};
    list_->RSSetViewports(1, &viewport);
    list_->RSSetScissorRects(1, &scissor);
    list_->OMSetRenderTargets(1, &rtv, FALSE, nullptr);
    list_->DrawInstanced(3, 1, 0, 0);
    Submit();
}

std::vector<float> D3D12TestDevice::ReadSamples(D3D12TestTexture& t) {
    const size_t count = size_t{t.width} * t.height * t.samples;
    D3D12TestBuffer target = MakeBuffer(D3D12_HEAP_TYPE_DEFAULT, count * 16, true);
    const D3D12_CPU_DESCRIPTOR_HANDLE table = helperHeap_->GetCPUDescriptorHandleForHeapStart();
    const UINT increment =
        device_->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
    D3D12_SHADER_RESOURCE_VIEW_DESC none = {};
    none.Format = DXGI_FORMAT_R32_FLOAT;
    none.ViewDimension = D3D12_SRV_DIMENSION_BUFFER;
    none.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    device_->CreateShaderResourceView(nullptr, &none, table);
    D3D12_SHADER_RESOURCE_VIEW_DESC view = {};
    view.Format = t.format.format;
    view.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE2DMS;
    view.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    device_->CreateShaderResourceView(t.resource.Get(), &view, {table.ptr + increment});
    D3D12_UNORDERED_ACCESS_VIEW_DESC uav = {};
    uav.Format = DXGI_FORMAT_UNKNOWN;
    uav.ViewDimension = D3D12_UAV_DIMENSION_BUFFER;
    uav.Buffer.NumElements = static_cast<UINT>(count);
    uav.Buffer.StructureByteStride = 16;
    device_->CreateUnorderedAccessView(target.resource.Get(), nullptr, &uav,
                                       {table.ptr + 2 * increment});
    const D3D12_RESOURCE_STATES was = t.state;
    Transition(t, D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
    Transition(target.resource.Get(), &target.state, D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
    ID3D12DescriptorHeap* heaps[] = {helperHeap_.Get()};
    list_->SetDescriptorHeaps(1, heaps);
    list_->SetComputeRootSignature(helperSignature_.Get());
    const uint32_t size[4] = {t.width, t.height, t.samples, 0};
    list_->SetComputeRoot32BitConstants(0, 4, size, 0);
    list_->SetComputeRootDescriptorTable(1, helperHeap_->GetGPUDescriptorHandleForHeapStart());
    list_->SetPipelineState(readSamples_.Get());
    list_->Dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    Transition(t, was);
    Transition(target.resource.Get(), &target.state, D3D12_RESOURCE_STATE_COMMON);
    Submit();
    const std::vector<uint32_t> words = ReadBuffer(target.resource.Get(), count * 16, target.state);
    std::vector<float> values(words.size());
    std::memcpy(values.data(), words.data(), words.size() * 4);
    return values;
}

D3D12TestDevice& ProcessD3D12TestDevice() {
    static D3D12TestDevice device;
    return device;
}

D3D12LentHeaps::D3D12LentHeaps(ID3D12Device* d, uint32_t n) : device(d), calls(n) {
    D3D12_DESCRIPTOR_HEAP_DESC heap = {};
    heap.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    heap.NumDescriptors = d3d12::CbvSrvUavDescriptorCount(calls);
    heap.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
    Check(device->CreateDescriptorHeap(&heap, Iid<ID3D12DescriptorHeap>(), views.Out()),
          "CreateDescriptorHeap (lent CBV/SRV/UAV)");
    heap.Type = D3D12_DESCRIPTOR_HEAP_TYPE_RTV;
    heap.NumDescriptors = d3d12::RenderTargetViewCount(calls);
    heap.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_NONE;
    Check(device->CreateDescriptorHeap(&heap, Iid<ID3D12DescriptorHeap>(), rtvs.Out()),
          "CreateDescriptorHeap (lent RTV)");
}

d3d12::ContextCreateInfo D3D12LentHeaps::Info() const {
    d3d12::ContextCreateInfo info;
    info.device = device;
    info.maxCallsInFlight = calls;
    info.shaderVisibleCbvSrvUav = {views.Get(), 0, d3d12::CbvSrvUavDescriptorCount(calls)};
    info.renderTargetViews = {rtvs.Get(), 0, d3d12::RenderTargetViewCount(calls)};
    return info;
}

}  // namespace hbao::testing
