#include "D3D11TestDevice.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace hbao::testing {
namespace {

#include "D3D12TestShaders.inc"

struct FormatInfo {
    uint32_t bytesPerTexel, channels;
    bool half, unorm8;
};

FormatInfo InfoOf(DXGI_FORMAT format) {
    switch (format) {
        case DXGI_FORMAT_R32_FLOAT:
        case DXGI_FORMAT_R32_TYPELESS:
        case DXGI_FORMAT_R32_UINT:  // its bits, as a float
            return {4, 1, false, false};
        case DXGI_FORMAT_R16_FLOAT:
            return {2, 1, true, false};
        case DXGI_FORMAT_R32G32B32A32_FLOAT:
            return {16, 4, false, false};
        case DXGI_FORMAT_R16G16_FLOAT:
            return {4, 2, true, false};
        case DXGI_FORMAT_R32G32_FLOAT:
            return {8, 2, false, false};
        case DXGI_FORMAT_R16G16B16A16_FLOAT:
            return {8, 4, true, false};
        case DXGI_FORMAT_R8G8B8A8_UNORM:
        case DXGI_FORMAT_R8G8B8A8_TYPELESS:  // read as its bytes / 255
            return {4, 4, false, true};
        default:
            throw std::runtime_error("D3D11TestDevice: a format the tests do not use");
    }
}

float HalfToFloat(uint16_t h) {
    const uint32_t sign = (h >> 15) & 1u, exponent = (h >> 10) & 31u, mantissa = h & 1023u;
    float value = 0.0f;
    if (exponent == 0) {
        value = static_cast<float>(mantissa) * (1.0f / 16777216.0f);  // 2^-24
    } else if (exponent == 31) {
        value = mantissa == 0 ? 1.0f / 0.0f : 0.0f / 0.0f;
    } else {
        uint32_t bits = ((exponent + 112u) << 23) | (mantissa << 13);
        std::memcpy(&value, &bits, sizeof(value));
    }
    return sign != 0 ? -value : value;
}

bool NativeD3D11Asked() {
    const char* overrides = std::getenv("WINEDLLOVERRIDES");
    return overrides != nullptr && std::strstr(overrides, "d3d11") != nullptr;
}

std::string ExecutableDirectory() {
    char path[MAX_PATH] = {};
    GetModuleFileNameA(nullptr, path, MAX_PATH);
    std::string directory(path);
    return directory.substr(0, directory.find_last_of("\\/") + 1);
}

std::string LoadedD3D11() {
    char path[MAX_PATH] = {};
    HMODULE module = GetModuleHandleA("d3d11.dll");
    if (module == nullptr || GetModuleFileNameA(module, path, MAX_PATH) == 0) return "no d3d11.dll";
    return path;
}

}  // namespace

void CheckHr(HRESULT hr, const char* what) {
    if (FAILED(hr)) {
        char message[160];
        std::snprintf(message, sizeof(message), "%s returned HRESULT 0x%08lx", what,
                      static_cast<unsigned long>(hr));
        throw std::runtime_error(message);
    }
}

