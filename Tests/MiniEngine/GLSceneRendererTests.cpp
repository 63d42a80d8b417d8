// GLSceneRenderer, the mini-engine's OpenGL renderer, against its Vulkan twin SceneRenderer: the
// bundled courtyard drawn by both (llvmpipe through EGL, lavapipe through Vulkan) from the same
// cameras must give the same depths, second depths, normals and lit colours in the same memory
// rows; the second layer must differ from the first exactly where the dynamic figure is; a resize
// must give images of the new size. No GL debug message and no validation message may appear.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/gtc/packing.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "CommandLine.h"
#include "GLSceneRenderer.h"
#include "GLTestDevice.h"
#include "RenderDevice.h"
#include "SceneRenderer.h"

namespace hbao::mini {
namespace {

using hbao::testing::GLFunctions;
using hbao::testing::GLTestDevice;

constexpr uint32_t kWidth = 160, kHeight = 90;

std::string Joined(const std::vector<std::string>& messages) {
    std::string all;
    for (const std::string& m : messages)
        all += m + "\n";
    return all;
}

const GltfScene& Courtyard() {
    static const GltfScene scene = [] {
        GltfScene s;
        std::string error;
        if (!LoadScene(BundledScenePath(), &s, &error)) throw std::runtime_error(error);
        return s;
    }();
    return scene;
}

ViewCamera Camera(const std::string& name, uint32_t width, uint32_t height) {
    ViewCamera camera;
    std::string error;
    if (!ChooseCamera(Courtyard(), name, double(width) / height, &camera, &error))
        throw std::runtime_error(error);
    return camera;
}

// A frame and its normals (RGBA, 4 floats a texel), which FrameImages does not hold.
struct Frame {
    FrameImages images;
    std::vector<float> normals;
};

// The Vulkan renderer on lavapipe (the only Vulkan device here), with the validation layer.
class VulkanSide {
public:
    VulkanSide() {
        DeviceOptions options;
        options.validation = true;
        device_ = std::make_unique<RenderDevice>(options);
    }
    RenderDevice& device() { return *device_; }

