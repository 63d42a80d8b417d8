// The OGRE integration in OGRE 1.12 (GL3Plus on Mesa's llvmpipe, under Xvfb), with KHR_debug on:
// the projection OGRE's camera maps to, the AO against the CPU reference on the depth OGRE wrote,
// OGRE's frame untouched by the pass where the AO is 1, r.HBAO.Enable toggling the compositor
// without recreating it, the console routed from the command line, an ini and console lines, no GL
// object made after the first frame at each size, bad compositor scripts refused with the reason,
// and shut-down releasing everything before OGRE's Root goes.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>
#include <hbao_ogre/OgreHBAO.h>
#include <hbao_ogre/OgreProjection.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "../../Unit/ConformanceChecks.h"
#include "OgreTestApp.h"
#include "Reference/Reference.h"

extern "C" void (*glXGetProcAddressARB(const unsigned char* name))();

namespace hbao::ogre::testing {
namespace {

template <typename F>
F Gl(const char* name) {
    return reinterpret_cast<F>(glXGetProcAddressARB(reinterpret_cast<const unsigned char*>(name)));
}

// KHR_debug on OGRE's context: every error and every message of high or medium severity is kept
// and fails the test that made it.
std::vector<std::string>& DebugMessages() {
    static std::vector<std::string> messages;
    return messages;
}
void APIENTRY OnDebugMessage(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei,
                             const GLchar* text, const void*) {
    if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH ||
        severity == GL_DEBUG_SEVERITY_MEDIUM) {
        DebugMessages().push_back("GL debug message " + std::to_string(id) + ": " + text);
    }
}

class OgreIntegration : public ::testing::Test {
protected:
    static constexpr unsigned kWidth = 320, kHeight = 180;

