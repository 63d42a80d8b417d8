// An ID3D11Device that forwards every call to a real one and reports typed UAV loads of the
// library's three output formats (D3D11_FEATURE_FORMAT_SUPPORT2), which neither wine driver
// reports: wined3d does not implement the query, DXVK 2.6 on lavapipe answers none. With it the
// D3D11 context takes the path on which the compute passes write the output through a UAV, which
// no test could run otherwise. wined3d runs a typed UAV load of these formats as a GL image load,
// which llvmpipe implements; the test that uses it compares the result with the composite's.
#pragma once

// clang-format off
#include <windows.h>
#include <d3d11.h>
// clang-format on

namespace hbao::testing {

class TypedUavLoadsDevice final : public ID3D11Device {
public:
    explicit TypedUavLoadsDevice(ID3D11Device* real) : real_(real) { real_->AddRef(); }
    TypedUavLoadsDevice(const TypedUavLoadsDevice&) = delete;
    TypedUavLoadsDevice& operator=(const TypedUavLoadsDevice&) = delete;

    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID iid, void** out) override {
        if (iid == __uuidof(ID3D11Device) || iid == __uuidof(IUnknown)) {
            *out = static_cast<ID3D11Device*>(this);
            AddRef();
            return S_OK;
        }
        return real_->QueryInterface(iid, out);
    }
    ULONG STDMETHODCALLTYPE AddRef() override { return ++references_; }
    ULONG STDMETHODCALLTYPE Release() override {
        const ULONG left = --references_;
        if (left == 0) {
            real_->Release();
            delete this;
        }
        return left;
    }

    HRESULT STDMETHODCALLTYPE CheckFeatureSupport(D3D11_FEATURE feature, void* data,
                                                  UINT size) override {
        if (feature != D3D11_FEATURE_FORMAT_SUPPORT2 ||
            size != sizeof(D3D11_FEATURE_DATA_FORMAT_SUPPORT2)) {
            return real_->CheckFeatureSupport(feature, data, size);
        }
        auto* support = static_cast<D3D11_FEATURE_DATA_FORMAT_SUPPORT2*>(data);
        if (FAILED(real_->CheckFeatureSupport(feature, data, size))) support->OutFormatSupport2 = 0;
        switch (support->InFormat) {
            case DXGI_FORMAT_R8G8B8A8_UNORM:
            case DXGI_FORMAT_R16G16B16A16_FLOAT:
            case DXGI_FORMAT_R32G32B32A32_FLOAT:
                support->OutFormatSupport2 |= D3D11_FORMAT_SUPPORT2_UAV_TYPED_LOAD;
                break;
            default:
                break;
        }
        return S_OK;
    }