D3D11TestDevice::D3D11TestDevice() {
    const D3D_FEATURE_LEVEL level = D3D_FEATURE_LEVEL_11_0;
    D3D_FEATURE_LEVEL got{};
    HRESULT hr = E_FAIL;
    for (D3D_DRIVER_TYPE type : {D3D_DRIVER_TYPE_HARDWARE, D3D_DRIVER_TYPE_WARP}) {
        hr = D3D11CreateDevice(nullptr, type, nullptr, 0, &level, 1, D3D11_SDK_VERSION,
                               device_.Out(), &got, context_.Out());
        if (SUCCEEDED(hr)) {
            driver_ = type;
            break;
        }
    }
    if (FAILED(hr)) {
        char message[160];
        std::snprintf(message, sizeof(message),
                      "D3D11CreateDevice (feature level 11_0) returned HRESULT 0x%08lx",
                      static_cast<unsigned long>(hr));
        error_ = message;
        return;
    }
    // Where a native d3d11.dll was asked for (DXVK beside the executable, run-under-wine.sh
    // --native d3d11), the one loaded must be that one, not wine's own.
    if (NativeD3D11Asked() && LoadedD3D11().rfind(ExecutableDirectory(), 0) != 0) {
        error_ = "a native d3d11.dll (DXVK) was asked for beside " + ExecutableDirectory() +
                 ", but wine loaded " + LoadedD3D11();
        return;
    }
    try {
        CheckHr(device_->CreateVertexShader(kTestFullScreen, sizeof(kTestFullScreen), nullptr,
                                            fullScreen_.Out()),
                "CreateVertexShader (the test helper)");
        CheckHr(device_->CreatePixelShader(kTestWriteSample, sizeof(kTestWriteSample), nullptr,
                                           writeSample_.Out()),
                "CreatePixelShader (the test helper)");
        CheckHr(device_->CreateComputeShader(kTestReadSamples, sizeof(kTestReadSamples), nullptr,
                                             readSamples_.Out()),
                "CreateComputeShader (the test helper)");
    } catch (const std::exception& e) {
        error_ = e.what();
    }
}

std::string D3D11TestDevice::Describe() const {
    std::string text = "D3D11 under wine (";
    text += NativeD3D11Asked() ? "DXVK, " : "wined3d, ";
    text += LoadedD3D11() + ")";
    IDXGIDevice* dxgi = nullptr;
    if (device_.Get() != nullptr && SUCCEEDED(device_->QueryInterface(
                                        __uuidof(IDXGIDevice), reinterpret_cast<void**>(&dxgi)))) {
        IDXGIAdapter* adapter = nullptr;
        if (SUCCEEDED(dxgi->GetAdapter(&adapter))) {
            DXGI_ADAPTER_DESC desc{};
            if (SUCCEEDED(adapter->GetDesc(&desc))) {
                char name[128] = {};
                WideCharToMultiByte(CP_UTF8, 0, desc.Description, -1, name, sizeof(name) - 1,
                                    nullptr, nullptr);
                text += std::string(", ") + name;
            }
            adapter->Release();
        }
        dxgi->Release();
    }
    if (driver_ == D3D_DRIVER_TYPE_WARP) text += ", WARP";
    return text;
}

bool D3D11TestDevice::TypedUavLoads(DXGI_FORMAT format) const {
    D3D11_FEATURE_DATA_FORMAT_SUPPORT2 support{};
    support.InFormat = format;
    return SUCCEEDED(device_->CheckFeatureSupport(D3D11_FEATURE_FORMAT_SUPPORT2, &support,
                                                  sizeof(support))) &&
           (support.OutFormatSupport2 & D3D11_FORMAT_SUPPORT2_UAV_TYPED_LOAD) != 0;
}

unsigned long D3D11TestDevice::DeviceReferences() const {
    device_->AddRef();
    return device_->Release();
}

D3D11TestTexture D3D11TestDevice::MakeDepth(uint32_t width, uint32_t height, const float* texels) {
    D3D11TestTexture t;
    t.format = DXGI_FORMAT_R32_FLOAT;
    t.width = width;
    t.height = height;
    D3D11_TEXTURE2D_DESC d{};
    d.Width = width;
    d.Height = height;
    d.MipLevels = 1;
    d.ArraySize = 1;
    d.Format = DXGI_FORMAT_R32_TYPELESS;
    d.SampleDesc.Count = 1;
    d.Usage = D3D11_USAGE_DEFAULT;
    d.BindFlags = D3D11_BIND_DEPTH_STENCIL | D3D11_BIND_SHADER_RESOURCE;
    CheckHr(device_->CreateTexture2D(&d, nullptr, t.texture.Out()), "CreateTexture2D (depth)");
    // Depth-stencil textures take no initial data: the texels come by a copy.
    D3D11TestTexture source = MakeTexture(DXGI_FORMAT_R32_FLOAT, width, height, texels);
    context_->CopyResource(t.texture.Get(), source.texture.Get());
    D3D11_SHADER_RESOURCE_VIEW_DESC view{};
    view.Format = DXGI_FORMAT_R32_FLOAT;
    view.ViewDimension = D3D11_SRV_DIMENSION_TEXTURE2D;
    view.Texture2D.MipLevels = 1;
    CheckHr(device_->CreateShaderResourceView(t.texture.Get(), &view, t.shaderResourceView.Out()),
            "CreateShaderResourceView (depth)");
    return t;
}

