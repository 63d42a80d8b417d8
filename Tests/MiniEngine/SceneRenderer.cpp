#include "SceneRenderer.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/gtc/packing.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "Scene.frag.h"
#include "Scene.vert.h"

namespace hbao::mini {

namespace {

struct DrawConstants {  // Shaders/SceneDraw.glsl
    float viewProjection[16];
    float baseColor[4];
    float cameraPosition[4];
};
static_assert(sizeof(DrawConstants) == 96);

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kNormalFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr float kSkyColour[4] = {0.55f, 0.7f, 0.9f, 1.0f};

// Sections of the readback buffer, each width * height * 4 bytes, in this order.
enum Section { kAO, kLit, kComposite, kDebugNormals, kDepth, kSecondDepth, kSectionCount };

VkShaderModule CreateModule(VkDevice device, const uint32_t* code, size_t bytes) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = bytes;
    info.pCode = code;
    VkShaderModule module = VK_NULL_HANDLE;
    Check(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule");
    return module;
}

VkRenderingAttachmentInfo Attachment(VkImageView view, VkImageLayout layout, VkClearValue clear) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = layout;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.clearValue = clear;
    return a;
}

}  // namespace

uint64_t ReadbackBytes(uint32_t width, uint32_t height) {
    return uint64_t{width} * height * 4 * kSectionCount;
}

std::string ReadbackRefusal(uint32_t width, uint32_t height, uint64_t maxAllocationBytes) {
    const uint64_t bytes = ReadbackBytes(width, height);
    if (bytes <= maxAllocationBytes) return {};
    const uint64_t texels = maxAllocationBytes / (4 * kSectionCount);
    auto side = static_cast<uint64_t>(std::sqrt(double(texels)));
    while (side * side > texels)
        --side;
    while ((side + 1) * (side + 1) <= texels)
        ++side;
    char text[320];
    std::snprintf(text, sizeof(text),
                  "a %ux%u frame: its readback buffer needs %llu bytes (%.2f GiB) in one "
                  "allocation, more than the device's maxMemoryAllocationSize, %llu bytes "
                  "(%.2f GiB); the largest square frame that fits is %llux%llu",
                  width, height, static_cast<unsigned long long>(bytes), double(bytes) / (1 << 30),
                  static_cast<unsigned long long>(maxAllocationBytes),
                  double(maxAllocationBytes) / (1 << 30), static_cast<unsigned long long>(side),
                  static_cast<unsigned long long>(side));
    return text;
}