    Frame Render(const GltfScene& scene, const ViewCamera& camera, uint32_t width,
                 uint32_t height) {
        SceneRenderer renderer(*device_, scene);
        renderer.Resize(width, height);
        GpuBuffer normals = device_->CreateHostBuffer(VkDeviceSize{width} * height * 8,
                                                      VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        VkCommandBuffer cb = device_->BeginCommands();
        renderer.RecordScene(cb, camera);
        const VkImage image = renderer.targets().normals.image;
        TransitionImage(cb, image, VK_IMAGE_ASPECT_COLOR_BIT,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {width, height, 1};
        vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, normals.buffer, 1,
                               &region);
        TransitionImage(cb, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        // Its transfer-to-host barrier covers the copy above too.
        renderer.RecordReadback(cb);
        device_->SubmitAndWait(cb);
        Frame frame;
        frame.images = renderer.ReadBack();
        const size_t count = size_t{width} * height * 4;
        std::vector<uint16_t> halves(count);
        std::memcpy(halves.data(), normals.mapped, count * sizeof(uint16_t));
        frame.normals.resize(count);
        for (size_t i = 0; i < count; ++i)
            frame.normals[i] = glm::unpackHalf1x16(halves[i]);
        device_->Destroy(normals);
        return frame;
    }

private:
    std::unique_ptr<RenderDevice> device_;
};

Frame RenderGL(GLTestDevice& device, const GltfScene& scene, const ViewCamera& camera,
               uint32_t width, uint32_t height) {
    GLSceneRenderer renderer(device.gl(), scene);
    renderer.Resize(width, height);
    renderer.RenderScene(camera);
    Frame frame;
    frame.images = renderer.ReadBack();
    frame.normals = device.Download(renderer.targets().normals, GL_RGBA, width, height);
    return frame;
}

// The share of pixels where the two images differ by more than `tolerance`, and the largest
// difference.
struct Difference {
    size_t pixels = 0, total = 0;
    double largest = 0.0;
    double Share() const { return total == 0 ? 0.0 : double(pixels) / double(total); }
};

Difference CompareScalar(const Image<double>& a, const Image<double>& b, double tolerance) {
    Difference d;
    d.total = a.texels.size();
    for (size_t i = 0; i < a.texels.size(); ++i) {
        const double e = std::abs(a.texels[i] - b.texels[i]);
        d.largest = std::max(d.largest, e);
        if (e > tolerance) ++d.pixels;
    }
    return d;
}

// In 8-bit steps: the images hold k / 255.
Difference CompareRgba8(const Image<Float4>& a, const Image<Float4>& b, int toleranceSteps) {
    Difference d;
    d.total = a.texels.size();
    for (size_t i = 0; i < a.texels.size(); ++i) {
        const Float4& p = a.texels[i];
        const Float4& q = b.texels[i];
        const float channels[4][2] = {{p.r, q.r}, {p.g, q.g}, {p.b, q.b}, {p.a, q.a}};
        long worst = 0;
        for (const auto& c : channels)
            worst =
                std::max(worst, std::labs(std::lround(c[0] * 255.0f) - std::lround(c[1] * 255.0f)));
        d.largest = std::max(d.largest, double(worst));
        if (worst > toleranceSteps) ++d.pixels;
    }
    return d;
}

Difference CompareNormals(const std::vector<float>& a, const std::vector<float>& b,
                          double tolerance) {
    Difference d;
    d.total = a.size() / 4;
    for (size_t i = 0; i < d.total; ++i) {
        double worst = 0.0;
        for (size_t c = 0; c < 4; ++c)
            worst = std::max(worst, double(std::abs(a[4 * i + c] - b[4 * i + c])));
        d.largest = std::max(d.largest, worst);
        if (worst > tolerance) ++d.pixels;
    }
    return d;
}

size_t CountGeometry(const Image<double>& depth) {
    return size_t(
        std::count_if(depth.texels.begin(), depth.texels.end(), [](double z) { return z > 0.0; }));
}

// The scene with its dynamic draws only (the figure).
GltfScene DynamicOnly(const GltfScene& scene) {
    GltfScene s = scene;
    s.draws.clear();
    for (const GltfDraw& draw : scene.draws)
        if (draw.dynamic) s.draws.push_back(draw);
    return s;
}

class GLSceneRendererTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { vulkan_ = new VulkanSide(); }
    static void TearDownTestSuite() {
        delete vulkan_;
        vulkan_ = nullptr;
    }
    void SetUp() override {
        ASSERT_TRUE(device_.ok()) << device_.error();
        ASSERT_GE(device_.majorVersion() * 10 + device_.minorVersion(), 45)
            << device_.renderer() << " gives GL " << device_.majorVersion() << "."
            << device_.minorVersion();
    }
    void TearDown() override {
        EXPECT_TRUE(device_.messages().empty()) << Joined(device_.messages());
        EXPECT_TRUE(vulkan_->device().validationMessages().empty())
            << Joined(vulkan_->device().validationMessages());
    }

    // Renders the camera with both renderers and checks the images agree.
    // `minGeometry`: the share of the image the view's geometry covers at least.
    void ExpectSameAsVulkan(const std::string& cameraName, double minGeometry = 0.5) {
        ExpectSameAsVulkan(cameraName, Camera(cameraName, kWidth, kHeight), minGeometry);
    }
    void ExpectSameAsVulkan(const std::string& cameraName, const ViewCamera& camera,
                            double minGeometry = 0.5) {
        const Frame vk = vulkan_->Render(Courtyard(), camera, kWidth, kHeight);
        const Frame gl = RenderGL(device_, Courtyard(), camera, kWidth, kHeight);
        ASSERT_EQ(gl.normals.size(), vk.normals.size()) << Joined(device_.messages());
        ASSERT_EQ(gl.images.depth.width, kWidth);
        ASSERT_EQ(gl.images.depth.height, kHeight);

        const Difference depth = CompareScalar(gl.images.depth, vk.images.depth, 1e-6);
        const Difference second = CompareScalar(gl.images.secondDepth, vk.images.secondDepth, 1e-6);
        const Difference normals = CompareNormals(gl.normals, vk.normals, 2.0 / 255.0);
        const Difference lit = CompareRgba8(gl.images.lit, vk.images.lit, 2);
        const Difference composite = CompareRgba8(gl.images.composite, vk.images.composite, 2);
        const size_t geometry = CountGeometry(vk.images.depth);
        size_t turned = 0;  // normals pointing down: seen from below, turned to the camera
        for (size_t i = 0; i < vk.normals.size() / 4; ++i)
            turned += vk.normals[4 * i + 1] < -0.5f;
        std::printf(
            "%s %ux%u (GL: %s, Vulkan: %s), %zu of %zu pixels with geometry, %zu facing "
            "down:\n"
            "  depth        %zu pixels off by > 1e-6 (%.3f %%), largest %.3g\n"
            "  second depth %zu pixels off by > 1e-6 (%.3f %%), largest %.3g\n"
            "  normals      %zu pixels off by > 2/255 (%.3f %%), largest %.3g\n"
            "  lit          %zu pixels off by > 2/255 (%.3f %%), largest %.0f/255\n"
            "  composite    %zu pixels off by > 2/255 (%.3f %%), largest %.0f/255\n",
            cameraName.c_str(), kWidth, kHeight, device_.renderer().c_str(),
            vulkan_->device().properties().deviceName, geometry, depth.total, turned, depth.pixels,
            100.0 * depth.Share(), depth.largest, second.pixels, 100.0 * second.Share(),
            second.largest, normals.pixels, 100.0 * normals.Share(), normals.largest, lit.pixels,
            100.0 * lit.Share(), lit.largest, composite.pixels, 100.0 * composite.Share(),
            composite.largest);
        // The view is not empty: a renderer that drew nothing would agree only over the sky.
        EXPECT_GT(double(geometry), minGeometry * double(depth.total));
        if (cameraName == "underside") {
            EXPECT_GT(turned, depth.total / 4);
        }
        EXPECT_LE(depth.Share(), 0.001);
        EXPECT_LE(second.Share(), 0.001);
        // Normals: over every pixel but the few whose depth differs (an edge pixel covered by
        // a different triangle has a different normal altogether).
        EXPECT_LE(normals.pixels, depth.pixels);
        EXPECT_LE(lit.Share(), 0.005);
        EXPECT_LE(composite.Share(), 0.005);
    }

    GLTestDevice device_;
    static VulkanSide* vulkan_;
};

VulkanSide* GLSceneRendererTest::vulkan_ = nullptr;

TEST_F(GLSceneRendererTest, OverviewMatchesTheVulkanRenderer) {
    ExpectSameAsVulkan("overview");
}

TEST_F(GLSceneRendererTest, FigureViewMatchesTheVulkanRenderer) {
    ExpectSameAsVulkan("figure");
}

// The courtyard's other cameras: an infinite far plane, an orthographic projection (whose eye
// for the side test is far behind it), a view that is mostly sky.
TEST_F(GLSceneRendererTest, TheOtherCourtyardCamerasMatchTheVulkanRenderer) {
    ExpectSameAsVulkan("colonnade");
    ExpectSameAsVulkan("sky", 0.05);
    ExpectSameAsVulkan("entrance-infinite");
    ExpectSameAsVulkan("plan-orthographic");
}

// From under the ground, looking up at its underside and the walls' bottoms: faces seen from
// behind, which neither renderer culls, and whose normals the fragment shader turns towards the
// camera (the courtyard's cameras see front faces only).
TEST_F(GLSceneRendererTest, UndersideMatchesTheVulkanRenderer) {
    const ViewCamera camera = LookAtCamera(glm::dvec3(0.5, -3.0, -6.0), glm::dvec3(0.0, 0.0, 6.0),
                                           1.0472, double(kWidth) / kHeight, 0.1, 200.0);
    ExpectSameAsVulkan("underside", camera);
}

// What RenderScene leaves for HBAO+: composite a copy of lit, ao and debugNormals white, and no
// draw framebuffer bound; the targets' sizes and formats as documented.
TEST_F(GLSceneRendererTest, LeavesTheTargetsReadyForHbao) {
    const GLFunctions& gl = device_.gl();
    GLSceneRenderer renderer(gl, Courtyard());
    renderer.Resize(kWidth, kHeight);
    renderer.RenderScene(Camera("overview", kWidth, kHeight));
    GLint drawFramebuffer = -1;
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
    EXPECT_EQ(drawFramebuffer, 0);
    const FrameImages images = renderer.ReadBack();
    EXPECT_EQ(CompareRgba8(images.composite, images.lit, 0).pixels, 0u);
    size_t notWhite = 0;
    for (double ao : images.ao.texels)
        notWhite += ao != 1.0;
    for (const Float4& p : images.debugNormals.texels)
        notWhite += p.r != 1.0f || p.g != 1.0f || p.b != 1.0f || p.a != 1.0f;
    EXPECT_EQ(notWhite, 0u);

    const GLFrameTargets& t = renderer.targets();
    const struct {
        GLuint texture;
        GLint format;
    } expected[] = {{t.depth, GL_DEPTH_COMPONENT32F}, {t.secondDepth, GL_DEPTH_COMPONENT32F},
                    {t.normals, GL_RGBA16F},          {t.lit, GL_RGBA8},
                    {t.composite, GL_RGBA8},          {t.ao, GL_RGBA8},
                    {t.debugNormals, GL_RGBA8}};
    for (const auto& e : expected) {
        GLint format = 0;
        gl.BindTexture(GL_TEXTURE_2D, e.texture);
        gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
        EXPECT_EQ(format, e.format) << "texture " << e.texture;
    }
    gl.BindTexture(GL_TEXTURE_2D, 0);
    const struct {
        GLuint framebuffer, texture;
    } framebuffers[] = {{t.compositeFramebuffer, t.composite},
                        {t.aoFramebuffer, t.ao},
                        {t.debugNormalsFramebuffer, t.debugNormals}};
    for (const auto& f : framebuffers) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, f.framebuffer);
        EXPECT_EQ(gl.CheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
        GLint name = 0, depthType = -1, colour1Type = -1;
        gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                               GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
        gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                               GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &depthType);
        gl.GetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1,
                                               GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &colour1Type);
        EXPECT_EQ(GLuint(name), f.texture);
        EXPECT_EQ(depthType, GL_NONE);
        EXPECT_EQ(colour1Type, GL_NONE);
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

// The second layer holds the static geometry only: it differs from the first exactly on the
// pixels where the figure (the courtyard's dynamic nodes) is the nearest surface, found by
// drawing the figure alone.
TEST_F(GLSceneRendererTest, SecondDepthDiffersExactlyWhereTheFigureIs) {
    const GltfScene figureOnly = DynamicOnly(Courtyard());
    ASSERT_FALSE(figureOnly.draws.empty()) << "the courtyard has dynamic nodes";
    ASSERT_LT(figureOnly.draws.size(), Courtyard().draws.size());
    GLSceneRenderer all(device_.gl(), Courtyard());
    GLSceneRenderer figure(device_.gl(), figureOnly);
    all.Resize(kWidth, kHeight);
    figure.Resize(kWidth, kHeight);
    // The figure camera looks at it; the sky camera looks up and out over the open side, away
    // from it.
    for (const std::string name : {"figure", "overview", "sky"}) {
        const ViewCamera camera = Camera(name, kWidth, kHeight);
        all.RenderScene(camera);
        const FrameImages a = all.ReadBack();
        figure.RenderScene(camera);
        const FrameImages f = figure.ReadBack();
        size_t figurePixels = 0, differing = 0, mismatched = 0;
        for (size_t i = 0; i < a.depth.texels.size(); ++i) {
            // The same draw with the same inputs gives the same depth, so the figure is the
            // nearest surface where the full frame's depth is the figure's.
            const bool isFigure = f.depth.texels[i] > 0.0 && f.depth.texels[i] == a.depth.texels[i];
            const bool differs = a.secondDepth.texels[i] != a.depth.texels[i];
            figurePixels += isFigure;
            differing += differs;
            mismatched += isFigure != differs;
            // Where they differ, the second layer is behind the first (reversed-Z: smaller).
            if (differs) {
                EXPECT_LT(a.secondDepth.texels[i], a.depth.texels[i]) << name << " " << i;
            }
        }
        std::printf(
            "%s: the figure is the nearest surface on %zu pixels, the layers differ on "
            "%zu, %zu pixels where one is so and not the other\n",
            name.c_str(), figurePixels, differing, mismatched);
        EXPECT_EQ(mismatched, 0u) << name;
        if (name == "sky") {
            EXPECT_EQ(CountGeometry(f.depth), 0u) << "the sky view was to leave the figure out";
            EXPECT_EQ(differing, 0u);
        } else {
            // 560 of 14400 pixels in the figure view, 9 in the overview (the figure is small
            // and far there).
            EXPECT_GT(figurePixels, name == "figure" ? size_t{200} : size_t{0})
                << name << " was to show the figure";
        }
    }
}

TEST_F(GLSceneRendererTest, ResizeGivesImagesOfTheNewSize) {
    const GLFunctions& gl = device_.gl();
    GLSceneRenderer renderer(gl, Courtyard());
    renderer.Resize(kWidth, kHeight);
    renderer.RenderScene(Camera("overview", kWidth, kHeight));
    const GLuint firstDepth = renderer.targets().depth;
    renderer.Resize(kWidth, kHeight);  // the same size: nothing to do
    EXPECT_EQ(renderer.targets().depth, firstDepth);

    constexpr uint32_t w = 97, h = 61;
    renderer.Resize(w, h);
    EXPECT_EQ(renderer.targets().width, w);
    EXPECT_EQ(renderer.targets().height, h);
    const ViewCamera camera = Camera("overview", w, h);
    renderer.RenderScene(camera);
    const FrameImages images = renderer.ReadBack();
    for (const auto* image : {&images.ao, &images.depth, &images.secondDepth}) {
        EXPECT_EQ(image->width, w);
        EXPECT_EQ(image->height, h);
        EXPECT_EQ(image->texels.size(), size_t{w} * h);
    }
    for (const auto* image : {&images.lit, &images.composite, &images.debugNormals}) {
        EXPECT_EQ(image->width, w);
        EXPECT_EQ(image->height, h);
        EXPECT_EQ(image->texels.size(), size_t{w} * h);
    }
    for (GLuint texture :
         {renderer.targets().depth, renderer.targets().normals, renderer.targets().ao}) {
        GLint tw = 0, th = 0;
        gl.BindTexture(GL_TEXTURE_2D, texture);
        gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &tw);
        gl.GetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &th);
        EXPECT_EQ(tw, GLint(w));
        EXPECT_EQ(th, GLint(h));
    }
    gl.BindTexture(GL_TEXTURE_2D, 0);
    // The resized renderer draws what a new one of that size draws, over the whole image.
    GLSceneRenderer fresh(gl, Courtyard());
    fresh.Resize(w, h);
    fresh.RenderScene(camera);
    const FrameImages expected = fresh.ReadBack();
    EXPECT_GT(CountGeometry(images.depth), size_t{w} * h / 2);
    EXPECT_EQ(CompareScalar(images.depth, expected.depth, 0.0).pixels, 0u);
    EXPECT_EQ(CompareScalar(images.secondDepth, expected.secondDepth, 0.0).pixels, 0u);
    EXPECT_EQ(CompareRgba8(images.lit, expected.lit, 0).pixels, 0u);
}