D3D11TestTexture D3D11TestDevice::MakeTexture(DXGI_FORMAT format, uint32_t width, uint32_t height,
                                              const void* texels) {
    D3D11TestTexture t;
    t.format = format;
    t.width = width;
    t.height = height;
    D3D11_TEXTURE2D_DESC d{};
    d.Width = width;
    d.Height = height;
    d.MipLevels = 1;
    d.ArraySize = 1;
    d.Format = format;
    d.SampleDesc.Count = 1;
    d.Usage = D3D11_USAGE_DEFAULT;
    d.BindFlags = D3D11_BIND_SHADER_RESOURCE;
    D3D11_SUBRESOURCE_DATA data{};
    data.pSysMem = texels;
    data.SysMemPitch = width * InfoOf(format).bytesPerTexel;
    CheckHr(device_->CreateTexture2D(&d, &data, t.texture.Out()), "CreateTexture2D (input)");
    CheckHr(device_->CreateShaderResourceView(t.texture.Get(), nullptr, t.shaderResourceView.Out()),
            "CreateShaderResourceView (input)");
    return t;
}

D3D11TestTexture D3D11TestDevice::MakeRenderTarget(DXGI_FORMAT format, uint32_t width,
                                                   uint32_t height, uint32_t samples,
                                                   bool unorderedAccess) {
    D3D11TestTexture t;
    t.format = format;
    t.width = width;
    t.height = height;
    t.samples = samples;
    D3D11_TEXTURE2D_DESC d{};
    d.Width = width;
    d.Height = height;
    d.MipLevels = 1;
    d.ArraySize = 1;
    d.Format = format;
    d.SampleDesc.Count = samples;
    d.Usage = D3D11_USAGE_DEFAULT;
    d.BindFlags = D3D11_BIND_RENDER_TARGET | D3D11_BIND_SHADER_RESOURCE;
    if (unorderedAccess) d.BindFlags |= D3D11_BIND_UNORDERED_ACCESS;
    CheckHr(device_->CreateTexture2D(&d, nullptr, t.texture.Out()),
            "CreateTexture2D (render target)");
    CheckHr(device_->CreateRenderTargetView(t.texture.Get(), nullptr, t.renderTargetView.Out()),
            "CreateRenderTargetView");
    CheckHr(device_->CreateShaderResourceView(t.texture.Get(), nullptr, t.shaderResourceView.Out()),
            "CreateShaderResourceView (render target)");
    return t;
}

void D3D11TestDevice::Clear(D3D11TestTexture& t, const float colour[4]) {
    context_->ClearRenderTargetView(t.renderTargetView.Get(), colour);
}

ComRef<ID3D11Buffer> D3D11TestDevice::SizeConstants(const D3D11TestTexture& t) {
    const uint32_t size[4] = {t.width, t.height, t.samples, 0};
    D3D11_BUFFER_DESC cb{};
    cb.ByteWidth = sizeof(size);
    cb.Usage = D3D11_USAGE_IMMUTABLE;
    cb.BindFlags = D3D11_BIND_CONSTANT_BUFFER;
    D3D11_SUBRESOURCE_DATA cbData{size, 0, 0};
    ComRef<ID3D11Buffer> constants;
    CheckHr(device_->CreateBuffer(&cb, &cbData, constants.Out()), "CreateBuffer (sample size)");
    return constants;
}

