// A scene test's frame through the D3D12 context (native D3D12 from libvkd3d-utils over lavapipe,
// the validation layer under it), on the inputs the Vulkan mini-engine gave the plugin: its depth
// buffers, G-buffer normals, camera and the case's parameters. SceneTests.cpp compares the result
// with what the plugin drew on Vulkan.
#pragma once

#include <hbao/HBAO.h>

#include <memory>
#include <string>

#include "SceneRenderer.h"

namespace hbao::scenetests {

struct D3D12SceneInputs {
    const mini::FrameImages* images = nullptr;  // depth, secondDepth, normals (if used), lit
    Projection projection;
    bool givenNormals = false;
    Matrix4 worldToView;
    Parameters parameters;
    // The output as the plugin wrote it: the AO view (overwrite, with the case's debug view),
    // the main view (multiplied over the lit image) or the normals debug view.
    enum class View { AO, Composite, DebugNormals } view = View::AO;
    RenderMask renderMask = RenderMask::AmbientOcclusion;
};

class D3D12SceneRunner {
public:
    D3D12SceneRunner();
    ~D3D12SceneRunner();
    // Empty when the device and the context came up; otherwise why not.
    const std::string& error() const { return error_; }
    // The output, RGBA (row-major); false with *why on any refusal or validation message.
    bool Render(const D3D12SceneInputs& inputs, mini::Image<mini::Float4>* out, std::string* why);

private:
    struct State;
    std::unique_ptr<State> state_;
    std::string error_;
};

}  // namespace hbao::scenetests