    void SetUp() override { SetUpWith({}); }
    void SetUpWith(const std::vector<std::string>& args, const std::string& ini = "") {
        OgreAppOptions options;
        options.width = kWidth;
        options.height = kHeight;
        options.camera = "colonnade";
        std::string error;
        app_ = OgreApp::Create(options, &error);
        ASSERT_TRUE(app_) << error;
        Gl<PFNGLENABLEPROC>("glEnable")(GL_DEBUG_OUTPUT);
        Gl<PFNGLENABLEPROC>("glEnable")(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        Gl<PFNGLDEBUGMESSAGECONTROLPROC>("glDebugMessageControl")(
            GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
        Gl<PFNGLDEBUGMESSAGECALLBACKPROC>("glDebugMessageCallback")(OnDebugMessage, nullptr);
        // The callback is live on OGRE's (non-debug) context: a GL error of our own reaches it.
        DebugMessages().clear();
        Gl<PFNGLENABLEPROC>("glEnable")(0xFFFF);
        ASSERT_EQ(Gl<PFNGLGETERRORPROC>("glGetError")(), GLenum(GL_INVALID_ENUM));
        ASSERT_EQ(DebugMessages().size(), 1u) << "KHR_debug does not reach the test";
        DebugMessages().clear();
        hbao_ = std::make_unique<OgreHBAO>(app_->root());
        argv_ = {"ogre_app"};
        for (const std::string& a : args)
            argv_.push_back(a.c_str());
        OgreOptions o;
        o.startup.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
        o.startup.configDirectory = HBAO_CONFIG_DIR;
        o.startup.userConfig = ini;
        o.startup.argc = static_cast<int>(argv_.size());
        o.startup.argv = argv_.data();
        const plugin::StartupResult started = hbao_->StartUp(o);
        ASSERT_TRUE(started) << started.detail;
    }
    void TearDown() override {
        if (hbao_) hbao_->ShutDown();
        hbao_.reset();
        for (const std::string& m : DebugMessages())
            ADD_FAILURE() << m;
        if (app_) Gl<PFNGLDEBUGMESSAGECALLBACKPROC>("glDebugMessageCallback")(nullptr, nullptr);
        app_.reset();
    }

    Ogre::CompositorInstance* Instance(const char* name = kCompositorName) {
        Ogre::CompositorManager& m = Ogre::CompositorManager::getSingleton();
        if (!m.hasCompositorChain(&app_->viewport())) return nullptr;
        return m.getCompositorChain(&app_->viewport())->getCompositor(name);
    }
    GLuint TextureName(const char* texture, size_t mrt, const char* compositor = kCompositorName) {
        GLuint name = 0;
        Instance(compositor)->getTextureInstance(texture, mrt)->getCustomAttribute("GLID", &name);
        return name;
    }
    // A texture's level 0 as GL stores it: row 0 first (for OGRE's render textures, the top row
    // of the image; Tests/../OgreProjection.h says why).
    std::vector<float> ReadDepth(GLuint texture, unsigned width = kWidth,
                                 unsigned height = kHeight) {
        std::vector<float> texels(size_t(width) * height);
        Gl<PFNGLGETTEXTUREIMAGEPROC>("glGetTextureImage")(
            texture, 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(texels.size() * 4), texels.data());
        return texels;
    }
    std::vector<uint8_t> ReadRgba8(GLuint texture, unsigned width = kWidth,
                                   unsigned height = kHeight) {
        std::vector<uint8_t> texels(size_t(width) * height * 4);
        Gl<PFNGLGETTEXTUREIMAGEPROC>("glGetTextureImage")(texture, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                                                          GLsizei(texels.size()), texels.data());
        return texels;
    }
    void Console(const std::string& line) {
        const plugin::CommandResult r = hbao_->ExecuteConsoleLine(line);
        ASSERT_TRUE(r.ok) << line << ": " << r.output;
    }
    void Frame() {
        ASSERT_TRUE(app_->RenderFrame());
        ASSERT_TRUE(hbao_->LastViewResult()) << hbao_->LastViewResult().detail;
    }

    std::unique_ptr<OgreApp> app_;
    std::unique_ptr<OgreHBAO> hbao_;
    std::vector<const char*> argv_;
};

// The projection of OgreProjection.h, checked on what OGRE drew: every covered pixel of the lower
// third of the colonnade view that sees the ground (world y = 0) must unproject, through that
// projection and OGRE's camera, onto the ground. A flipped row order puts those rows on the walls
// and columns above; a wrong clip range or layout moves every point off the plane.
TEST_F(OgreIntegration, ProjectionUnprojectsOgresDepthOntoOgresGeometry) {
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    Frame();
    Ogre::RenderSystem* rs = app_->root().getRenderSystem();
    const Ogre::TexturePtr& depthTexture = Instance()->getTextureInstance("scene", 1);
    ASSERT_TRUE(depthTexture->getBuffer()->getRenderTarget()->requiresTextureFlipping());
    const Projection p = ProjectionOf(app_->camera(), true, rs->isReverseDepthBufferEnabled());
    EXPECT_EQ(p.matrix.layout, MatrixLayout::RowMajor);
    EXPECT_EQ(p.ndcYAtFirstRow, NdcYAtFirstRow::PlusOne);
    EXPECT_EQ(p.clipDepthRange, ClipDepthRange::MinusOneToOne);
    // The library reads the camera's planes out of the matrix.
    ProjectionDepthRange range;
    ASSERT_TRUE(GetProjectionDepthRange(p, &range));
    EXPECT_NEAR(range.nearPlane, app_->camera().getNearClipDistance(), 1e-4);
    EXPECT_NEAR(range.farPlane, app_->camera().getFarClipDistance(),
                1e-3 * app_->camera().getFarClipDistance());

    const std::vector<float> depth = ReadDepth(TextureName("scene", 1));
    // Row and depth to NDC as the projection's fields say, the way the library reads them.
    const auto RowToNdcY = [](const Projection& q, unsigned row) {
        const float fromTop = 2.0f * (float(row) + 0.5f) / kHeight;
        return q.ndcYAtFirstRow == NdcYAtFirstRow::PlusOne ? 1.0f - fromTop : fromTop - 1.0f;
    };
    const auto DepthToNdcZ = [](const Projection& q, float d) {
        return q.clipDepthRange == ClipDepthRange::MinusOneToOne ? 2.0f * d - 1.0f : d;
    };
    Ogre::Matrix4 projection;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            projection[r][c] = p.matrix.m[4 * r + c];
    const Ogre::Matrix4 clipToWorld = (projection * app_->camera().getViewMatrix()).inverse();
    size_t onGround = 0, covered = 0;
    for (unsigned row = 2 * kHeight / 3; row < kHeight; ++row) {
        for (unsigned x = 0; x < kWidth; ++x) {
            const float d = depth[size_t(row) * kWidth + x];
            if (d >= 1.0f) continue;
            ++covered;
            const Ogre::Vector4 ndc(2.0f * (float(x) + 0.5f) / kWidth - 1.0f, RowToNdcY(p, row),
                                    DepthToNdcZ(p, d), 1.0f);
            const Ogre::Vector4 w = clipToWorld * ndc;
            onGround += std::abs(w.y / w.w) < 0.01f;
        }
    }
    std::printf("    %zu of %zu covered pixels of the lower third unproject onto y = 0\n", onGround,
                covered);
    ASSERT_GT(covered, size_t(kWidth) * kHeight / 6);
    // Not every one: the columns' plinths and the wall reach into the lower third.
    EXPECT_GT(onGround, covered / 2);
}

// The AO OGRE's pass wrote, against the CPU reference run on the depth OGRE rendered, with the
// same projection and the console's parameters: the conformance suite's tolerances. Once for the
// whole window, once for a viewport of part of it (the compositor's textures are the viewport's
// size, and the camera's aspect ratio follows it).
TEST_F(OgreIntegration, AOEqualsTheCpuReferenceOnOgresDepth) {
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    for (bool part : {false, true}) {
        SCOPED_TRACE(part ? "viewport of part of the window" : "whole window");
        if (part) app_->viewport().setDimensions(0.1f, 0.2f, 0.6f, 0.5f);
        Frame();
        const Ogre::TexturePtr& depthTexture = Instance()->getTextureInstance("scene", 1);
        const unsigned w = unsigned(depthTexture->getWidth()),
                       h = unsigned(depthTexture->getHeight());
        EXPECT_EQ(w, unsigned(app_->viewport().getActualWidth()));
        EXPECT_EQ(h, unsigned(app_->viewport().getActualHeight()));
        const std::vector<float> depth = ReadDepth(TextureName("scene", 1), w, h);
        const std::vector<uint8_t> ao = ReadRgba8(TextureName("ao", 0), w, h);

        reference::Image<float> depthImage(w, h);
        depthImage.texels = depth;
        reference::Inputs inputs;
        inputs.depth.type = DepthType::HardwareDepths;
        inputs.depth.projection = ProjectionOf(app_->camera(), true, false);
        inputs.depthTexture = &depthImage;
        reference::Image<reference::Float4> target(w, h);
        reference::Output output;
        output.desc.blendMode = BlendMode::OverwriteRGB;
        output.target = &target;
        reference::Intermediates intermediates;
        const Parameters parameters = hbao_->Plugin().Console().Snapshot().parameters;
        const Result r = reference::Render(inputs, parameters, output, &intermediates);
        ASSERT_TRUE(r) << r.detail;

        std::vector<double> gpu, cpu;
        double darkest = 1.0;
        for (size_t i = 0; i < depth.size(); ++i) {
            gpu.push_back(ao[4 * i] / 255.0);
            cpu.push_back(target.texels[i].r);
            darkest = std::min(darkest, cpu.back());
        }
        // The view has AO to compare: the colonnade's slots are dark.
        EXPECT_LT(darkest, 0.5);
        hbao::testing::ExpectConforms("AO", hbao::testing::Compare(gpu, cpu));
    }
}

// With the AO 1 everywhere (both AO weights 0), the frame OGRE shows through the HBAOPlus
// compositor equals, bit for bit, the frame of a compositor that is the same but clears the AO
// texture to white instead of running the pass: OGRE's draws after the pass, in that frame and
// the next, found the GL state as OGRE had left it.
TEST_F(OgreIntegration, FrameWhereTheAOIsOneEqualsTheFrameWithoutThePass) {
    Console("r.HBAO.SmallScaleAO 0");
    Console("r.HBAO.LargeScaleAO 0");
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    std::vector<std::vector<uint8_t>> withPass;
    for (int i = 0; i < 3; ++i) {
        Frame();
        withPass.push_back(app_->ReadWindow());
    }
    const uint64_t views = hbao_->ViewsRendered();
    EXPECT_EQ(views, 3u);
    Console("r.HBAO.Enable 0");  // the HBAOPlus instance stays, disabled
    Ogre::CompositorInstance* control = Ogre::CompositorManager::getSingleton().addCompositor(
        &app_->viewport(), "HBAOPlusTest/WhiteAO");
    ASSERT_NE(control, nullptr);
    control->setEnabled(true);
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(app_->RenderFrame());
        EXPECT_EQ(withPass[i], app_->ReadWindow()) << "frame " << i;
    }
    EXPECT_EQ(hbao_->ViewsRendered(), views);
    // And the frames are of the scene, not of an empty target.
    std::set<uint32_t> colours;
    for (size_t i = 0; i < withPass[0].size(); i += 4) {
        colours.insert(uint32_t(withPass[0][i]) << 16 | uint32_t(withPass[0][i + 1]) << 8 |
                       withPass[0][i + 2]);
    }
    EXPECT_GT(colours.size(), 50u);
}

// r.HBAO.Enable toggles the compositor instance: the same instance, its textures and the HBAO+
// context kept; off, OGRE's window shows exactly the frame of a viewport with no compositor.
TEST_F(OgreIntegration, EnableTogglesTheCompositorWithoutRecreatingIt) {
    ASSERT_TRUE(app_->RenderFrame());
    const std::vector<uint8_t> plain = app_->ReadWindow();
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    Frame();
    Ogre::CompositorInstance* instance = Instance();
    ASSERT_NE(instance, nullptr);
    EXPECT_TRUE(instance->getEnabled());
    const GLuint aoTexture = TextureName("ao", 0);
    const gl::Context* context = hbao_->Plugin().GLContext();
    ASSERT_NE(context, nullptr);
    const std::vector<uint8_t> withAO = app_->ReadWindow();
    EXPECT_NE(withAO, plain);

    Console("r.HBAO.Enable 0");
    ASSERT_TRUE(app_->RenderFrame());
    EXPECT_EQ(Instance(), instance);
    EXPECT_FALSE(instance->getEnabled());
    EXPECT_EQ(app_->ReadWindow(), plain);
    const uint64_t views = hbao_->ViewsRendered();

    Console("r.HBAO.Enable 1");
    Frame();
    EXPECT_EQ(Instance(), instance);
    EXPECT_TRUE(instance->getEnabled());
    EXPECT_EQ(TextureName("ao", 0), aoTexture);
    EXPECT_EQ(hbao_->Plugin().GLContext(), context);
    EXPECT_EQ(hbao_->ViewsRendered(), views + 1);
    EXPECT_EQ(app_->ReadWindow(), withAO);
}

// 100 frames, the view resized every 25 and a console change every 10: after the first frame at
// each size, the HBAO+ context makes no GL object (its statistics count every one it makes). The
// view is resized through the viewport's dimensions, which size the compositor's textures as a
// window's would: OGRE's GLX window does not resize on an Xvfb without a window manager. The
// changes are of values within one pass plan; a change of plan (r.HBAO.Blur, r.HBAO.StepCount:
// other shader variants) makes its pipelines and targets the first time it is seen and never
// again.
TEST_F(OgreIntegration, HundredFramesWithResizesAndConsoleChangesMakeNoObjectAfterTheFirst) {
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    const double sizes[][2] = {{1.0, 1.0}, {0.8, 0.8}, {1.0, 1.0}, {0.625, 0.5}};
    const char* changes[] = {"r.HBAO.Radius 2",         "r.HBAO.BlurSharpness 4",
                             "r.HBAO.Bias 0.2",         "r.HBAO.PowerExponent 3",
                             "r.HBAO.SmallScaleAO 1.5", "r.HBAO.Radius 1"};
    size_t change = 0;
    const auto statistics = [this] { return hbao_->Plugin().GLContext()->GetStatistics(); };
    const auto expectNothingMade = [](const ContextStatistics& before,
                                      const ContextStatistics& after, const std::string& when) {
        EXPECT_EQ(after.imagesCreated, before.imagesCreated) << when;
        EXPECT_EQ(after.memoryAllocations, before.memoryAllocations) << when;
        EXPECT_EQ(after.pipelinesCreated, before.pipelinesCreated) << when;
    };
    for (int frame = 0; frame < 100; ++frame) {
        const double* size = sizes[frame / 25];
        if (frame % 25 == 0) {
            app_->viewport().setDimensions(0, 0, Ogre::Real(size[0]), Ogre::Real(size[1]));
        }
        if (frame % 10 == 5) Console(changes[change++ % 6]);
        ContextStatistics before{};
        if (frame > 0) before = statistics();
        Frame();
        EXPECT_EQ(unsigned(app_->viewport().getActualWidth()), unsigned(size[0] * kWidth + 0.5))
            << "frame " << frame;
        EXPECT_EQ(Instance()->getTextureInstance("ao", 0)->getWidth(),
                  unsigned(size[0] * kWidth + 0.5))
            << "frame " << frame;
        if (frame % 25 != 0)
            expectNothingMade(before, statistics(), "frame " + std::to_string(frame));
    }
    EXPECT_EQ(hbao_->ViewsRendered(), 100u);
    // A change of plan, back and forth: only its first frames make anything.
    for (int round = 0; round < 3; ++round) {
        for (const char* line :
             {"r.HBAO.Blur 0", "r.HBAO.StepCount 8", "r.HBAO.Blur 1", "r.HBAO.StepCount 4"}) {
            Console(line);
            const ContextStatistics before = statistics();
            Frame();
            if (round > 0) expectNothingMade(before, statistics(), line);
        }
    }
}

// The console from every way an engine routes it: -cvar on the command line, a user ini, and
// console lines; a bad line is refused with the reason and changes nothing.
class OgreConsole : public OgreIntegration {
protected:
    void SetUp() override {
        ini_ = ::testing::TempDir() + "ogre_user.ini";
        std::ofstream(ini_) << "[SystemSettings]\nr.HBAO.Bias = 0.25\n";
        SetUpWith({"-cvar", "r.HBAO.Radius=2.5", "-cvar=r.HBAO.StepCount=8"}, ini_);
    }
    std::string ini_;
};

TEST_F(OgreConsole, CommandLineIniAndConsoleLinesReachThePlugin) {
    Parameters p = hbao_->Plugin().Console().Snapshot().parameters;
    EXPECT_FLOAT_EQ(p.radius, 2.5f);
    EXPECT_EQ(p.stepCount, StepCount::Eight);
    EXPECT_FLOAT_EQ(p.bias, 0.25f);
    Console("r.HBAO.Radius 1.5");
    const plugin::CommandResult bad = hbao_->ExecuteConsoleLine("r.HBAO.Radius banana");
    EXPECT_FALSE(bad.ok);
    EXPECT_NE(bad.output.find("r.HBAO.Radius"), std::string::npos) << bad.output;
    p = hbao_->Plugin().Console().Snapshot().parameters;
    EXPECT_FLOAT_EQ(p.radius, 1.5f);
    // And the pass renders with them.
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    Frame();
}

// Compositor scripts that get the pass wrong: the view is refused with a status naming the
// compositor and the input, OGRE's frame goes on, and the next good frame renders.
TEST_F(OgreIntegration, BadCompositorInputsAreRefusedWithTheReason) {
    struct Bad {
        const char* compositor;
        Status status;
        const char* says;
    } bads[] = {
        {"HBAOPlusTest/NoInput", Status::NullArgument, "no input 0"},
        {"HBAOPlusTest/ColourInput", Status::UnsupportedTextureFormat, "not a depth format"},
    };
    for (const Bad& bad : bads) {
        Ogre::CompositorInstance* instance = Ogre::CompositorManager::getSingleton().addCompositor(
            &app_->viewport(), bad.compositor);
        ASSERT_NE(instance, nullptr) << bad.compositor;
        instance->setEnabled(true);
        ASSERT_TRUE(app_->RenderFrame());
        const Result r = hbao_->LastViewResult();
        EXPECT_EQ(r.status, bad.status) << bad.compositor << ": " << r.detail;
        EXPECT_NE(std::string(r.detail).find(bad.compositor), std::string::npos) << r.detail;
        EXPECT_NE(std::string(r.detail).find(bad.says), std::string::npos) << r.detail;
        Ogre::CompositorManager::getSingleton().removeCompositor(&app_->viewport(), bad.compositor);
    }
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    Frame();
}

// An application that deletes OGRE's Root before the integration: OgreHBAO sees the Root gone,
// touches nothing of OGRE's, and its destructor returns (OGRE's GL context, and every GL object
// of the HBAO+ context in it, went with the Root).
TEST_F(OgreIntegration, DestroyedAfterTheRootReturnsCleanly) {
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    Frame();
    Gl<PFNGLDEBUGMESSAGECALLBACKPROC>("glDebugMessageCallback")(nullptr, nullptr);
    for (const std::string& m : DebugMessages())
        ADD_FAILURE() << m;
    DebugMessages().clear();
    app_.reset();
    hbao_.reset();
    SUCCEED();
}

// The GL objects alive now, by name, of every kind the HBAO+ context makes.
std::set<std::pair<int, GLuint>> LiveGLObjects() {
    using IsFunction = GLboolean(APIENTRY*)(GLuint);
    const IsFunction kinds[] = {
        Gl<IsFunction>("glIsTexture"),     Gl<IsFunction>("glIsBuffer"),
        Gl<IsFunction>("glIsProgram"),     Gl<IsFunction>("glIsShader"),
        Gl<IsFunction>("glIsFramebuffer"), Gl<IsFunction>("glIsVertexArray"),
        Gl<IsFunction>("glIsQuery"),       Gl<IsFunction>("glIsSampler"),
    };
    std::set<std::pair<int, GLuint>> live;
    for (int k = 0; k < 8; ++k) {
        for (GLuint name = 1; name < 4096; ++name) {
            if (kinds[k](name) == GL_TRUE) live.insert({k, name});
        }
    }
    return live;
}

// Shut-down, before the Root is deleted: the compositor removed from the viewport, the pass
// unregistered, no frame listener left, and every GL object the HBAO+ context made deleted.
TEST_F(OgreIntegration, ShutDownReleasesEverythingBeforeTheRootIsDeleted) {
    // OGRE's own objects first, those of the compositor's last pass among them: a frame of the
    // same compositor without the pass.
    Ogre::CompositorManager& manager = Ogre::CompositorManager::getSingleton();
    manager.addCompositor(&app_->viewport(), "HBAOPlusTest/WhiteAO")->setEnabled(true);
    ASSERT_TRUE(app_->RenderFrame());
    manager.removeCompositor(&app_->viewport(), "HBAOPlusTest/WhiteAO");
    ASSERT_TRUE(app_->RenderFrame());
    const std::set<std::pair<int, GLuint>> beforeHBAO = LiveGLObjects();
    ASSERT_TRUE(hbao_->AddToViewport(app_->viewport()));
    Frame();
    Frame();
    const std::set<std::pair<int, GLuint>> withHBAO = LiveGLObjects();
    EXPECT_GT(withHBAO.size(), beforeHBAO.size());

    hbao_->ShutDown();
    EXPECT_FALSE(hbao_->Plugin().Started());
    EXPECT_EQ(hbao_->Plugin().GLContext(), nullptr);
    EXPECT_EQ(Instance(), nullptr);
    EXPECT_FALSE(Ogre::CompositorManager::getSingleton().hasCustomCompositionPass(kCustomPassName));
    const uint64_t views = hbao_->ViewsRendered();
    ASSERT_TRUE(app_->RenderFrame());
    EXPECT_EQ(hbao_->ViewsRendered(), views);
    for (const auto& object : LiveGLObjects()) {
        EXPECT_TRUE(beforeHBAO.count(object) == 1) << "GL object kind " << object.first << " name "
                                                   << object.second << " outlived ShutDown";
    }
    hbao_->ShutDown();  // twice is harmless
}

}  // namespace
}  // namespace hbao::ogre::testing
