// Runs the CPU reference on a procedural scene: the glue every reference test needs.
#pragma once

#include <gtest/gtest.h>

#include <glm/matrix.hpp>

#include "ProceduralScene.h"
#include "Reference/Reference.h"

namespace hbao::testing {

struct ReferenceRun {
    scenes::RenderedScene scene;
    reference::Intermediates passes;
    reference::Image<reference::Float4> output;
    Result result;
};

struct RunOptions {
    scenes::RenderOptions render;
    DepthType depthType = DepthType::HardwareDepths;
    float metersToViewSpaceUnits = 1.0f;
    bool inputNormals = false;
    bool provideSecondLayer = false;
    Viewport viewport;
    OutputDesc output;
    reference::Float4 outputClear{0.25f, 0.5f, 0.75f, 0.5f};
    uint32_t outputSampleCount = 1;
};

inline ReferenceRun RunReference(const scenes::Scene& scene, const scenes::Camera& camera,
                                 const Parameters& parameters, const RunOptions& options = {}) {
    ReferenceRun run;
    run.scene = scenes::Render(scene, camera, options.render);
    reference::Inputs inputs;
    inputs.depth.type = options.depthType;
    inputs.depth.projection = scenes::ToProjection(camera);
    inputs.depth.metersToViewSpaceUnits = options.metersToViewSpaceUnits;
    inputs.depth.viewport = options.viewport;
    const bool view = options.depthType == DepthType::ViewDepths;
    inputs.depthTexture = view ? &run.scene.viewDepth : &run.scene.hardwareDepth;
    if (options.provideSecondLayer) {
        inputs.secondDepthTexture =
            view ? &run.scene.secondViewDepth : &run.scene.secondHardwareDepth;
    }
    if (options.inputNormals) {
        inputs.normals.enable = true;
        inputs.normals.worldToView = scenes::ToMatrix4(camera.view);
        inputs.normals.decodeScale = 2.0f;
        inputs.normals.decodeBias = -1.0f;
        inputs.normalTexture = &run.scene.worldNormals;
    }
    run.output =
        reference::Image<reference::Float4>(options.render.width, options.render.height,
                                            options.outputSampleCount, options.outputClear);
    reference::Output output{options.output, &run.output};
    run.result = reference::Render(inputs, parameters, output, &run.passes);
    return run;
}

// A camera looking at the origin region of the scenes from a typical eye height.
inline scenes::Camera DefaultCamera(scenes::Convention convention, double aspect = 1.0) {
    return scenes::LookAt(convention, {0.0, 2.0, -4.0}, {0.0, 0.5, 2.0}, 60.0, aspect, 0.1, 100.0);
}

inline double MaxAbsDifference(const reference::Image<double>& a,
                               const reference::Image<double>& b) {
    double worst = 0.0;
    for (size_t i = 0; i < a.texels.size(); ++i)
        worst = std::max(worst, std::abs(a.texels[i] - b.texels[i]));
    return worst;
}

inline double Mean(const reference::Image<double>& a) {
    double sum = 0.0;
    for (double v : a.texels)
        sum += v;
    return sum / static_cast<double>(a.texels.size());
}

}  // namespace hbao::testing
