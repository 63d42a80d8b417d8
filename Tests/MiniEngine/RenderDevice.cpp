#include "RenderDevice.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hbao::mini {

double DefaultGpuTimeoutSeconds(VkExtent2D frame) {
    constexpr double kBaseSeconds = 60.0;
    constexpr double kSecondsPerMegapixel = 5.0;
    return kBaseSeconds + kSecondsPerMegapixel * (double(frame.width) * frame.height / 1e6);
}

const char* ResultName(VkResult result) {
    switch (result) {
        case VK_SUCCESS:
            return "VK_SUCCESS";
        case VK_NOT_READY:
            return "VK_NOT_READY";
        case VK_TIMEOUT:
            return "VK_TIMEOUT";
        case VK_ERROR_OUT_OF_HOST_MEMORY:
            return "VK_ERROR_OUT_OF_HOST_MEMORY";
        case VK_ERROR_OUT_OF_DEVICE_MEMORY:
            return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
        case VK_ERROR_INITIALIZATION_FAILED:
            return "VK_ERROR_INITIALIZATION_FAILED";
        case VK_ERROR_DEVICE_LOST:
            return "VK_ERROR_DEVICE_LOST";
        case VK_ERROR_LAYER_NOT_PRESENT:
            return "VK_ERROR_LAYER_NOT_PRESENT";
        case VK_ERROR_EXTENSION_NOT_PRESENT:
            return "VK_ERROR_EXTENSION_NOT_PRESENT";
        case VK_ERROR_FEATURE_NOT_PRESENT:
            return "VK_ERROR_FEATURE_NOT_PRESENT";
        case VK_ERROR_INCOMPATIBLE_DRIVER:
            return "VK_ERROR_INCOMPATIBLE_DRIVER";
        case VK_ERROR_FORMAT_NOT_SUPPORTED:
            return "VK_ERROR_FORMAT_NOT_SUPPORTED";
        case VK_ERROR_OUT_OF_DATE_KHR:
            return "VK_ERROR_OUT_OF_DATE_KHR";
        case VK_SUBOPTIMAL_KHR:
            return "VK_SUBOPTIMAL_KHR";
        case VK_ERROR_SURFACE_LOST_KHR:
            return "VK_ERROR_SURFACE_LOST_KHR";
        default:
            return "an error";
    }
}

void Check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) {
        throw VulkanError(std::string(what) + " returned " + ResultName(result) + " (" +
                          std::to_string(static_cast<int>(result)) + ")");
    }
}

VkBool32 VKAPI_PTR RenderDevice::OnMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                           VkDebugUtilsMessageTypeFlagsEXT,
                                           const VkDebugUtilsMessengerCallbackDataEXT* data,
                                           void* user) {
    if (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) {
        static_cast<RenderDevice*>(user)->messages_.emplace_back(data->pMessage);
    }
    return VK_FALSE;
}

