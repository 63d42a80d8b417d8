// The mini-engine's renderer: the glTF scene's triangles drawn once into a G-buffer (D32 depth,
// world normals, a lit colour image) and once more, without the dynamic nodes, into a second
// depth buffer: the static geometry behind the figure, HBAO+'s second depth layer. Size-dependent
// targets are kept apart from the scene's buffers and pipelines, and rebuilt only on a resize.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "GltfScene.h"
#include "Image.h"
#include "RenderDevice.h"
#include "ViewCamera.h"

namespace hbao::mini {

struct FrameTargets {
    uint32_t width = 0, height = 0;
    GpuImage depth;         // D32, reversed-Z
    GpuImage secondDepth;   // D32, static geometry only
    GpuImage normals;       // RGBA16F world normals (decode scale 1, bias 0), 0 over the sky
    GpuImage lit;           // RGBA8 lit colour
    GpuImage composite;     // RGBA8 storage: the lit image, then HBAO+ multiplies over it
    GpuImage ao;            // RGBA8 storage: HBAO+ writes the AO here
    GpuImage debugNormals;  // RGBA8 storage: HBAO+'s normals debug view
};

// What a frame read back: 8-bit images as HBAO+ and the renderer left them, as floats in [0,1].
struct FrameImages {
    Image<double> ao;
    Image<Float4> lit, composite, debugNormals;
    Image<double> depth;        // the hardware depth buffer (reversed-Z)
    Image<double> secondDepth;  // the second layer's (static geometry only)
    Image<Float4> normals;      // the G-buffer's world normals (RGBA16F, 0 over the sky)
};

// The readback buffer of a frame: every target's texels, 4 bytes each, in one allocation.
uint64_t ReadbackBytes(uint32_t width, uint32_t height);
// Empty when the readback buffer of a width x height frame fits one allocation of
// `maxAllocationBytes` (the device's maxMemoryAllocationSize); else the refusal, naming the size,
// the bytes needed, the limit and the largest square frame that fits.
std::string ReadbackRefusal(uint32_t width, uint32_t height, uint64_t maxAllocationBytes);

class SceneRenderer {
public:
    SceneRenderer(RenderDevice& device, const GltfScene& scene);  // throws VulkanError
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // Throws VulkanError (ReadbackRefusal's message) before anything is freed or made when the
    // frame's readback buffer exceeds the device's largest allocation.
    void Resize(uint32_t width, uint32_t height);
    const FrameTargets& targets() const { return targets_; }

    // Draws the scene and leaves: depth, second depth and normals shader-readable
    // (DEPTH_STENCIL_READ_ONLY_OPTIMAL / SHADER_READ_ONLY_OPTIMAL), the lit image copied into
    // `composite`, and composite, ao and debugNormals in GENERAL for HBAO+'s compute passes.
    void RecordScene(VkCommandBuffer commandBuffer, const ViewCamera& camera);
    // Copies every target into host buffers (after HBAO+ has written its outputs).
    void RecordReadback(VkCommandBuffer commandBuffer);
    // Valid once the command buffer of RecordReadback has completed.
    FrameImages ReadBack() const;
    // The G-buffer's normals into a host buffer of their own (made on first use, 8 bytes a
    // texel), for tests that hand another backend the same inputs; read with ReadBackNormals.
    void RecordNormalsReadback(VkCommandBuffer commandBuffer);
    Image<Float4> ReadBackNormals() const;

private:
    void CreatePipelines();
    void DestroyTargets();
    void Release();

    RenderDevice& device_;
    std::vector<GltfDraw> draws_;
    GpuBuffer vertices_, indices_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkPipeline gbufferPipeline_ = VK_NULL_HANDLE;
    VkPipeline depthOnlyPipeline_ = VK_NULL_HANDLE;
    FrameTargets targets_;
    GpuBuffer readback_;
    GpuBuffer normalsReadback_;
};

}  // namespace hbao::mini
