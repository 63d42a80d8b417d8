// A headless D3D12 device for the D3D12 tests, and helpers to make, fill and read back textures
// and buffers, multisampled ones included. On Linux: native D3D12 from libvkd3d-utils over Vulkan
// (lavapipe here), with the Khronos validation layer under it (every message of warning or error
// severity is recorded for the test to fail on). On Windows (the mingw-w64 build, run under wine
// by Tests/Windows): d3d12.dll, with no validation messages (RuntimeValidates says why).
#pragma once

#ifdef _WIN32
// clang-format off
#include <windows.h>
#include <d3d12.h>
// clang-format on
#else
#include <vkd3d_utils.h>
#endif

#include <hbao/D3D12.h>

#include <string>
#include <utility>
#include <vector>

namespace hbao::testing {

// Every HRESULT of the tests goes through this: a failure throws, naming the call.
void Check(HRESULT hr, const char* what);

// Owns one COM reference.
template <typename T>
class Com {
public:
    Com() = default;
    Com(const Com&) = delete;
    Com& operator=(const Com&) = delete;
    Com(Com&& other) noexcept : p_(other.p_) { other.p_ = nullptr; }
    Com& operator=(Com&& other) noexcept {
        std::swap(p_, other.p_);
        return *this;
    }
    ~Com() { Reset(); }
    void Reset() {
        if (p_ != nullptr) p_->Release();
        p_ = nullptr;
    }
    T* operator->() const { return p_; }
    T* Get() const { return p_; }
    void** Out() { return reinterpret_cast<void**>(&p_); }

private:
    T* p_ = nullptr;
};

// The interface ID of T: MinGW's __uuidof on Windows; vkd3d's needs `typeof`, which C++20
// without GNU extensions lacks, so its template is called directly.
template <typename T>
const GUID& Iid() {
#ifdef _WIN32
    return __uuidof(T);
#else
    return __vkd3d_uuidof<T>();
#endif
}

struct FormatInfo {
    DXGI_FORMAT format;
    uint32_t bytesPerTexel, channels;
};
// The formats the tests make and read: R32F, R16F, RGBA32F, RGBA16F, RGBA8 (UNORM) and D32.
FormatInfo FormatInfoOf(DXGI_FORMAT format);
// The bytes of one row in a copy footprint (D3D12_TEXTURE_DATA_PITCH_ALIGNMENT).
uint32_t RowPitchOf(const FormatInfo& format, uint32_t width);

struct D3D12TestTexture {
    Com<ID3D12Resource> resource;
    FormatInfo format{};
    uint32_t width = 0, height = 0, layers = 1, samples = 1;
    D3D12_RESOURCE_STATES state = D3D12_RESOURCE_STATE_COMMON;
    uint32_t RowPitch() const;
    uint64_t LayerBytes() const;
};

struct D3D12TestBuffer {
    Com<ID3D12Resource> resource;
    uint64_t bytes = 0;
    D3D12_RESOURCE_STATES state = D3D12_RESOURCE_STATE_COMMON;
};

class D3D12TestDevice {
public:
    // With validation on Linux, the Khronos layer is enabled under vkd3d for this device's Vulkan
    // instance and logs to a file of its own, which TakeMessages reads.
    explicit D3D12TestDevice(bool validation = true);
    // The D3D12 runtime the device runs on, for the test log.
    static const char* Runtime();
    // Whether TakeMessages can report anything: not on Windows, where no validation layer runs
    // (wine's d3d12.dll has no debug layer: D3D12GetDebugInterface fails, and the device
    // implements no ID3D12InfoQueue), so a test that expects no message checks nothing there.
    static bool RuntimeValidates();
    ~D3D12TestDevice();
    D3D12TestDevice(const D3D12TestDevice&) = delete;
    D3D12TestDevice& operator=(const D3D12TestDevice&) = delete;

    bool ok() const { return error_.empty(); }
    // Whether the device failed only because the validation layer was already loaded by another
    // Vulkan instance of this process (it reads its settings once per process): in a process of
    // its own the device comes up.
    bool validationLayerTakenByTheProcess() const { return layerNotOurs_; }
    const std::string& error() const { return error_; }
    ID3D12Device* Device() const { return device_.Get(); }
    ID3D12CommandQueue* Queue() const { return queue_.Get(); }
    ID3D12GraphicsCommandList* List() const { return list_.Get(); }
    // Whether the device reports typed UAV loads of this format (TypedUAVLoadAdditionalFormats,
    // or the format's own D3D12_FORMAT_SUPPORT2_UAV_TYPED_LOAD), as the context checks before
    // its compute passes write (and so read) an output; without them it writes through the
    // graphics composite.
    bool TypedUavLoads(DXGI_FORMAT format) const;
    // The references held on the device: every D3D12 object made on it holds one, so this counts
    // what is still alive.
    unsigned long DeviceReferences() const;
    // The validation layer's messages (warnings and errors) since the last call; none on
    // Windows.
    std::vector<std::string> TakeMessages();

