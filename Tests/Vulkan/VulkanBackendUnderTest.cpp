// The Vulkan backend under test: lavapipe (or the GPU present) with the Khronos validation layer.
#include <hbao/Vulkan.h>

#include <cstring>

#include "../Conformance/BackendUnderTest.h"
#include "RHI/Vulkan/VulkanContext.h"
#include "RHI/Vulkan/VulkanConversions.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

VkFormat ToVulkan(OutputFormat f) {
    switch (f) {
        case OutputFormat::RGBA32F:
            return VK_FORMAT_R32G32B32A32_SFLOAT;
        case OutputFormat::RGBA16F:
            return VK_FORMAT_R16G16B16A16_SFLOAT;
        case OutputFormat::RGBA8:
            return VK_FORMAT_R8G8B8A8_UNORM;
    }
    return VK_FORMAT_UNDEFINED;
}

class VulkanBackend final : public BackendUnderTest {
public:
    ~VulkanBackend() override {
        ReleaseFrame();
        ReleaseContext();
    }
    std::string Name() const override { return "Vulkan"; }
    std::string Describe() const override { return "Vulkan on " + device_.deviceName(); }
    std::string DeviceError() const override { return device_.ok() ? "" : device_.error(); }

    Result CreateContext(const ContextOptions& options) override {
        ReleaseContext();
        vk::ContextCreateInfo info;
        info.instance = device_.instance();
        info.physicalDevice = device_.physicalDevice();
        info.device = device_.device();
        info.queueFamilyIndex = device_.queueFamily();
        info.enableTimestamps = options.timestamps;
        info.blurPasses = options.blurPasses;
        return vk::CreateContext(info, &context_);
    }
    void ReleaseContext() override {
        if (context_ != nullptr) context_->Release();
        context_ = nullptr;
    }
    ContextBase* Context() override { return context_; }
    Result GetTimings(PassTimings* t) override { return context_->GetTimings(t); }
    Result GetCallTimings(uint64_t call, PassTimings* t) override {
        return context_->GetCallTimings(call, t);
    }
    // Every Submit of the test device waits for its fence.
    void WaitIdle() override {}

    Result Render(const TestFrame& frame, const Parameters& parameters) override {
        ReleaseFrame();
        VulkanTestDevice& d = device_;
        const DepthImage& di = frame.depthImage;
        const uint32_t w = di.width, h = di.height;
        depth_ = Upload(di);
        vk::InputData input;
        input.depth = frame.depth;
        input.depthTexture = {depth_.image, depth_.view, depth_.format, LayoutOf(di),
                              TextureInfo{w, h, di.samples}};
        if (frame.secondDepthImage.texels != nullptr) {
            second_ = Upload(frame.secondDepthImage);
            input.secondDepthTexture = {second_.image, second_.view, second_.format,
                                        LayoutOf(frame.secondDepthImage),
                                        TextureInfo{w, h, frame.secondDepthImage.samples}};
        }
        if (frame.normalTexels != nullptr) {
            normals_ =
                d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
            d.Upload(normals_, frame.normalTexels->data(), frame.normalTexels->size() * 16,
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
            input.normals = frame.normals;
            input.normalTexture = {normals_.image,
                                   normals_.view,
                                   VK_FORMAT_R32G32B32A32_SFLOAT,
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                   {w, h, 1}};
        }
        const VkFormat outFormat = ToVulkan(frame.outputFormat);
        out_ = d.CreateImage(outFormat, w, h,
                             VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                             frame.outputSamples);
        const reference::Float4& k = frame.outputClear;
        const float clear[4] = {k.r, k.g, k.b, k.a};
        d.Clear(out_, clear, VK_IMAGE_LAYOUT_GENERAL);
        vk::OutputData output;
        output.desc = frame.output;
        output.target = {
            out_.image, out_.view, outFormat, VK_IMAGE_LAYOUT_GENERAL, {w, h, frame.outputSamples}};
        Result result;
        d.Submit([&](VkCommandBuffer cb) {
            result = context_->RenderAO(cb, input, parameters, output);
        });
        return result;
    }

    void ReleaseFrame() override {
        for (TestImage* image : {&depth_, &second_, &normals_, &out_}) {
            if (image->image != VK_NULL_HANDLE) device_.Destroy(*image);
            *image = TestImage{};
        }
    }

    std::vector<float> ReadOutput() override {
        if (out_.samples > 1) return device_.DownloadSamples(out_, VK_IMAGE_LAYOUT_GENERAL);
        return device_.Download(out_.image, out_.format, out_.width, out_.height, 0,
                                VK_IMAGE_LAYOUT_GENERAL);
    }

    // A depth format is read through its depth aspect (the test device reads colour images
    // only): what a D32 upload of NaN or out-of-range values turned into on this driver.
    std::vector<float> ReadStoredDepth() override {
        if (depth_.format != VK_FORMAT_D32_SFLOAT) {
            return device_.Download(depth_.image, depth_.format, depth_.width, depth_.height, 0,
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        }
        const VkImageLayout layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
        VulkanTestDevice& d = device_;
        const size_t bytes = size_t{depth_.width} * depth_.height * 4;
        VulkanTestDevice::HelperBuffer buffer =
            d.CreateHostBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        d.Submit([&](VkCommandBuffer cb) {
            VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
            b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
            b.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
            b.oldLayout = layout;
            b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
            b.image = depth_.image;
            b.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                                 VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
            VkBufferImageCopy region{};
            region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
            region.imageExtent = {depth_.width, depth_.height, 1};
            vkCmdCopyImageToBuffer(cb, depth_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   buffer.buffer, 1, &region);
            b.srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
            b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT;
            b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            b.newLayout = layout;
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT,
                                 VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0, nullptr, 1,
                                 &b);
            VkMemoryBarrier host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
            host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
            vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0,
                                 1, &host, 0, nullptr, 0, nullptr);
        });
        std::vector<float> out(bytes / 4);
        std::memcpy(out.data(), buffer.mapped, bytes);
        d.DestroyHostBuffer(buffer);
        return out;
    }

