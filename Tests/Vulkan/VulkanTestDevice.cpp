#include "VulkanTestDevice.h"

#include <cmath>

#include <cstdlib>
#include <cstring>
#include "ReadSamples.h"
#include "WriteSamples.h"

namespace hbao::testing {
namespace {

float HalfToFloat(uint16_t h) {
    const uint32_t sign = (h >> 15) & 1, exponent = (h >> 10) & 0x1F, mantissa = h & 0x3FF;
    float value;
    if (exponent == 0) {
        value = std::ldexp(static_cast<float>(mantissa), -24);
    } else if (exponent == 31) {
        value = mantissa ? NAN : INFINITY;
    } else {
        value = std::ldexp(static_cast<float>(mantissa | 0x400), static_cast<int>(exponent) - 25);
    }
    return sign ? -value : value;
}

struct FormatInfo {
    uint32_t bytes, channels;
    enum Kind { Float32, Float16, Unorm8 } kind;
};

FormatInfo Describe(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R16_SFLOAT:
            return {2, 1, FormatInfo::Float16};
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_D32_SFLOAT:
            return {4, 1, FormatInfo::Float32};
        case VK_FORMAT_R16G16_SFLOAT:
            return {4, 2, FormatInfo::Float16};
        case VK_FORMAT_R32G32_SFLOAT:
            return {8, 2, FormatInfo::Float32};
        case VK_FORMAT_R16G16B16A16_SFLOAT:
            return {8, 4, FormatInfo::Float16};
        case VK_FORMAT_R32G32B32A32_SFLOAT:
            return {16, 4, FormatInfo::Float32};
        case VK_FORMAT_R8G8B8A8_UNORM:
            return {4, 4, FormatInfo::Unorm8};
        default:
            return {0, 0, FormatInfo::Float32};
    }
}

bool IsDepth(VkFormat format) {
    return format == VK_FORMAT_D32_SFLOAT;
}

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanTestDevice::OnMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        static_cast<VulkanTestDevice*>(user)->messages_.push_back(data->pMessage);
    }
    return VK_FALSE;
}

VulkanTestDevice::VulkanTestDevice(bool validation) {
    const char* layer = "VK_LAYER_KHRONOS_validation";
    uint32_t layerCount = 0;
    vkEnumerateInstanceLayerProperties(&layerCount, nullptr);
    std::vector<VkLayerProperties> layers(layerCount);
    vkEnumerateInstanceLayerProperties(&layerCount, layers.data());
    bool haveLayer = false;
    for (const auto& l : layers)
        haveLayer |= std::strcmp(l.layerName, layer) == 0;
    if (validation && !haveLayer) {
        error_ = "VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers)";
        return;
    }
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "hbao-tests";
    app.apiVersion = VK_API_VERSION_1_1;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = OnMessage;
    messengerInfo.pUserData = this;
    const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instanceInfo.pNext = validation ? &messengerInfo : nullptr;
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = validation ? 1 : 0;
    instanceInfo.ppEnabledLayerNames = &layer;
    instanceInfo.enabledExtensionCount = validation ? 1 : 0;
    instanceInfo.ppEnabledExtensionNames = extensions;
    VkResult r = vkCreateInstance(&instanceInfo, nullptr, &instance_);
    if (r != VK_SUCCESS) {
        error_ = "vkCreateInstance returned " + std::to_string(r);
        return;
    }
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (validation && createMessenger) {
        createMessenger(instance_, &messengerInfo, nullptr, &messenger_);
    }

    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    if (devices.empty()) {
        error_ = "no Vulkan device (Debian: mesa-vulkan-drivers for lavapipe)";
        return;
    }
    // A discrete GPU when there is one, else the first (lavapipe here); HBAO_VK_DEVICE picks by
    // name.
    const char* wanted = std::getenv("HBAO_VK_DEVICE");
    physical_ = devices[0];
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (wanted ? std::strstr(p.deviceName, wanted) != nullptr
                   : p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
            physical_ = d;
            break;
        }
    }
    vkGetPhysicalDeviceProperties(physical_, &properties_);
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
    for (uint32_t i = 0; i < familyCount; ++i) {
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) {
            queueFamily_ = i;
            break;
        }
    }
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(physical_, &supported);
    VkPhysicalDeviceFeatures features{};
    features.shaderStorageImageWriteWithoutFormat = supported.shaderStorageImageWriteWithoutFormat;
    features.shaderStorageImageMultisample = supported.shaderStorageImageMultisample;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    const char* deviceExtensions[] = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME,
                                      VK_KHR_PIPELINE_EXECUTABLE_PROPERTIES_EXTENSION_NAME,
                                      VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME};
    uint32_t enabledExtensions = 1;
    // Benchmarks (no validation) ask for the driver's pipeline statistics where it offers them;
    // the tests' devices stay exactly as they were.
    VkPhysicalDevicePipelineExecutablePropertiesFeaturesKHR executableFeatures{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PIPELINE_EXECUTABLE_PROPERTIES_FEATURES_KHR};
    VkPhysicalDeviceShaderFloat16Int8FeaturesKHR float16Features{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES_KHR};
    if (!validation) {
        uint32_t extensionCount = 0;
        vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extensionCount, nullptr);
        std::vector<VkExtensionProperties> offered(extensionCount);
        vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extensionCount, offered.data());
        for (const VkExtensionProperties& e : offered) {
            pipelineStatistics_ |= std::strcmp(e.extensionName, deviceExtensions[1]) == 0;
            float16_ |= std::strcmp(e.extensionName, deviceExtensions[2]) == 0;
        }
        if (pipelineStatistics_) {
            VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
            query.pNext = &executableFeatures;
            vkGetPhysicalDeviceFeatures2(physical_, &query);
            pipelineStatistics_ = executableFeatures.pipelineExecutableInfo == VK_TRUE;
        }
        // FP16 arithmetic, for the pass profile's trials that use it (chained after the
        // statistics' features, so only where those are offered too).
        if (pipelineStatistics_ && float16_) {
            VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
            query.pNext = &float16Features;
            vkGetPhysicalDeviceFeatures2(physical_, &query);
            float16_ = float16Features.shaderFloat16 == VK_TRUE;
            float16Features.shaderInt8 = VK_FALSE;
        } else {
            float16_ = false;
        }
        if (pipelineStatistics_) enabledExtensions = float16_ ? 3 : 2;
        if (float16_) executableFeatures.pNext = &float16Features;
    }
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = pipelineStatistics_ ? &executableFeatures : nullptr;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.enabledExtensionCount = enabledExtensions;
    deviceInfo.ppEnabledExtensionNames = deviceExtensions;
    deviceInfo.pEnabledFeatures = &features;
    r = vkCreateDevice(physical_, &deviceInfo, nullptr, &device_);
    if (r != VK_SUCCESS) {
        error_ = "vkCreateDevice returned " + std::to_string(r);
        return;
    }
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    vkCreateCommandPool(device_, &poolInfo, nullptr, &pool_);
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    vkCreateFence(device_, &fenceInfo, nullptr, &fence_);
}