namespace {

bool HasLayer(const char* name) {
    uint32_t count = 0;
    Check(vkEnumerateInstanceLayerProperties(&count, nullptr),
          "vkEnumerateInstanceLayerProperties");
    std::vector<VkLayerProperties> layers(count);
    Check(vkEnumerateInstanceLayerProperties(&count, layers.data()),
          "vkEnumerateInstanceLayerProperties");
    for (const auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

int Preference(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        default:
            return 3;  // CPU (lavapipe) and others
    }
}

}  // namespace

RenderDevice::RenderDevice(const DeviceOptions& options)
    : gpuTimeoutSeconds_(options.gpuTimeoutSeconds) {
    try {
        const char* layer = "VK_LAYER_KHRONOS_validation";
        if (options.validation && !HasLayer(layer))
            throw VulkanError("--validation: " + std::string(layer) +
                              " is not installed (Debian: vulkan-validationlayers)");
        VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
        app.pApplicationName = "hbao-mini-engine";
        app.apiVersion = VK_API_VERSION_1_3;
        VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
            VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                        VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        messengerInfo.pfnUserCallback = OnMessage;
        messengerInfo.pUserData = this;
        std::vector<const char*> extensions = options.instanceExtensions;
        if (options.validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        VkInstanceCreateInfo instanceInfo{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        instanceInfo.pNext = options.validation ? &messengerInfo : nullptr;
        instanceInfo.pApplicationInfo = &app;
        instanceInfo.enabledLayerCount = options.validation ? 1 : 0;
        instanceInfo.ppEnabledLayerNames = &layer;
        instanceInfo.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
        instanceInfo.ppEnabledExtensionNames = extensions.data();
        Check(vkCreateInstance(&instanceInfo, nullptr, &instance_), "vkCreateInstance");
        if (options.validation) {
            auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
            if (create == nullptr) throw VulkanError("vkCreateDebugUtilsMessengerEXT is missing");
            Check(create(instance_, &messengerInfo, nullptr, &messenger_),
                  "vkCreateDebugUtilsMessengerEXT");
        }

        uint32_t count = 0;
        Check(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "vkEnumeratePhysicalDevices");
        std::vector<VkPhysicalDevice> devices(count);
        Check(vkEnumeratePhysicalDevices(instance_, &count, devices.data()),
              "vkEnumeratePhysicalDevices");
        if (devices.empty())
            throw VulkanError("no Vulkan device (Debian: mesa-vulkan-drivers for lavapipe)");
        std::string names;
        int best = 99;
        for (VkPhysicalDevice d : devices) {
            VkPhysicalDeviceProperties p;
            vkGetPhysicalDeviceProperties(d, &p);
            names += std::string(names.empty() ? "" : ", ") + p.deviceName;
            if (p.apiVersion < VK_API_VERSION_1_3) continue;
            if (!options.gpuName.empty()) {
                if (std::strstr(p.deviceName, options.gpuName.c_str()) != nullptr && best > 0) {
                    physical_ = d;
                    best = 0;
                }
            } else if (Preference(p.deviceType) < best) {
                physical_ = d;
                best = Preference(p.deviceType);
            }
        }
        if (physical_ == VK_NULL_HANDLE) {
            throw VulkanError((options.gpuName.empty()
                                   ? std::string("no device")
                                   : "--gpu " + options.gpuName + ": no device") +
                              " with Vulkan 1.3 among: " + names);
        }
        vkGetPhysicalDeviceProperties(physical_, &properties_);
        vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
        VkPhysicalDeviceMaintenance3Properties maintenance3{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
        VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        properties2.pNext = &maintenance3;
        vkGetPhysicalDeviceProperties2(physical_, &properties2);
        maxAllocationBytes_ = maintenance3.maxMemoryAllocationSize;

        uint32_t familyCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(familyCount);
        vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
        bool found = false;
        const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        for (uint32_t i = 0; i < familyCount && !found; ++i) {
            if ((families[i].queueFlags & wanted) == wanted) {
                queueFamily_ = i;
                found = true;
                timestamps_ = families[i].timestampValidBits > 0;
            }
        }
        if (!found)
            throw VulkanError(std::string(properties_.deviceName) +
                              " has no queue family with graphics and compute");

        // What HBAO+ needs (Vulkan.h) and what the renderer uses (dynamic rendering).
        VkPhysicalDeviceFeatures supported{};
        vkGetPhysicalDeviceFeatures(physical_, &supported);
        if (!supported.shaderStorageImageWriteWithoutFormat)
            throw VulkanError(std::string(properties_.deviceName) +
                              " lacks shaderStorageImageWriteWithoutFormat, which HBAO+ needs");
        VkPhysicalDeviceFeatures features{};
        features.shaderStorageImageWriteWithoutFormat = VK_TRUE;
        features.shaderStorageImageMultisample = supported.shaderStorageImageMultisample;
        VkPhysicalDeviceVulkan13Features features13{
            VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        features13.dynamicRendering = VK_TRUE;
        features13.synchronization2 = VK_TRUE;
        const float priority = 1.0f;
        VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
        queueInfo.queueFamilyIndex = queueFamily_;
        queueInfo.queueCount = 1;
        queueInfo.pQueuePriorities = &priority;
        std::vector<const char*> deviceExtensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
        if (options.swapchain) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
        VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
        deviceInfo.pNext = &features13;
        deviceInfo.queueCreateInfoCount = 1;
        deviceInfo.pQueueCreateInfos = &queueInfo;
        deviceInfo.enabledExtensionCount = static_cast<uint32_t>(deviceExtensions.size());
        deviceInfo.ppEnabledExtensionNames = deviceExtensions.data();
        deviceInfo.pEnabledFeatures = &features;
        Check(vkCreateDevice(physical_, &deviceInfo, nullptr, &device_), "vkCreateDevice");
        vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        poolInfo.queueFamilyIndex = queueFamily_;
        Check(vkCreateCommandPool(device_, &poolInfo, nullptr, &pool_), "vkCreateCommandPool");
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        Check(vkCreateFence(device_, &fenceInfo, nullptr, &fence_), "vkCreateFence");
    } catch (...) {
        Release();
        throw;
    }
}

RenderDevice::~RenderDevice() {
    Release();
}

void RenderDevice::Release() {
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device_, fence_, nullptr);
        if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
        device_ = VK_NULL_HANDLE;
    }
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
        messenger_ = VK_NULL_HANDLE;
    }
    if (instance_ != VK_NULL_HANDLE) {
        vkDestroyInstance(instance_, nullptr);
        instance_ = VK_NULL_HANDLE;
    }
}

// The driver need not refuse a larger one (lavapipe reports 2 GiB and makes buffers of up to 4
// GiB), and what it does with one it cannot hold is its own: the limit is checked here, by name.
void RenderDevice::CheckAllocationSize(VkDeviceSize bytes, const std::string& what) const {
    if (bytes > maxAllocationBytes_) {
        throw VulkanError(what + " needs " + std::to_string(bytes) +
                          " bytes in one allocation, more than the device's "
                          "maxMemoryAllocationSize, " +
                          std::to_string(maxAllocationBytes_) + " bytes");
    }
}

uint32_t RenderDevice::MemoryType(uint32_t bits, VkMemoryPropertyFlags flags) const {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return i;
    throw VulkanError("no memory type with the properties asked for");
}

GpuImage RenderDevice::CreateImage(VkFormat format, uint32_t width, uint32_t height,
                                   VkImageUsageFlags usage) {
    GpuImage t;
    t.format = format;
    t.width = width;
    t.height = height;
    const bool depth = format == VK_FORMAT_D32_SFLOAT;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    try {
        Check(vkCreateImage(device_, &info, nullptr, &t.image), "vkCreateImage");
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device_, t.image, &req);
        CheckAllocationSize(req.size, "a " + std::to_string(width) + "x" + std::to_string(height) +
                                          " image of format " +
                                          std::to_string(static_cast<int>(format)));
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex = MemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        Check(vkAllocateMemory(device_, &alloc, nullptr, &t.memory), "vkAllocateMemory");
        Check(vkBindImageMemory(device_, t.image, t.memory, 0), "vkBindImageMemory");
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = t.image;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format;
        viewInfo.subresourceRange = {
            static_cast<VkImageAspectFlags>(depth ? VK_IMAGE_ASPECT_DEPTH_BIT
                                                  : VK_IMAGE_ASPECT_COLOR_BIT),
            0, 1, 0, 1};
        Check(vkCreateImageView(device_, &viewInfo, nullptr, &t.view), "vkCreateImageView");
    } catch (...) {
        Destroy(t);
        throw;
    }
    return t;
}

GpuBuffer RenderDevice::CreateHostBuffer(VkDeviceSize size, VkBufferUsageFlags usage) {
    GpuBuffer b;
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    try {
        Check(vkCreateBuffer(device_, &info, nullptr, &b.buffer), "vkCreateBuffer");
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device_, b.buffer, &req);
        CheckAllocationSize(req.size, "a buffer of " + std::to_string(size) + " bytes");
        VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        alloc.allocationSize = req.size;
        alloc.memoryTypeIndex =
            MemoryType(req.memoryTypeBits,
                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        Check(vkAllocateMemory(device_, &alloc, nullptr, &b.memory), "vkAllocateMemory");
        Check(vkBindBufferMemory(device_, b.buffer, b.memory, 0), "vkBindBufferMemory");
        Check(vkMapMemory(device_, b.memory, 0, size, 0, &b.mapped), "vkMapMemory");
    } catch (...) {
        Destroy(b);
        throw;
    }
    return b;
}

void RenderDevice::Destroy(GpuImage& t) {
    if (t.view != VK_NULL_HANDLE) vkDestroyImageView(device_, t.view, nullptr);
    if (t.image != VK_NULL_HANDLE) vkDestroyImage(device_, t.image, nullptr);
    if (t.memory != VK_NULL_HANDLE) vkFreeMemory(device_, t.memory, nullptr);
    t = GpuImage{};
}

void RenderDevice::Destroy(GpuBuffer& b) {
    if (b.buffer != VK_NULL_HANDLE) vkDestroyBuffer(device_, b.buffer, nullptr);
    if (b.memory != VK_NULL_HANDLE) vkFreeMemory(device_, b.memory, nullptr);
    b = GpuBuffer{};
}

VkCommandBuffer RenderDevice::BeginCommands() {
    VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    info.commandPool = pool_;
    info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    info.commandBufferCount = 1;
    VkCommandBuffer cb = VK_NULL_HANDLE;
    Check(vkAllocateCommandBuffers(device_, &info, &cb), "vkAllocateCommandBuffers");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    const VkResult r = vkBeginCommandBuffer(cb, &begin);
    if (r != VK_SUCCESS) vkFreeCommandBuffers(device_, pool_, 1, &cb);
    Check(r, "vkBeginCommandBuffer");
    return cb;
}

void RenderDevice::SubmitAndWait(VkCommandBuffer cb, VkExtent2D frame) {
    struct FreeOnExit {
        RenderDevice* d;
        VkCommandBuffer cb;
        ~FreeOnExit() { vkFreeCommandBuffers(d->device_, d->pool_, 1, &cb); }
    } freeOnExit{this, cb};
    Check(vkEndCommandBuffer(cb), "vkEndCommandBuffer");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cb;
    Check(vkResetFences(device_, 1, &fence_), "vkResetFences");
    Check(vkQueueSubmit(queue_, 1, &submit, fence_), "vkQueueSubmit");
    WaitForGpu(fence_, frame, "vkWaitForFences");
}

void RenderDevice::WaitForGpu(VkFence fence, VkExtent2D frame, const char* what) {
    // A bounded wait: a hung GPU is reported, not waited for forever.
    const double seconds =
        gpuTimeoutSeconds_ > 0.0 ? gpuTimeoutSeconds_ : DefaultGpuTimeoutSeconds(frame);
    const double nanoseconds = std::min(seconds * 1e9, 1.8e19);  // UINT64_MAX is 1.84e19
    const VkResult r = vkWaitForFences(device_, 1, &fence, VK_TRUE, uint64_t(nanoseconds));
    if (r == VK_TIMEOUT) {
        const std::string work = frame.width == 0 ? std::string("a submission")
                                                  : "the " + std::to_string(frame.width) + "x" +
                                                        std::to_string(frame.height) + " frame";
        std::fflush(stdout);
        std::fprintf(stderr,
                     "\nerror: %s: the GPU (%s) has not finished %s after %.3g s (--gpu-timeout): "
                     "it is taken to be hung, and the mini-engine exits without freeing what the "
                     "GPU may still be using\n",
                     what, properties_.deviceName, work.c_str(), seconds);
        std::fflush(stderr);
        std::_Exit(1);
    }
    Check(r, what);
}

void TransitionImage(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspect,
                     VkImageLayout from, VkImageLayout to) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                         0, 0, nullptr, 0, nullptr, 1, &b);
}

}  // namespace hbao::mini