// Errors name the GL call and the error; the debug output reports the same error, which is
// expected here and cleared.
TEST_F(GLSceneRendererTest, AFailedCallThrowsNamingItAndTheError) {
    GLSceneRenderer renderer(device_.gl(), Courtyard());
    EXPECT_THROW(renderer.ReadBack(), std::runtime_error);
    EXPECT_THROW(renderer.RenderScene(Camera("overview", kWidth, kHeight)), std::runtime_error);
    const GLint tooLarge = [&] {
        GLint size = 0;
        device_.gl().GetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
        return size;
    }();
    try {
        renderer.Resize(uint32_t(tooLarge) + 1, 1);
        ADD_FAILURE() << "a texture wider than GL_MAX_TEXTURE_SIZE was made";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("glTexStorage2D"), std::string::npos) << message;
        EXPECT_NE(message.find("GL_INVALID_VALUE"), std::string::npos) << message;
    }
    EXPECT_FALSE(device_.messages().empty()) << "KHR_debug reports the error too";
    device_.ClearMessages();
    // A failed resize leaves no targets; a later one works.
    EXPECT_EQ(renderer.targets().width, 0u);
    EXPECT_EQ(renderer.targets().depth, 0u);
    renderer.Resize(kWidth, kHeight);
    renderer.RenderScene(Camera("overview", kWidth, kHeight));
    EXPECT_EQ(renderer.ReadBack().depth.width, kWidth);
}