    HRESULT STDMETHODCALLTYPE CreateBuffer(const D3D11_BUFFER_DESC* pDesc,
                                           const D3D11_SUBRESOURCE_DATA* pInitialData,
                                           ID3D11Buffer** ppBuffer) override {
        return real_->CreateBuffer(pDesc, pInitialData, ppBuffer);
    }
    HRESULT STDMETHODCALLTYPE CreateTexture1D(const D3D11_TEXTURE1D_DESC* pDesc,
                                              const D3D11_SUBRESOURCE_DATA* pInitialData,
                                              ID3D11Texture1D** ppTexture1D) override {
        return real_->CreateTexture1D(pDesc, pInitialData, ppTexture1D);
    }
    HRESULT STDMETHODCALLTYPE CreateTexture2D(const D3D11_TEXTURE2D_DESC* pDesc,
                                              const D3D11_SUBRESOURCE_DATA* pInitialData,
                                              ID3D11Texture2D** ppTexture2D) override {
        return real_->CreateTexture2D(pDesc, pInitialData, ppTexture2D);
    }
    HRESULT STDMETHODCALLTYPE CreateTexture3D(const D3D11_TEXTURE3D_DESC* pDesc,
                                              const D3D11_SUBRESOURCE_DATA* pInitialData,
                                              ID3D11Texture3D** ppTexture3D) override {
        return real_->CreateTexture3D(pDesc, pInitialData, ppTexture3D);
    }
    HRESULT STDMETHODCALLTYPE CreateShaderResourceView(
        ID3D11Resource* pResource, const D3D11_SHADER_RESOURCE_VIEW_DESC* pDesc,
        ID3D11ShaderResourceView** ppSRView) override {
        return real_->CreateShaderResourceView(pResource, pDesc, ppSRView);
    }
    HRESULT STDMETHODCALLTYPE CreateUnorderedAccessView(
        ID3D11Resource* pResource, const D3D11_UNORDERED_ACCESS_VIEW_DESC* pDesc,
        ID3D11UnorderedAccessView** ppUAView) override {
        return real_->CreateUnorderedAccessView(pResource, pDesc, ppUAView);
    }
    HRESULT STDMETHODCALLTYPE CreateRenderTargetView(ID3D11Resource* pResource,
                                                     const D3D11_RENDER_TARGET_VIEW_DESC* pDesc,
                                                     ID3D11RenderTargetView** ppRTView) override {
        return real_->CreateRenderTargetView(pResource, pDesc, ppRTView);
    }
    HRESULT STDMETHODCALLTYPE
    CreateDepthStencilView(ID3D11Resource* pResource, const D3D11_DEPTH_STENCIL_VIEW_DESC* pDesc,
                           ID3D11DepthStencilView** ppDepthStencilView) override {
        return real_->CreateDepthStencilView(pResource, pDesc, ppDepthStencilView);
    }
    HRESULT STDMETHODCALLTYPE CreateInputLayout(const D3D11_INPUT_ELEMENT_DESC* pInputElementDescs,
                                                UINT NumElements,
                                                const void* pShaderBytecodeWithInputSignature,
                                                SIZE_T BytecodeLength,
                                                ID3D11InputLayout** ppInputLayout) override {
        return real_->CreateInputLayout(pInputElementDescs, NumElements,
                                        pShaderBytecodeWithInputSignature, BytecodeLength,
                                        ppInputLayout);
    }
    HRESULT STDMETHODCALLTYPE CreateVertexShader(const void* pShaderBytecode, SIZE_T BytecodeLength,
                                                 ID3D11ClassLinkage* pClassLinkage,
                                                 ID3D11VertexShader** ppVertexShader) override {
        return real_->CreateVertexShader(pShaderBytecode, BytecodeLength, pClassLinkage,
                                         ppVertexShader);
    }
    HRESULT STDMETHODCALLTYPE CreateGeometryShader(
        const void* pShaderBytecode, SIZE_T BytecodeLength, ID3D11ClassLinkage* pClassLinkage,
        ID3D11GeometryShader** ppGeometryShader) override {
        return real_->CreateGeometryShader(pShaderBytecode, BytecodeLength, pClassLinkage,
                                           ppGeometryShader);
    }
    HRESULT STDMETHODCALLTYPE CreateGeometryShaderWithStreamOutput(
        const void* pShaderBytecode, SIZE_T BytecodeLength,
        const D3D11_SO_DECLARATION_ENTRY* pSODeclaration, UINT NumEntries,
        const UINT* pBufferStrides, UINT NumStrides, UINT RasterizedStream,
        ID3D11ClassLinkage* pClassLinkage, ID3D11GeometryShader** ppGeometryShader) override {
        return real_->CreateGeometryShaderWithStreamOutput(
            pShaderBytecode, BytecodeLength, pSODeclaration, NumEntries, pBufferStrides, NumStrides,
            RasterizedStream, pClassLinkage, ppGeometryShader);
    }
    HRESULT STDMETHODCALLTYPE CreatePixelShader(const void* pShaderBytecode, SIZE_T BytecodeLength,
                                                ID3D11ClassLinkage* pClassLinkage,
                                                ID3D11PixelShader** ppPixelShader) override {
        return real_->CreatePixelShader(pShaderBytecode, BytecodeLength, pClassLinkage,
                                        ppPixelShader);
    }
    HRESULT STDMETHODCALLTYPE CreateHullShader(const void* pShaderBytecode, SIZE_T BytecodeLength,
                                               ID3D11ClassLinkage* pClassLinkage,
                                               ID3D11HullShader** ppHullShader) override {
        return real_->CreateHullShader(pShaderBytecode, BytecodeLength, pClassLinkage,
                                       ppHullShader);
    }
    HRESULT STDMETHODCALLTYPE CreateDomainShader(const void* pShaderBytecode, SIZE_T BytecodeLength,
                                                 ID3D11ClassLinkage* pClassLinkage,
                                                 ID3D11DomainShader** ppDomainShader) override {
        return real_->CreateDomainShader(pShaderBytecode, BytecodeLength, pClassLinkage,
                                         ppDomainShader);
    }
    HRESULT STDMETHODCALLTYPE CreateComputeShader(const void* pShaderBytecode,
                                                  SIZE_T BytecodeLength,
                                                  ID3D11ClassLinkage* pClassLinkage,
                                                  ID3D11ComputeShader** ppComputeShader) override {
        return real_->CreateComputeShader(pShaderBytecode, BytecodeLength, pClassLinkage,
                                          ppComputeShader);
    }
    HRESULT STDMETHODCALLTYPE CreateClassLinkage(ID3D11ClassLinkage** ppLinkage) override {
        return real_->CreateClassLinkage(ppLinkage);
    }
    HRESULT STDMETHODCALLTYPE CreateBlendState(const D3D11_BLEND_DESC* pBlendStateDesc,
                                               ID3D11BlendState** ppBlendState) override {
        return real_->CreateBlendState(pBlendStateDesc, ppBlendState);
    }
    HRESULT STDMETHODCALLTYPE
    CreateDepthStencilState(const D3D11_DEPTH_STENCIL_DESC* pDepthStencilDesc,
                            ID3D11DepthStencilState** ppDepthStencilState) override {
        return real_->CreateDepthStencilState(pDepthStencilDesc, ppDepthStencilState);
    }
    HRESULT STDMETHODCALLTYPE
    CreateRasterizerState(const D3D11_RASTERIZER_DESC* pRasterizerDesc,
                          ID3D11RasterizerState** ppRasterizerState) override {
        return real_->CreateRasterizerState(pRasterizerDesc, ppRasterizerState);
    }
    HRESULT STDMETHODCALLTYPE CreateSamplerState(const D3D11_SAMPLER_DESC* pSamplerDesc,
                                                 ID3D11SamplerState** ppSamplerState) override {
        return real_->CreateSamplerState(pSamplerDesc, ppSamplerState);
    }
    HRESULT STDMETHODCALLTYPE CreateQuery(const D3D11_QUERY_DESC* pQueryDesc,
                                          ID3D11Query** ppQuery) override {
        return real_->CreateQuery(pQueryDesc, ppQuery);
    }
    HRESULT STDMETHODCALLTYPE CreatePredicate(const D3D11_QUERY_DESC* pPredicateDesc,
                                              ID3D11Predicate** ppPredicate) override {
        return real_->CreatePredicate(pPredicateDesc, ppPredicate);
    }
    HRESULT STDMETHODCALLTYPE CreateCounter(const D3D11_COUNTER_DESC* pCounterDesc,
                                            ID3D11Counter** ppCounter) override {
        return real_->CreateCounter(pCounterDesc, ppCounter);
    }
    HRESULT STDMETHODCALLTYPE
    CreateDeferredContext(UINT ContextFlags, ID3D11DeviceContext** ppDeferredContext) override {
        return real_->CreateDeferredContext(ContextFlags, ppDeferredContext);
    }
    HRESULT STDMETHODCALLTYPE OpenSharedResource(HANDLE hResource, REFIID ReturnedInterface,
                                                 void** ppResource) override {
        return real_->OpenSharedResource(hResource, ReturnedInterface, ppResource);
    }
    HRESULT STDMETHODCALLTYPE CheckFormatSupport(DXGI_FORMAT Format,
                                                 UINT* pFormatSupport) override {
        return real_->CheckFormatSupport(Format, pFormatSupport);
    }
    HRESULT STDMETHODCALLTYPE CheckMultisampleQualityLevels(DXGI_FORMAT Format, UINT SampleCount,
                                                            UINT* pNumQualityLevels) override {
        return real_->CheckMultisampleQualityLevels(Format, SampleCount, pNumQualityLevels);
    }
    void STDMETHODCALLTYPE CheckCounterInfo(D3D11_COUNTER_INFO* pCounterInfo) override {
        real_->CheckCounterInfo(pCounterInfo);
    }
    HRESULT STDMETHODCALLTYPE CheckCounter(const D3D11_COUNTER_DESC* pDesc,
                                           D3D11_COUNTER_TYPE* pType, UINT* pActiveCounters,
                                           LPSTR szName, UINT* pNameLength, LPSTR szUnits,
                                           UINT* pUnitsLength, LPSTR szDescription,
                                           UINT* pDescriptionLength) override {
        return real_->CheckCounter(pDesc, pType, pActiveCounters, szName, pNameLength, szUnits,
                                   pUnitsLength, szDescription, pDescriptionLength);
    }
    HRESULT STDMETHODCALLTYPE GetPrivateData(REFGUID guid, UINT* pDataSize, void* pData) override {
        return real_->GetPrivateData(guid, pDataSize, pData);
    }
    HRESULT STDMETHODCALLTYPE SetPrivateData(REFGUID guid, UINT DataSize,
                                             const void* pData) override {
        return real_->SetPrivateData(guid, DataSize, pData);
    }
    HRESULT STDMETHODCALLTYPE SetPrivateDataInterface(REFGUID guid,
                                                      const IUnknown* pData) override {
        return real_->SetPrivateDataInterface(guid, pData);
    }
    D3D_FEATURE_LEVEL STDMETHODCALLTYPE GetFeatureLevel() override {
        return real_->GetFeatureLevel();
    }
    UINT STDMETHODCALLTYPE GetCreationFlags() override { return real_->GetCreationFlags(); }
    HRESULT STDMETHODCALLTYPE GetDeviceRemovedReason() override {
        return real_->GetDeviceRemovedReason();
    }
    void STDMETHODCALLTYPE GetImmediateContext(ID3D11DeviceContext** ppImmediateContext) override {
        real_->GetImmediateContext(ppImmediateContext);
    }
    HRESULT STDMETHODCALLTYPE SetExceptionMode(UINT RaiseFlags) override {
        return real_->SetExceptionMode(RaiseFlags);
    }
    UINT STDMETHODCALLTYPE GetExceptionMode() override { return real_->GetExceptionMode(); }

private:
    ~TypedUavLoadsDevice() = default;
    ID3D11Device* real_;
    ULONG references_ = 1;
};

}  // namespace hbao::testing