SceneRenderer::SceneRenderer(RenderDevice& device, const GltfScene& scene)
    : device_(device), draws_(scene.draws) {
    try {
        // Host-visible geometry: the mini-engine's scenes are small and drawn a few times.
        const size_t vertexBytes = std::max<size_t>(scene.vertices.size(), 1) * sizeof(GltfVertex);
        const size_t indexBytes = std::max<size_t>(scene.indices.size(), 1) * sizeof(uint32_t);
        vertices_ = device_.CreateHostBuffer(vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        indices_ = device_.CreateHostBuffer(indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        if (!scene.vertices.empty())
            std::memcpy(vertices_.mapped, scene.vertices.data(),
                        scene.vertices.size() * sizeof(GltfVertex));
        if (!scene.indices.empty())
            std::memcpy(indices_.mapped, scene.indices.data(),
                        scene.indices.size() * sizeof(uint32_t));
        CreatePipelines();
    } catch (...) {
        Release();
        throw;
    }
}

SceneRenderer::~SceneRenderer() {
    Release();
}

void SceneRenderer::Release() {
    const VkDevice d = device_.device();
    DestroyTargets();
    if (gbufferPipeline_ != VK_NULL_HANDLE) vkDestroyPipeline(d, gbufferPipeline_, nullptr);
    if (depthOnlyPipeline_ != VK_NULL_HANDLE) vkDestroyPipeline(d, depthOnlyPipeline_, nullptr);
    if (layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(d, layout_, nullptr);
    gbufferPipeline_ = depthOnlyPipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    device_.Destroy(vertices_);
    device_.Destroy(indices_);
}

void SceneRenderer::CreatePipelines() {
    const VkDevice d = device_.device();
    VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                              sizeof(DrawConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    Check(vkCreatePipelineLayout(d, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");

    const VkShaderModule vert = CreateModule(d, kSpirv_SceneVert, sizeof(kSpirv_SceneVert));
    VkShaderModule frag = VK_NULL_HANDLE;
    try {
        frag = CreateModule(d, kSpirv_SceneFrag, sizeof(kSpirv_SceneFrag));
        VkPipelineShaderStageCreateInfo stages[2] = {
            {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
            {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
        stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
        stages[0].module = vert;
        stages[0].pName = "main";
        stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
        stages[1].module = frag;
        stages[1].pName = "main";
        VkVertexInputBindingDescription binding{0, sizeof(GltfVertex), VK_VERTEX_INPUT_RATE_VERTEX};
        VkVertexInputAttributeDescription attributes[2] = {
            {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GltfVertex, position)},
            {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GltfVertex, normal)}};
        VkPipelineVertexInputStateCreateInfo vertexInput{
            VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
        vertexInput.vertexBindingDescriptionCount = 1;
        vertexInput.pVertexBindingDescriptions = &binding;
        vertexInput.vertexAttributeDescriptionCount = 2;
        vertexInput.pVertexAttributeDescriptions = attributes;
        VkPipelineInputAssemblyStateCreateInfo assembly{
            VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
        assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
        VkPipelineViewportStateCreateInfo viewport{
            VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
        viewport.viewportCount = 1;
        viewport.scissorCount = 1;
        VkPipelineRasterizationStateCreateInfo raster{
            VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
        raster.polygonMode = VK_POLYGON_MODE_FILL;
        raster.cullMode = VK_CULL_MODE_NONE;  // glTF winding is not trusted (Scene.frag)
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{
            VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{
            VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
        depth.depthTestEnable = VK_TRUE;
        depth.depthWriteEnable = VK_TRUE;
        depth.depthCompareOp = VK_COMPARE_OP_GREATER;  // reversed-Z
        VkPipelineColorBlendAttachmentState blend[2] = {};
        for (auto& b : blend)
            b.colorWriteMask = 0xF;
        VkPipelineColorBlendStateCreateInfo colourBlend{
            VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
        colourBlend.attachmentCount = 2;
        colourBlend.pAttachments = blend;
        const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT,
                                                VK_DYNAMIC_STATE_SCISSOR};
        VkPipelineDynamicStateCreateInfo dynamic{
            VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
        dynamic.dynamicStateCount = 2;
        dynamic.pDynamicStates = dynamicStates;
        const VkFormat colourFormats[2] = {kNormalFormat, kColourFormat};
        VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
        rendering.colorAttachmentCount = 2;
        rendering.pColorAttachmentFormats = colourFormats;
        rendering.depthAttachmentFormat = kDepthFormat;

        VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
        info.pNext = &rendering;
        info.stageCount = 2;
        info.pStages = stages;
        info.pVertexInputState = &vertexInput;
        info.pInputAssemblyState = &assembly;
        info.pViewportState = &viewport;
        info.pRasterizationState = &raster;
        info.pMultisampleState = &multisample;
        info.pDepthStencilState = &depth;
        info.pColorBlendState = &colourBlend;
        info.pDynamicState = &dynamic;
        info.layout = layout_;
        Check(vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &gbufferPipeline_),
              "vkCreateGraphicsPipelines (G-buffer)");

        // The second layer: depth only, the vertex stage alone.
        rendering.colorAttachmentCount = 0;
        colourBlend.attachmentCount = 0;
        info.stageCount = 1;
        Check(vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, &depthOnlyPipeline_),
              "vkCreateGraphicsPipelines (second depth layer)");
    } catch (...) {
        vkDestroyShaderModule(d, vert, nullptr);
        if (frag != VK_NULL_HANDLE) vkDestroyShaderModule(d, frag, nullptr);
        throw;
    }
    vkDestroyShaderModule(d, vert, nullptr);
    vkDestroyShaderModule(d, frag, nullptr);
}

void SceneRenderer::DestroyTargets() {
    for (GpuImage* image :
         {&targets_.depth, &targets_.secondDepth, &targets_.normals, &targets_.lit,
          &targets_.composite, &targets_.ao, &targets_.debugNormals})
        device_.Destroy(*image);
    device_.Destroy(readback_);
    device_.Destroy(normalsReadback_);
    targets_ = FrameTargets{};
}

void SceneRenderer::Resize(uint32_t width, uint32_t height) {
    if (width == targets_.width && height == targets_.height) return;
    const std::string refused = ReadbackRefusal(width, height, device_.maxAllocationBytes());
    if (!refused.empty()) throw VulkanError(refused);
    Check(vkDeviceWaitIdle(device_.device()), "vkDeviceWaitIdle");
    DestroyTargets();
    constexpr VkImageUsageFlags readable =
        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    constexpr VkImageUsageFlags storage = VK_IMAGE_USAGE_STORAGE_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    targets_.width = width;
    targets_.height = height;
    targets_.depth = device_.CreateImage(kDepthFormat, width, height,
                                         readable | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    targets_.secondDepth = device_.CreateImage(
        kDepthFormat, width, height, readable | VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    targets_.normals = device_.CreateImage(kNormalFormat, width, height,
                                           readable | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
    targets_.lit = device_.CreateImage(kColourFormat, width, height,
                                       readable | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
    targets_.composite = device_.CreateImage(kColourFormat, width, height, storage);
    targets_.ao = device_.CreateImage(kColourFormat, width, height, storage);
    targets_.debugNormals = device_.CreateImage(kColourFormat, width, height, storage);
    readback_ = device_.CreateHostBuffer(VkDeviceSize{width} * height * 4 * kSectionCount,
                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

void SceneRenderer::RecordScene(VkCommandBuffer cb, const ViewCamera& camera) {
    const FrameTargets& t = targets_;
    constexpr VkImageAspectFlags colour = VK_IMAGE_ASPECT_COLOR_BIT;
    constexpr VkImageAspectFlags depth = VK_IMAGE_ASPECT_DEPTH_BIT;
    // Every frame redraws every target: what they held before is not needed.
    TransitionImage(cb, t.depth.image, depth, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    TransitionImage(cb, t.secondDepth.image, depth, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    TransitionImage(cb, t.normals.image, colour, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    TransitionImage(cb, t.lit.image, colour, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);

    const VkViewport viewport{0.0f, 0.0f, float(t.width), float(t.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {t.width, t.height}};
    DrawConstants constants{};
    const glm::mat4 viewProjection(camera.projection * camera.view);
    std::memcpy(constants.viewProjection, glm::value_ptr(viewProjection), sizeof(float) * 16);
    // An orthographic camera has no eye: a point far behind it along the view direction gives
    // the same side test for every visible surface.
    const glm::dvec3 eye = camera.orthographic ? camera.eye - camera.forward * 1e6 : camera.eye;
    constants.cameraPosition[0] = float(eye.x);
    constants.cameraPosition[1] = float(eye.y);
    constants.cameraPosition[2] = float(eye.z);
    const VkDeviceSize offset = 0;

    const auto drawAll = [&](bool staticOnly) {
        if (draws_.empty()) return;
        vkCmdBindVertexBuffers(cb, 0, 1, &vertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cb, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        for (const GltfDraw& draw : draws_) {
            if (staticOnly && draw.dynamic) continue;
            std::memcpy(constants.baseColor, draw.baseColor, sizeof(constants.baseColor));
            vkCmdPushConstants(cb, layout_,
                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(constants), &constants);
            vkCmdDrawIndexed(cb, draw.indexCount, 1, draw.firstIndex, 0, 0);
        }
    };

    VkClearValue farDepth{};
    farDepth.depthStencil = {0.0f, 0};  // reversed-Z: 0 is the far plane
    VkClearValue noNormal{}, sky{};
    std::memcpy(sky.color.float32, kSkyColour, sizeof(kSkyColour));
    VkRenderingAttachmentInfo colours[2] = {
        Attachment(t.normals.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, noNormal),
        Attachment(t.lit.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, sky)};
    VkRenderingAttachmentInfo depthAttachment =
        Attachment(t.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, farDepth);
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = scissor;
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 2;
    rendering.pColorAttachments = colours;
    rendering.pDepthAttachment = &depthAttachment;
    vkCmdBeginRendering(cb, &rendering);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, gbufferPipeline_);
    vkCmdSetViewport(cb, 0, 1, &viewport);
    vkCmdSetScissor(cb, 0, 1, &scissor);
    drawAll(false);
    vkCmdEndRendering(cb);

    depthAttachment.imageView = t.secondDepth.view;
    rendering.colorAttachmentCount = 0;
    rendering.pColorAttachments = nullptr;
    vkCmdBeginRendering(cb, &rendering);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, depthOnlyPipeline_);
    vkCmdSetViewport(cb, 0, 1, &viewport);
    vkCmdSetScissor(cb, 0, 1, &scissor);
    drawAll(true);
    vkCmdEndRendering(cb);

    TransitionImage(cb, t.depth.image, depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    TransitionImage(cb, t.secondDepth.image, depth,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    TransitionImage(cb, t.normals.image, colour, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    TransitionImage(cb, t.lit.image, colour, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    TransitionImage(cb, t.composite.image, colour, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkImageCopy copy{};
    copy.srcSubresource = {colour, 0, 0, 1};
    copy.dstSubresource = {colour, 0, 0, 1};
    copy.extent = {t.width, t.height, 1};
    vkCmdCopyImage(cb, t.lit.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.composite.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    TransitionImage(cb, t.composite.image, colour, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_GENERAL);
    // The AO targets start cleared to white: a view HBAO+ skips (r.HBAO.Enable 0) reads as no
    // occlusion rather than as stale memory.
    const VkClearColorValue white{{1.0f, 1.0f, 1.0f, 1.0f}};
    const VkImageSubresourceRange range{colour, 0, 1, 0, 1};
    for (const GpuImage* image : {&t.ao, &t.debugNormals}) {
        TransitionImage(cb, image->image, colour, VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_GENERAL);
        vkCmdClearColorImage(cb, image->image, VK_IMAGE_LAYOUT_GENERAL, &white, 1, &range);
    }
}

void SceneRenderer::RecordReadback(VkCommandBuffer cb) {
    const FrameTargets& t = targets_;
    const VkDeviceSize sectionBytes = VkDeviceSize{t.width} * t.height * 4;
    struct Source {
        const GpuImage* image;
        VkImageLayout layout;
        Section section;
    };
    const Source sources[] = {
        {&t.ao, VK_IMAGE_LAYOUT_GENERAL, kAO},
        {&t.lit, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kLit},
        {&t.composite, VK_IMAGE_LAYOUT_GENERAL, kComposite},
        {&t.debugNormals, VK_IMAGE_LAYOUT_GENERAL, kDebugNormals},
        {&t.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, kDepth},
        {&t.secondDepth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, kSecondDepth}};
    for (const Source& s : sources) {
        const VkImageAspectFlags aspect =
            s.section >= kDepth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
        TransitionImage(cb, s.image->image, aspect, s.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        VkBufferImageCopy region{};
        region.bufferOffset = sectionBytes * s.section;
        region.imageSubresource = {aspect, 0, 0, 1};
        region.imageExtent = {t.width, t.height, 1};
        vkCmdCopyImageToBuffer(cb, s.image->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               readback_.buffer, 1, &region);
        TransitionImage(cb, s.image->image, aspect, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.layout);
    }
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                         &toHost, 0, nullptr, 0, nullptr);
}

void SceneRenderer::RecordNormalsReadback(VkCommandBuffer cb) {
    const FrameTargets& t = targets_;
    if (normalsReadback_.buffer == VK_NULL_HANDLE) {
        normalsReadback_ = device_.CreateHostBuffer(VkDeviceSize{t.width} * t.height * 8,
                                                    VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    }
    const VkImageAspectFlags colour = VK_IMAGE_ASPECT_COLOR_BIT;
    TransitionImage(cb, t.normals.image, colour, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy region{};
    region.imageSubresource = {colour, 0, 0, 1};
    region.imageExtent = {t.width, t.height, 1};
    vkCmdCopyImageToBuffer(cb, t.normals.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           normalsReadback_.buffer, 1, &region);
    TransitionImage(cb, t.normals.image, colour, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                         &toHost, 0, nullptr, 0, nullptr);
}

Image<Float4> SceneRenderer::ReadBackNormals() const {
    const uint32_t w = targets_.width, h = targets_.height;
    Image<Float4> normals(w, h);
    const auto* bytes = static_cast<const uint8_t*>(normalsReadback_.mapped);
    for (size_t i = 0; i < normals.texels.size(); ++i) {
        uint16_t texel[4];
        std::memcpy(texel, bytes + 8 * i, 8);
        normals.texels[i] = {glm::unpackHalf1x16(texel[0]), glm::unpackHalf1x16(texel[1]),
                             glm::unpackHalf1x16(texel[2]), glm::unpackHalf1x16(texel[3])};
    }
    return normals;
}

FrameImages SceneRenderer::ReadBack() const {
    const uint32_t w = targets_.width, h = targets_.height;
    const size_t texels = size_t{w} * h;
    const auto* bytes = static_cast<const uint8_t*>(readback_.mapped);
    const auto rgba = [&](Section s) {
        Image<Float4> image(w, h);
        const uint8_t* p = bytes + texels * 4 * s;
        for (size_t i = 0; i < texels; ++i)
            image.texels[i] = {p[4 * i] / 255.0f, p[4 * i + 1] / 255.0f, p[4 * i + 2] / 255.0f,
                               p[4 * i + 3] / 255.0f};
        return image;
    };
    FrameImages images;
    images.ao = Image<double>(w, h);
    const uint8_t* ao = bytes + texels * 4 * kAO;
    for (size_t i = 0; i < texels; ++i)
        images.ao.texels[i] = ao[4 * i] / 255.0;
    images.lit = rgba(kLit);
    images.composite = rgba(kComposite);
    images.debugNormals = rgba(kDebugNormals);
    const auto depthSection = [&](Section s) {
        Image<double> image(w, h);
        const auto* d = reinterpret_cast<const float*>(bytes + texels * 4 * s);
        for (size_t i = 0; i < texels; ++i)
            image.texels[i] = d[i];
        return image;
    };
    images.depth = depthSection(kDepth);
    images.secondDepth = depthSection(kSecondDepth);
    return images;
}

}  // namespace hbao::mini