void VulkanTestDevice::DestroyDevice() {
    if (device_ == VK_NULL_HANDLE) return;
    vkDeviceWaitIdle(device_);
    vkDestroyFence(device_, fence_, nullptr);
    vkDestroyCommandPool(device_, pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
}

VulkanTestDevice::~VulkanTestDevice() {
    DestroyDevice();
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

uint32_t VulkanTestDevice::MemoryType(uint32_t bits, VkMemoryPropertyFlags flags) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return i;
    return 0;
}

VkCommandBuffer VulkanTestDevice::Begin() {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool_;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cb = VK_NULL_HANDLE;
    vkAllocateCommandBuffers(device_, &info, &cb);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cb, &begin);
    return cb;
}

void VulkanTestDevice::EndAndWait(VkCommandBuffer cb) {
    vkEndCommandBuffer(cb);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cb;
    vkResetFences(device_, 1, &fence_);
    vkQueueSubmit(queue_, 1, &submit, fence_);
    vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX);
    vkFreeCommandBuffers(device_, pool_, 1, &cb);
}

TestImage VulkanTestDevice::CreateImage(VkFormat format, uint32_t width, uint32_t height,
                                        VkImageUsageFlags usage, uint32_t samples) {
    TestImage t;
    t.format = format;
    t.width = width;
    t.height = height;
    t.samples = samples;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = static_cast<VkSampleCountFlagBits>(samples);
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage =
        usage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
        (IsDepth(format) ? VkImageUsageFlags{VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT} : 0u);
    vkCreateImage(device_, &info, nullptr, &t.image);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, t.image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = MemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    vkAllocateMemory(device_, &alloc, nullptr, &t.memory);
    vkBindImageMemory(device_, t.image, t.memory, 0);
    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = t.image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {
        static_cast<VkImageAspectFlags>(IsDepth(format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                        : VK_IMAGE_ASPECT_COLOR_BIT),
        0, 1, 0, 1};
    vkCreateImageView(device_, &viewInfo, nullptr, &t.view);
    return t;
}

namespace {

void Transition(VkCommandBuffer cb, VkImage image, VkFormat format, VkImageLayout from,
                VkImageLayout to) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {
        static_cast<VkImageAspectFlags>(IsDepth(format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                        : VK_IMAGE_ASPECT_COLOR_BIT),
        0, 1, 0, VK_REMAINING_ARRAY_LAYERS};
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         0, 0, nullptr, 0, nullptr, 1, &b);
}

}  // namespace

