#include "MiniEngine.h"

#include <cstdio>
#include <cstring>

namespace hbao::mini {

MiniEngine::MiniEngine(const EngineOptions& options)
    : device_(std::make_unique<RenderDevice>(options.device)) {
    vulkanDevice_.instance = device_->instance();
    vulkanDevice_.physicalDevice = device_->physicalDevice();
    vulkanDevice_.device = device_->device();
    vulkanDevice_.queueFamilyIndex = device_->queueFamily();
    vulkanDevice_.framesInFlight = 1;  // every frame is waited for
    vulkanDevice_.enableTimestamps = device_->timestampsSupported();
    StartPlugin(options);
}

MiniEngine::~MiniEngine() {
    if (device_) vkDeviceWaitIdle(device_->device());
    plugin_.ShutDown();
    renderer_.reset();
}

void MiniEngine::LoadScene(const GltfScene& scene) {
    if (renderer_) Check(vkDeviceWaitIdle(device_->device()), "vkDeviceWaitIdle");
    renderer_.reset();
    renderer_ = std::make_unique<SceneRenderer>(*device_, scene);
}

namespace {

vk::Texture AsTexture(const GpuImage& image, VkImageLayout layout) {
    vk::Texture t;
    t.image = image.image;
    t.view = image.view;
    t.format = image.format;
    t.layout = layout;
    t.info = {image.width, image.height, 1};
    return t;
}

}  // namespace

Result MiniEngine::RecordViews(VkCommandBuffer cb, const FrameRequest& request) {
    if (!renderer_ || !PassRegistered()) return NothingToRender();
    renderer_->Resize(request.width, request.height);
    renderer_->RecordScene(cb, request.camera);
    const FrameTargets& t = renderer_->targets();

    plugin::VulkanView view;
    view.commandBuffer = cb;
    view.input.depth.type = DepthType::HardwareDepths;
    view.input.depth.projection = request.camera.ForLibrary();
    view.input.depth.metersToViewSpaceUnits = 1.0f;
    view.input.depthTexture = AsTexture(t.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    view.input.secondDepthTexture =
        AsTexture(t.secondDepth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    if (request.gbufferNormals) {
        view.input.normals.enable = true;
        view.input.normals.worldToView = request.camera.WorldToViewForLibrary();
        view.input.normalTexture = AsTexture(t.normals, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    }
    return RenderViews(view, request, [&t](plugin::VulkanView& v, FrameImage image) {
        const GpuImage& target = image == FrameImage::AO             ? t.ao
                                 : image == FrameImage::DebugNormals ? t.debugNormals
                                                                     : t.composite;
        v.output.target = AsTexture(target, VK_IMAGE_LAYOUT_GENERAL);
    });
}

FrameResult MiniEngine::RenderFrame(const FrameRequest& request) {
    FrameResult result;
    VkCommandBuffer cb = device_->BeginCommands();
    try {
        result.status = RecordViews(cb, request);
        if (request.readBack && renderer_) renderer_->RecordReadback(cb);
        if (request.readBackNormals && renderer_) renderer_->RecordNormalsReadback(cb);
    } catch (...) {
        // Never submitted: nothing on the GPU uses it.
        vkFreeCommandBuffers(device_->device(), device_->commandPool(), 1, &cb);
        throw;
    }
    device_->SubmitAndWait(cb, {request.width, request.height});
    if (!result.status) return result;
    result.status = plugin_.GetTimings(&result.timings);
    if (result.status) result.status = plugin_.GetCoverage(&result.coverage);
    if (request.readBack) result.images = renderer_->ReadBack();
    if (request.readBackNormals) result.images.normals = renderer_->ReadBackNormals();
    return result;
}

}  // namespace hbao::mini