    // Runs what was recorded and waits for its fence (without a timeout: vkd3d-utils implements
    // no timed wait), then opens the list again.
    void Submit();

    D3D12TestBuffer MakeBuffer(D3D12_HEAP_TYPE heap, uint64_t bytes, bool unorderedAccess);
    // A 2D texture in COPY_DEST (a depth format: DEPTH_WRITE), created with `flags`.
    D3D12TestTexture MakeTexture(DXGI_FORMAT format, uint32_t width, uint32_t height,
                                 uint32_t layers, uint32_t samples, D3D12_RESOURCE_FLAGS flags);
    void Transition(ID3D12Resource* resource, D3D12_RESOURCE_STATES* state,
                    D3D12_RESOURCE_STATES to);
    void Transition(D3D12TestTexture& t, D3D12_RESOURCE_STATES to) {
        Transition(t.resource.Get(), &t.state, to);
    }

    // Texels tightly packed, layer after layer, in the texture's format.
    void Upload(D3D12TestTexture& t, const void* texels);
    // Every sample of a multisampled R32F render target, from `values` (texel-major, the samples
    // of a texel together), drawn by a test pixel shader.
    void UploadSamples(D3D12TestTexture& t, const std::vector<float>& values);
    // Clears a render target (made with ALLOW_RENDER_TARGET) to a colour.
    void Clear(D3D12TestTexture& t, const float colour[4]);
    // One layer, every channel as float, row-major.
    std::vector<float> Read(D3D12TestTexture& t, uint32_t layer);
    // The same of any texture of those formats, in `state` before and after.
    std::vector<float> ReadResource(ID3D12Resource* resource, DXGI_FORMAT format, uint32_t width,
                                    uint32_t height, uint32_t layer, D3D12_RESOURCE_STATES state);
    // A multisampled texture's every sample as RGBA floats (texel-major), through a test
    // compute shader.
    std::vector<float> ReadSamples(D3D12TestTexture& t);
    void UploadBuffer(D3D12TestBuffer& b, const void* data);
    std::vector<uint32_t> ReadBuffer(ID3D12Resource* buffer, uint64_t bytes,
                                     D3D12_RESOURCE_STATES state);

private:
    void Copy(ID3D12Resource* resource, const FormatInfo& format, uint32_t width, uint32_t height,
              uint32_t layer, ID3D12Resource* staging, uint64_t stagingOffset, bool toTexture);
    void MakeSampleHelpers();

    std::string error_;
    bool layerNotOurs_ = false;
    std::string logPath_;
    size_t logRead_ = 0;
    Com<ID3D12Device> device_;
    Com<ID3D12CommandQueue> queue_;
    Com<ID3D12CommandAllocator> allocator_;
    Com<ID3D12GraphicsCommandList> list_;
    Com<ID3D12Fence> fence_;
    uint64_t fenceValue_ = 0;
    // The sample helpers: a root signature of constants, two SRVs and a UAV, their pipelines, a
    // shader-visible heap for their tables and an RTV heap for uploads and clears.
    Com<ID3D12RootSignature> helperSignature_;
    Com<ID3D12PipelineState> readSamples_;
    Com<ID3D12DescriptorHeap> helperHeap_;
    Com<ID3D12DescriptorHeap> rtvHeap_;
    struct WritePipeline {
        uint32_t samples;
        Com<ID3D12PipelineState> pipeline;
    };
    std::vector<WritePipeline> writeSamples_;
};

// One device with validation for every test of a process that uses it (the validation layer can
// be set up for one D3D12 device of a process only: validationLayerTakenByTheProcess).
D3D12TestDevice& ProcessD3D12TestDevice();

// The descriptor ranges one context is lent, in heaps of their own sized for `calls` calls in
// flight, and the create info that lends them on `device`.
struct D3D12LentHeaps {
    D3D12LentHeaps(ID3D12Device* device, uint32_t calls);
    d3d12::ContextCreateInfo Info() const;

    ID3D12Device* device;
    uint32_t calls;
    Com<ID3D12DescriptorHeap> views, rtvs;
};

}  // namespace hbao::testing