    const core::InternalTarget* FindTarget(core::TargetId id) override {
        const vk::TargetImage* t = Target(id);
        return t != nullptr ? &t->desc : nullptr;
    }
    std::vector<float> ReadTarget(core::TargetId id, uint32_t layer) override {
        const vk::TargetImage* t = Target(id);
        if (t == nullptr) return {};
        return device_.Download(t->image, vk::ToVkFormat(t->desc.format), t->desc.width,
                                t->desc.height, layer, VK_IMAGE_LAYOUT_GENERAL);
    }
    bool ReadTiles(std::vector<uint32_t>* keys, uint32_t* tileCount) override {
        const vk::TargetSet* set = vk::LastTargetSet(context_);
        if (set == nullptr || set->tiles == VK_NULL_HANDLE) return false;
        *tileCount = set->tileCount;
        *keys = device_.DownloadBuffer(set->tiles, set->tileCount * 2 * sizeof(uint32_t));
        return true;
    }

    std::vector<std::string> TakeMessages() override {
        std::vector<std::string> m = device_.validationMessages();
        device_.ClearValidationMessages();
        return m;
    }

private:
    static VkImageLayout LayoutOf(const DepthImage& di) {
        return di.format == DepthFormat::D32 ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL
                                             : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    }
    // Multisampled depth comes as an R32F colour image filled per sample by a test shader (a
    // depth format cannot be written that way); the backend reads either kind.
    TestImage Upload(const DepthImage& di) {
        const VkFormat format =
            di.format == DepthFormat::D32 ? VK_FORMAT_D32_SFLOAT : VK_FORMAT_R32_SFLOAT;
        if (di.samples > 1) {
            TestImage image = device_.CreateImage(
                format, di.width, di.height,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT, di.samples);
            device_.UploadSamples(image, *di.texels, 1, LayoutOf(di));
            return image;
        }
        TestImage image =
            device_.CreateImage(format, di.width, di.height, VK_IMAGE_USAGE_SAMPLED_BIT);
        device_.Upload(image, di.texels->data(), di.texels->size() * 4, LayoutOf(di));
        return image;
    }
    const vk::TargetImage* Target(core::TargetId id) const {
        const vk::TargetSet* set = vk::LastTargetSet(context_);
        return set != nullptr ? set->Find(id) : nullptr;
    }

    VulkanTestDevice device_;
    vk::Context* context_ = nullptr;
    TestImage depth_, second_, normals_, out_;
};

}  // namespace

std::unique_ptr<BackendUnderTest> MakeVulkanBackend() {
    return std::make_unique<VulkanBackend>();
}

}  // namespace hbao::testing