// LoadGLFunctions fills the table from any loader and names what it did not find.
TEST_F(GLSceneRendererTest, LoadGLFunctionsTakesAnyLoader) {
    GLFunctions table;
    std::string missing = "unchanged";
    ASSERT_TRUE(LoadGLFunctions(&GLTestDevice::GetProcAddress, nullptr, &table, &missing));
    EXPECT_EQ(missing, "");
    EXPECT_EQ(reinterpret_cast<void*>(table.ClipControl),
              reinterpret_cast<void*>(device_.gl().ClipControl));

    // A loader that knows neither glClipControl nor glCopyImageSubData (a GL 4.3 driver, say).
    struct Refusing {
        int calls = 0;
        static void* Load(const char* name, void* user) {
            ++static_cast<Refusing*>(user)->calls;
            if (std::strcmp(name, "glClipControl") == 0) return nullptr;
            if (std::strcmp(name, "glCopyImageSubData") == 0) return nullptr;
            return GLTestDevice::GetProcAddress(name, nullptr);
        }
    } refusing;
    GLFunctions partial;
    EXPECT_FALSE(LoadGLFunctions(&Refusing::Load, &refusing, &partial, &missing));
    EXPECT_EQ(missing, "glCopyImageSubData, glClipControl");
    EXPECT_EQ(size_t(refusing.calls), sizeof(GLFunctions) / sizeof(void (*)()));
    EXPECT_EQ(partial.ClipControl, nullptr);
    EXPECT_NE(partial.DrawElements, nullptr);
}

}  // namespace
}  // namespace hbao::mini
