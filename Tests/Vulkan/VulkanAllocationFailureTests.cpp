// Out of memory at every allocation in turn: the context's host allocations all go through the
// application's VkAllocationCallbacks (the driver's objects, device memory included, take theirs
// from the same callbacks), so failing the k-th one of them fails the driver call the context made
// there. For each k the context must return a status from whichever call met the failure (never
// crash, never report Ok for work it did not do), hold no allocation once released, leave the
// validation layer silent, and, with memory back, render exactly what a context that never failed
// renders.
#include <gtest/gtest.h>
#include <hbao/Vulkan.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "ProceduralScene.h"
#include "VulkanTestDevice.h"

namespace hbao::testing {
namespace {

// Counts the allocations made through it and fails the one whose index is failAt.
class FailingAllocator {
public:
    FailingAllocator() {
        callbacks_.pUserData = this;
        callbacks_.pfnAllocation = &Allocate;
        callbacks_.pfnReallocation = &Reallocate;
        callbacks_.pfnFree = &Free;
    }
    const VkAllocationCallbacks* callbacks() const { return &callbacks_; }
    void FailAt(uint64_t index) { failAt_ = index; }
    void NeverFail() { failAt_ = UINT64_MAX; }
    uint64_t attempts() const { return attempts_; }
    bool failed() const { return failed_; }
    void ResetCounts() {
        attempts_ = 0;
        failed_ = false;
    }
    size_t live() const { return live_.size(); }

private:
    bool ShouldFail() {
        const bool fail = attempts_++ == failAt_;
        failed_ = failed_ || fail;
        return fail;
    }
    static void* VKAPI_PTR Allocate(void* user, size_t size, size_t alignment,
                                    VkSystemAllocationScope) {
        auto* self = static_cast<FailingAllocator*>(user);
        if (self->ShouldFail()) return nullptr;
        void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
        if (p != nullptr) self->live_[p] = size;
        return p;
    }
    static void* VKAPI_PTR Reallocate(void* user, void* original, size_t size, size_t alignment,
                                      VkSystemAllocationScope scope) {
        auto* self = static_cast<FailingAllocator*>(user);
        if (original == nullptr) return Allocate(user, size, alignment, scope);
        if (size == 0) {
            Free(user, original);
            return nullptr;
        }
        if (self->ShouldFail()) return nullptr;
        void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
        if (p == nullptr) return nullptr;
        const size_t old = self->live_.at(original);
        std::memcpy(p, original, old < size ? old : size);
        Free(user, original);
        self->live_[p] = size;
        return p;
    }
    static void VKAPI_PTR Free(void* user, void* memory) {
        if (memory == nullptr) return;
        auto* self = static_cast<FailingAllocator*>(user);
        self->live_.erase(memory);
        std::free(memory);
    }