void D3D11TestDevice::UploadSamples(D3D11TestTexture& t, const std::vector<float>& values) {
    ComRef<ID3D11Buffer> constants = SizeConstants(t);
    D3D11_BUFFER_DESC sb{};
    sb.ByteWidth = static_cast<UINT>(values.size() * sizeof(float));
    sb.Usage = D3D11_USAGE_IMMUTABLE;
    sb.BindFlags = D3D11_BIND_SHADER_RESOURCE;
    sb.MiscFlags = D3D11_RESOURCE_MISC_BUFFER_STRUCTURED;
    sb.StructureByteStride = sizeof(float);
    D3D11_SUBRESOURCE_DATA sbData{values.data(), 0, 0};
    ComRef<ID3D11Buffer> samples;
    CheckHr(device_->CreateBuffer(&sb, &sbData, samples.Out()), "CreateBuffer (sample values)");
    ComRef<ID3D11ShaderResourceView> samplesView;
    D3D11_SHADER_RESOURCE_VIEW_DESC sv{};
    sv.Format = DXGI_FORMAT_UNKNOWN;
    sv.ViewDimension = D3D11_SRV_DIMENSION_BUFFER;
    sv.Buffer.FirstElement = 0;
    sv.Buffer.NumElements = static_cast<UINT>(values.size());
    CheckHr(device_->CreateShaderResourceView(samples.Get(), &sv, samplesView.Out()),
            "CreateShaderResourceView (sample values)");
    // The full-screen triangle winds counter-clockwise, a back face to D3D11's default state.
    D3D11_RASTERIZER_DESC rd{};
    rd.FillMode = D3D11_FILL_SOLID;
    rd.CullMode = D3D11_CULL_NONE;
    rd.DepthClipEnable = TRUE;
    ComRef<ID3D11RasterizerState> raster;
    CheckHr(device_->CreateRasterizerState(&rd, raster.Out()), "CreateRasterizerState");
    ID3D11DeviceContext* c = context_.Get();
    c->RSSetState(raster.Get());
    c->IASetInputLayout(nullptr);
    c->IASetPrimitiveTopology(D3D11_PRIMITIVE_TOPOLOGY_TRIANGLELIST);
    c->VSSetShader(fullScreen_.Get(), nullptr, 0);
    c->PSSetShader(writeSample_.Get(), nullptr, 0);
    ID3D11Buffer* cbs[] = {constants.Get()};
    c->PSSetConstantBuffers(0, 1, cbs);
    ID3D11ShaderResourceView* srvs[] = {samplesView.Get()};
    c->PSSetShaderResources(0, 1, srvs);
    const D3D11_VIEWPORT viewport{0, 0, static_cast<float>(t.width), static_cast<float>(t.height),
                                  0, 1};
    c->RSSetViewports(1, &viewport);
    ID3D11RenderTargetView* rtv = t.renderTargetView.Get();
    c->OMSetRenderTargets(1, &rtv, nullptr);
    c->Draw(3, 0);
    // The tests' own state is theirs to set: the helper leaves nothing bound.
    c->ClearState();
}

std::vector<float> D3D11TestDevice::Read(ID3D11Texture2D* texture, uint32_t layer) {
    D3D11_TEXTURE2D_DESC d{};
    texture->GetDesc(&d);
    const FormatInfo info = InfoOf(d.Format);
    D3D11_TEXTURE2D_DESC s = d;
    s.ArraySize = 1;
    s.Usage = D3D11_USAGE_STAGING;
    s.BindFlags = 0;
    s.CPUAccessFlags = D3D11_CPU_ACCESS_READ;
    s.MiscFlags = 0;
    ComRef<ID3D11Texture2D> staging;
    CheckHr(device_->CreateTexture2D(&s, nullptr, staging.Out()), "CreateTexture2D (staging)");
    context_->CopySubresourceRegion(staging.Get(), 0, 0, 0, 0, texture,
                                    D3D11CalcSubresource(0, layer, d.MipLevels), nullptr);
    D3D11_MAPPED_SUBRESOURCE mapped{};
    CheckHr(context_->Map(staging.Get(), 0, D3D11_MAP_READ, 0, &mapped), "Map (staging)");
    std::vector<float> out(size_t{d.Width} * d.Height * info.channels);
    for (uint32_t y = 0; y < d.Height; ++y) {
        const auto* row = static_cast<const uint8_t*>(mapped.pData) + size_t{y} * mapped.RowPitch;
        for (uint32_t i = 0; i < d.Width * info.channels; ++i) {
            float& v = out[size_t{y} * d.Width * info.channels + i];
            if (info.unorm8) {
                v = static_cast<float>(row[i]) / 255.0f;
            } else if (info.half) {
                uint16_t h = 0;
                std::memcpy(&h, row + 2 * i, 2);
                v = HalfToFloat(h);
            } else {
                std::memcpy(&v, row + 4 * i, 4);
            }
        }
    }
    context_->Unmap(staging.Get(), 0);
    return out;
}