void VulkanTestDevice::Upload(const TestImage& image, const void* data, size_t bytes,
                              VkImageLayout finalLayout) {
    HelperBuffer staging = CreateHostBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::memcpy(staging.mapped, data, bytes);
    const VkBuffer buffer = staging.buffer;
    Submit([&](VkCommandBuffer cb) {
        Transition(cb, image.image, image.format, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkBufferImageCopy region{};
        region.imageSubresource = {
            static_cast<VkImageAspectFlags>(IsDepth(image.format) ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                                  : VK_IMAGE_ASPECT_COLOR_BIT),
            0, 0, 1};
        region.imageExtent = {image.width, image.height, 1};
        vkCmdCopyBufferToImage(cb, buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                               &region);
        Transition(cb, image.image, image.format, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   finalLayout);
    });
    DestroyHostBuffer(staging);
}

void VulkanTestDevice::Clear(const TestImage& image, const float colour[4],
                             VkImageLayout finalLayout) {
    Submit([&](VkCommandBuffer cb) {
        Transition(cb, image.image, image.format, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        VkClearColorValue value;
        std::memcpy(value.float32, colour, sizeof(value.float32));
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cb, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1,
                             &range);
        Transition(cb, image.image, image.format, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                   finalLayout);
    });
}

std::vector<float> VulkanTestDevice::Download(VkImage image, VkFormat format, uint32_t width,
                                              uint32_t height, uint32_t layer,
                                              VkImageLayout currentLayout) {
    const FormatInfo f = Describe(format);
    const size_t bytes = size_t{width} * height * f.bytes;
    HelperBuffer readback = CreateHostBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    const VkBuffer buffer = readback.buffer;
    void* mapped = readback.mapped;
    Submit([&](VkCommandBuffer cb) {
        // Into TRANSFER_SRC for the copy and back, as the validation layer's performance checks
        // want.
        Transition(cb, image, format, currentLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
        region.imageExtent = {width, height, 1};
        vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
        Transition(cb, image, format, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, currentLayout);
        VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        after.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        after.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                             &after, 0, nullptr, 0, nullptr);
    });
    std::vector<float> out(size_t{width} * height * f.channels);
    for (size_t i = 0; i < out.size(); ++i) {
        switch (f.kind) {
            case FormatInfo::Float32:
                std::memcpy(&out[i], static_cast<char*>(mapped) + 4 * i, 4);
                break;
            case FormatInfo::Float16: {
                uint16_t h;
                std::memcpy(&h, static_cast<char*>(mapped) + 2 * i, 2);
                out[i] = HalfToFloat(h);
                break;
            }
            case FormatInfo::Unorm8:
                out[i] = static_cast<uint8_t*>(mapped)[i] / 255.0f;
                break;
        }
    }
    DestroyHostBuffer(readback);
    return out;
}

VulkanTestDevice::HelperBuffer VulkanTestDevice::CreateHostBuffer(size_t bytes,
                                                                  VkBufferUsageFlags usage) {
    HelperBuffer b;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = bytes;
    info.usage = usage;
    vkCreateBuffer(device_, &info, nullptr, &b.buffer);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, b.buffer, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex =
        MemoryType(req.memoryTypeBits,
                   VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    vkAllocateMemory(device_, &alloc, nullptr, &b.memory);
    vkBindBufferMemory(device_, b.buffer, b.memory, 0);
    vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
    return b;
}

void VulkanTestDevice::DestroyHostBuffer(HelperBuffer& b) {
    vkUnmapMemory(device_, b.memory);
    vkDestroyBuffer(device_, b.buffer, nullptr);
    vkFreeMemory(device_, b.memory, nullptr);
    b = HelperBuffer{};
}

void VulkanTestDevice::RunSampleHelper(const uint32_t* code, size_t codeBytes, bool imageIsSource,
                                       const TestImage& image, const HelperBuffer& buffer,
                                       uint32_t channels) {
    const uint32_t bufferBinding = imageIsSource ? 1 : 0, imageBinding = imageIsSource ? 0 : 1;
    const VkDescriptorType imageType = imageIsSource ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER
                                                     : VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    VkDescriptorSetLayoutBinding bindings[2] = {
        {bufferBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {imageBinding, imageType, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
    setInfo.bindingCount = 2;
    setInfo.pBindings = bindings;
    VkDescriptorSetLayout set;
    vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, &set);
    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, 16};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &set;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    VkPipelineLayout layout;
    vkCreatePipelineLayout(device_, &layoutInfo, nullptr, &layout);
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = codeBytes;
    moduleInfo.pCode = code;
    VkShaderModule module;
    vkCreateShaderModule(device_, &moduleInfo, nullptr, &module);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline;
    vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline);
    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkSampler sampler;
    vkCreateSampler(device_, &samplerInfo, nullptr, &sampler);
    auto push = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    Submit([&](VkCommandBuffer cb) {
        VkDescriptorBufferInfo bufferInfo{buffer.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorImageInfo imageInfo{imageIsSource ? sampler : VK_NULL_HANDLE, image.view,
                                        VK_IMAGE_LAYOUT_GENERAL};
        VkWriteDescriptorSet writes[2] = {
            {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, bufferBinding, 0, 1,
             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, nullptr, &bufferInfo, nullptr},
            {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, imageBinding, 0, 1,
             imageType, &imageInfo, nullptr, nullptr}};
        const int32_t size[4] = {
            static_cast<int32_t>(image.width), static_cast<int32_t>(image.height),
            static_cast<int32_t>(image.samples), static_cast<int32_t>(channels)};
        VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        before.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
        before.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                             VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &before, 0, nullptr, 0,
                             nullptr);
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        push(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 2, writes);
        vkCmdPushConstants(cb, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 16, size);
        vkCmdDispatch(cb, (image.width + 7) / 8, (image.height + 7) / 8, 1);
        VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        after.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        after.dstAccessMask = VK_ACCESS_HOST_READ_BIT | VK_ACCESS_MEMORY_READ_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                             VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 1,
                             &after, 0, nullptr, 0, nullptr);
    });
    vkDestroySampler(device_, sampler, nullptr);
    vkDestroyPipeline(device_, pipeline, nullptr);
    vkDestroyShaderModule(device_, module, nullptr);
    vkDestroyPipelineLayout(device_, layout, nullptr);
    vkDestroyDescriptorSetLayout(device_, set, nullptr);
}

void VulkanTestDevice::UploadSamples(const TestImage& image, const std::vector<float>& values,
                                     uint32_t channels, VkImageLayout finalLayout) {
    HelperBuffer buffer = CreateHostBuffer(values.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memcpy(buffer.mapped, values.data(), values.size() * 4);
    Submit([&](VkCommandBuffer cb) {
        Transition(cb, image.image, image.format, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_GENERAL);
    });
    RunSampleHelper(kSpirv_WriteSamples, sizeof(kSpirv_WriteSamples), false, image, buffer,
                    channels);
    Submit([&](VkCommandBuffer cb) {
        Transition(cb, image.image, image.format, VK_IMAGE_LAYOUT_GENERAL, finalLayout);
    });
    DestroyHostBuffer(buffer);
}

std::vector<float> VulkanTestDevice::DownloadSamples(const TestImage& image,
                                                     VkImageLayout currentLayout) {
    const size_t count = size_t{image.width} * image.height * image.samples * 4;
    HelperBuffer buffer = CreateHostBuffer(count * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    if (currentLayout != VK_IMAGE_LAYOUT_GENERAL) {
        Submit([&](VkCommandBuffer cb) {
            Transition(cb, image.image, image.format, currentLayout, VK_IMAGE_LAYOUT_GENERAL);
        });
    }
    RunSampleHelper(kSpirv_ReadSamples, sizeof(kSpirv_ReadSamples), true, image, buffer, 4);
    std::vector<float> out(count);
    std::memcpy(out.data(), buffer.mapped, count * 4);
    DestroyHostBuffer(buffer);
    return out;
}

std::vector<uint32_t> VulkanTestDevice::DownloadBuffer(VkBuffer buffer, size_t bytes) {
    HelperBuffer host = CreateHostBuffer(bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    Submit([&](VkCommandBuffer cb) {
        VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        before.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
        before.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             0, 1, &before, 0, nullptr, 0, nullptr);
        VkBufferCopy region{0, 0, bytes};
        vkCmdCopyBuffer(cb, buffer, host.buffer, 1, &region);
        VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        after.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        after.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                             &after, 0, nullptr, 0, nullptr);
    });
    std::vector<uint32_t> out(bytes / 4);
    std::memcpy(out.data(), host.mapped, bytes);
    DestroyHostBuffer(host);
    return out;
}

void VulkanTestDevice::Destroy(TestImage& image) {
    vkDestroyImageView(device_, image.view, nullptr);
    vkDestroyImage(device_, image.image, nullptr);
    vkFreeMemory(device_, image.memory, nullptr);
    image = TestImage{};
}

}  // namespace hbao::testing