    VkAllocationCallbacks callbacks_{};
    uint64_t failAt_ = UINT64_MAX;
    uint64_t attempts_ = 0;
    bool failed_ = false;
    std::map<void*, size_t> live_;
};

struct Frame {
    TestImage depth, out;
    vk::InputData input;
    vk::OutputData output;
    uint32_t width = 0, height = 0;
};

Frame MakeFrame(VulkanTestDevice& d, uint32_t w, uint32_t h) {
    Frame f;
    f.width = w;
    f.height = h;
    const scenes::Camera camera = scenes::LookAt(scenes::Convention::D3D, {-2, 3, -6}, {0, 1, 4},
                                                 60, double(w) / h, 0.1, 100);
    const scenes::RenderedScene scene = scenes::Render(scenes::Courtyard(), camera, {w, h});
    f.depth = d.CreateImage(VK_FORMAT_D32_SFLOAT, w, h, VK_IMAGE_USAGE_SAMPLED_BIT);
    d.Upload(f.depth, scene.hardwareDepth.texels.data(), size_t{w} * h * 4,
             VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
    f.out = d.CreateImage(VK_FORMAT_R32G32B32A32_SFLOAT, w, h, VK_IMAGE_USAGE_STORAGE_BIT);
    f.input.depth.projection = scenes::ToProjection(camera);
    f.input.depthTexture = {f.depth.image,
                            f.depth.view,
                            VK_FORMAT_D32_SFLOAT,
                            VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                            {w, h, 1}};
    f.output.target = {
        f.out.image, f.out.view, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_LAYOUT_GENERAL, {w, h, 1}};
    return f;
}

void ClearOutput(VulkanTestDevice& d, const Frame& f) {
    const float clear[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    d.Clear(f.out, clear, VK_IMAGE_LAYOUT_GENERAL);
}

std::vector<float> ReadOutput(VulkanTestDevice& d, const Frame& f) {
    return d.Download(f.out.image, VK_FORMAT_R32G32B32A32_SFLOAT, f.width, f.height, 0,
                      VK_IMAGE_LAYOUT_GENERAL);
}

// The validation layer's and the driver's messages, less the driver's report of the failure
// injected here: Mesa sends every error it returns through the debug messenger as a message
// naming the result, so an allocation failed on purpose is reported as VK_ERROR_OUT_OF_HOST_MEMORY.
std::vector<std::string> UnexpectedMessages(VulkanTestDevice& d) {
    std::vector<std::string> left;
    for (const std::string& m : d.validationMessages())
        if (m.find("VK_ERROR_OUT_OF_HOST_MEMORY") == std::string::npos) left.push_back(m);
    d.ClearValidationMessages();
    return left;
}

vk::ContextCreateInfo CreateInfo(VulkanTestDevice& d, const FailingAllocator& allocator) {
    vk::ContextCreateInfo info;
    info.instance = d.instance();
    info.physicalDevice = d.physicalDevice();
    info.device = d.device();
    info.queueFamilyIndex = d.queueFamily();
    info.allocationCallbacks = allocator.callbacks();
    info.enableTimestamps = true;
    return info;
}

// Two frames of different sizes (two target sets) and parameters (two sets of pipelines).
Parameters FirstParameters() {
    return Parameters{};
}
Parameters SecondParameters() {
    Parameters p;
    p.stepCount = StepCount::Eight;
    p.blur.radius = BlurRadius::Two;
    p.radius = 2.0f;
    return p;
}

TEST(VulkanAllocationFailure, EveryAllocationFailingInTurnIsAStatusAndLeavesNothing) {
    VulkanTestDevice d;
    ASSERT_TRUE(d.ok()) << d.error();
    Frame a = MakeFrame(d, 64, 48), b = MakeFrame(d, 40, 24);
    FailingAllocator allocator;
    // Both frames from cleared outputs, in one command buffer that the application submits
    // whatever the context returned.
    auto renderBoth = [&](vk::Context* context, Result* ra, Result* rb) {
        ClearOutput(d, a);
        ClearOutput(d, b);
        d.Submit([&](VkCommandBuffer cb) {
            *ra = context->RenderAO(cb, a.input, FirstParameters(), a.output);
            *rb = context->RenderAO(cb, b.input, SecondParameters(), b.output);
        });
    };

    // A run that never fails: what to expect, and how many allocations there are to fail.
    std::vector<float> expectedA, expectedB;
    {
        vk::Context* context = nullptr;
        Result r = vk::CreateContext(CreateInfo(d, allocator), &context);
        ASSERT_TRUE(r.Ok()) << r.detail;
        Result ra, rb;
        renderBoth(context, &ra, &rb);
        ASSERT_TRUE(ra.Ok() && rb.Ok()) << ra.detail << rb.detail;
        expectedA = ReadOutput(d, a);
        expectedB = ReadOutput(d, b);
        context->Release();
        EXPECT_EQ(allocator.live(), 0u) << "a context that never failed left allocations";
    }
    const uint64_t allocations = allocator.attempts();
    std::printf(
        "  creating the context and its first two frames: %llu allocations through the "
        "callbacks\n",
        (unsigned long long)allocations);
    ASSERT_GT(allocations, 0u) << "the context passes no allocation to the callbacks";

    uint64_t failedCreate = 0, failedRender = 0, unnoticed = 0;
    for (uint64_t k = 0; k < allocations; ++k) {
        allocator.ResetCounts();
        allocator.FailAt(k);
        vk::Context* context = nullptr;
        Result r = vk::CreateContext(CreateInfo(d, allocator), &context);
        if (!r.Ok()) {
            ++failedCreate;
            EXPECT_EQ(context, nullptr) << "allocation " << k;
            EXPECT_EQ(allocator.live(), 0u) << "allocation " << k << ": a failed CreateContext ("
                                            << r.detail << ") left allocations";
            const std::vector<std::string> messages = UnexpectedMessages(d);
            ASSERT_TRUE(messages.empty()) << "allocation " << k << ": " << messages.front();
            continue;
        }
        Result ra, rb;
        renderBoth(context, &ra, &rb);
        if (!ra.Ok() || !rb.Ok()) {
            ++failedRender;
            const Result& failure = !ra.Ok() ? ra : rb;
            EXPECT_TRUE(failure.status == Status::VulkanCallFailed ||
                        failure.status == Status::MemoryAllocationFailed)
                << "allocation " << k << ": " << StatusName(failure.status) << ": "
                << failure.detail;
        } else if (allocator.failed()) {
            // The failed allocation was the driver's to survive (it may retry or fall back);
            // then the frames must be right.
            ++unnoticed;
            EXPECT_EQ(ReadOutput(d, a), expectedA) << "allocation " << k << " failed, call Ok";
            EXPECT_EQ(ReadOutput(d, b), expectedB) << "allocation " << k << " failed, call Ok";
        }
        // Memory is back: the same context renders both frames as one that never failed.
        allocator.NeverFail();
        renderBoth(context, &ra, &rb);
        EXPECT_TRUE(ra.Ok() && rb.Ok())
            << "allocation " << k << ", memory back: " << ra.detail << rb.detail;
        EXPECT_EQ(ReadOutput(d, a), expectedA) << "allocation " << k << ", memory back";
        EXPECT_EQ(ReadOutput(d, b), expectedB) << "allocation " << k << ", memory back";
        context->Release();
        EXPECT_EQ(allocator.live(), 0u) << "allocation " << k << ": allocations left after Release";
        const std::vector<std::string> messages = UnexpectedMessages(d);
        ASSERT_TRUE(messages.empty()) << "allocation " << k << ": " << messages.front();
    }
    std::printf(
        "  %llu allocations failed in turn: CreateContext refused %llu, RenderAO %llu, "
        "the driver absorbed %llu\n",
        (unsigned long long)allocations, (unsigned long long)failedCreate,
        (unsigned long long)failedRender, (unsigned long long)unnoticed);
    EXPECT_GT(failedCreate + failedRender, 0u);
    for (TestImage* image : {&a.depth, &a.out, &b.depth, &b.out})
        d.Destroy(*image);
    EXPECT_TRUE(d.validationMessages().empty()) << d.validationMessages().front();
}

}  // namespace
}  // namespace hbao::testing