std::vector<float> D3D11TestDevice::ReadSamples(D3D11TestTexture& t) {
    const size_t count = size_t{t.width} * t.height * t.samples;
    ComRef<ID3D11Buffer> constants = SizeConstants(t);
    D3D11_BUFFER_DESC rb{};
    rb.ByteWidth = static_cast<UINT>(count * 16);
    rb.Usage = D3D11_USAGE_DEFAULT;
    rb.BindFlags = D3D11_BIND_UNORDERED_ACCESS;
    rb.MiscFlags = D3D11_RESOURCE_MISC_BUFFER_STRUCTURED;
    rb.StructureByteStride = 16;
    ComRef<ID3D11Buffer> readBack;
    CheckHr(device_->CreateBuffer(&rb, nullptr, readBack.Out()), "CreateBuffer (sample read-back)");
    ComRef<ID3D11UnorderedAccessView> readBackView;
    D3D11_UNORDERED_ACCESS_VIEW_DESC uv{};
    uv.Format = DXGI_FORMAT_UNKNOWN;
    uv.ViewDimension = D3D11_UAV_DIMENSION_BUFFER;
    uv.Buffer.NumElements = static_cast<UINT>(count);
    CheckHr(device_->CreateUnorderedAccessView(readBack.Get(), &uv, readBackView.Out()),
            "CreateUnorderedAccessView (sample read-back)");
    ID3D11DeviceContext* c = context_.Get();
    c->CSSetShader(readSamples_.Get(), nullptr, 0);
    ID3D11Buffer* cbs[] = {constants.Get()};
    c->CSSetConstantBuffers(0, 1, cbs);
    ID3D11ShaderResourceView* srvs[] = {nullptr, t.shaderResourceView.Get()};
    c->CSSetShaderResources(0, 2, srvs);
    ID3D11UnorderedAccessView* uavs[] = {readBackView.Get()};
    c->CSSetUnorderedAccessViews(0, 1, uavs, nullptr);
    c->Dispatch((t.width + 7) / 8, (t.height + 7) / 8, 1);
    c->ClearState();
    const std::vector<uint32_t> words = ReadBuffer(readBack.Get());
    std::vector<float> out(count * 4);
    std::memcpy(out.data(), words.data(), out.size() * sizeof(float));
    return out;
}

std::vector<uint32_t> D3D11TestDevice::ReadBuffer(ID3D11Buffer* buffer) {
    D3D11_BUFFER_DESC d{};
    buffer->GetDesc(&d);
    d.Usage = D3D11_USAGE_STAGING;
    d.BindFlags = 0;
    d.CPUAccessFlags = D3D11_CPU_ACCESS_READ;
    ComRef<ID3D11Buffer> staging;
    CheckHr(device_->CreateBuffer(&d, nullptr, staging.Out()), "CreateBuffer (staging)");
    context_->CopyResource(staging.Get(), buffer);
    D3D11_MAPPED_SUBRESOURCE mapped{};
    CheckHr(context_->Map(staging.Get(), 0, D3D11_MAP_READ, 0, &mapped), "Map (staging buffer)");
    std::vector<uint32_t> out(d.ByteWidth / sizeof(uint32_t));
    std::memcpy(out.data(), mapped.pData, out.size() * sizeof(uint32_t));
    context_->Unmap(staging.Get(), 0);
    return out;
}

}  // namespace hbao::testing
