// A D3D11 device for the D3D11 tests (Windows executables, run under wine by Tests/Windows: on
// wined3d over llvmpipe, or DXVK over lavapipe), and helpers to make, fill and read back textures
// and buffers, multisampled ones included. Wine's d3d11 has no debug layer (no ID3D11InfoQueue),
// so no validation messages are reported there (RuntimeValidates).
#pragma once

// clang-format off
#include <windows.h>
#include <d3d11.h>
// clang-format on

#include <string>
#include <utility>
#include <vector>

namespace hbao::testing {

// Every HRESULT of the tests goes through this: a failure throws, naming the call.
void CheckHr(HRESULT hr, const char* what);

// Owns one COM reference.
template <typename T>
class ComRef {
public:
    ComRef() = default;
    ComRef(const ComRef&) = delete;
    ComRef& operator=(const ComRef&) = delete;
    ComRef(ComRef&& other) noexcept : p_(other.p_) { other.p_ = nullptr; }
    ComRef& operator=(ComRef&& other) noexcept {
        std::swap(p_, other.p_);
        return *this;
    }
    ~ComRef() { Reset(); }
    void Reset() {
        if (p_ != nullptr) p_->Release();
        p_ = nullptr;
    }
    T* operator->() const { return p_; }
    T* Get() const { return p_; }
    T** Out() { return &p_; }

private:
    T* p_ = nullptr;
};

struct D3D11TestTexture {
    ComRef<ID3D11Texture2D> texture;
    ComRef<ID3D11ShaderResourceView> shaderResourceView;  // null where not bindable as one
    ComRef<ID3D11RenderTargetView> renderTargetView;      // likewise
    DXGI_FORMAT format = DXGI_FORMAT_UNKNOWN;             // the texels' (a depth: R32_FLOAT)
    uint32_t width = 0, height = 0, samples = 1;
};

class D3D11TestDevice {
public:
    D3D11TestDevice();
    // The driver the device runs on (wined3d or DXVK, and its adapter), for the test log.
    std::string Describe() const;
    static bool RuntimeValidates() { return false; }

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    ID3D11Device* Device() const { return device_.Get(); }
    ID3D11DeviceContext* Context() const { return context_.Get(); }
    bool TypedUavLoads(DXGI_FORMAT format) const;
    // The references held on the device: every D3D11 object made on it holds one.
    unsigned long DeviceReferences() const;

    // A depth buffer (R32_TYPELESS, bound as depth-stencil and shader resource, viewed as
    // R32_FLOAT) holding `texels`, filled by a copy as a depth pre-pass would leave it.
    D3D11TestTexture MakeDepth(uint32_t width, uint32_t height, const float* texels);
    // A single-sampled colour texture with these texels (tightly packed), a shader resource.
    D3D11TestTexture MakeTexture(DXGI_FORMAT format, uint32_t width, uint32_t height,
                                 const void* texels);
    // A render target (and shader resource) of `samples` samples; with unorderedAccess also a
    // UAV-bindable one (single-sampled only).
    D3D11TestTexture MakeRenderTarget(DXGI_FORMAT format, uint32_t width, uint32_t height,
                                      uint32_t samples, bool unorderedAccess);
    // Every sample of a multisampled R32F render target, from `values` (texel-major, the samples
    // of a texel together), drawn by a test pixel shader.
    void UploadSamples(D3D11TestTexture& t, const std::vector<float>& values);
    void Clear(D3D11TestTexture& t, const float colour[4]);
    // One layer of any 2D texture of the tests' formats, every channel as float, row-major.
    std::vector<float> Read(ID3D11Texture2D* texture, uint32_t layer);
    // A multisampled texture's every sample as RGBA floats (texel-major), through a test
    // compute shader.
    std::vector<float> ReadSamples(D3D11TestTexture& t);
    std::vector<uint32_t> ReadBuffer(ID3D11Buffer* buffer);

private:
    // The helpers' constant buffer (D3D12TestShaders.hlsl's Size): t's width, height, samples.
    ComRef<ID3D11Buffer> SizeConstants(const D3D11TestTexture& t);

    std::string error_;
    D3D_DRIVER_TYPE driver_ = D3D_DRIVER_TYPE_HARDWARE;
    ComRef<ID3D11Device> device_;
    ComRef<ID3D11DeviceContext> context_;
    ComRef<ID3D11VertexShader> fullScreen_;
    ComRef<ID3D11PixelShader> writeSample_;
    ComRef<ID3D11ComputeShader> readSamples_;
};

}  // namespace hbao::testing
