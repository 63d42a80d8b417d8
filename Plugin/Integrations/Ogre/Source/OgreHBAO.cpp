#include <GL/glcorearb.h>
#include <Ogre.h>
#include <OgreCompositorChain.h>
#include <OgreCompositorInstance.h>
#include <OgreCompositorManager.h>
#include <OgreCustomCompositionPass.h>
#include <hbao_ogre/OgreHBAO.h>
#include <hbao_ogre/OgreProjection.h>

#include <algorithm>
#include <cstdio>
#include <vector>

// GLX's loader, declared here: <GL/glx.h> brings Xlib's macros (Status, Bool, None), which
// collide with the library's names.
extern "C" void (*glXGetProcAddressARB(const unsigned char* name))();

namespace hbao::ogre {

namespace {

// OGRE's GL3Plus render system is GLX only; its context's entry points come from GLX.
void* GetGLProcAddress(const char* name, void*) {
    return reinterpret_cast<void*>(
        glXGetProcAddressARB(reinterpret_cast<const unsigned char*>(name)));
}

constexpr const char* kGL3PlusName = "OpenGL 3+ Rendering Subsystem";

// The integration's refusals as the library's Result (the plugin's own builder, PluginResult.h,
// is not installed, and the integration builds as an engine would).
Result Failure(Status status, const std::string& detail) {
    Result r;
    r.status = status;
    std::snprintf(r.detail, sizeof r.detail, "%s", detail.c_str());
    return r;
}

}  // namespace

struct OgreHBAO::State : public plugin::EngineAdapter,
                         public Ogre::FrameListener,
                         public Ogre::Viewport::Listener,
                         public Ogre::CustomCompositionPass {
    Ogre::Root& root;
    plugin::HBAOPlugin plugin;
    plugin::GLDevice device;
    OgreOptions options;
    bool passRegistered = false, listening = false;
    std::vector<std::pair<Ogre::Viewport*, Ogre::CompositorInstance*>> viewports;
    PFNGLGETINTEGERVPROC getIntegerv = nullptr;
    Result lastView;
    uint64_t viewsRendered = 0;

    explicit State(Ogre::Root& r) : root(r) {}

    // EngineAdapter.
    plugin::Rhi GetRhi() const override { return plugin::Rhi::OpenGL; }
    const plugin::GLDevice* GetGLDevice() const override { return &device; }
    void RegisterPostProcessPass(plugin::InjectionPoint, const char* passName) override {
        Ogre::CompositorManager::getSingleton().registerCustomCompositionPass(kCustomPassName,
                                                                              this);
        passRegistered = true;
        Log(plugin::LogLevel::Info, (std::string("the plugin's pass \"") + passName +
                                     "\" is the compositor pass render_custom " + kCustomPassName)
                                        .c_str());
    }
    void Log(plugin::LogLevel level, const char* message) override {
        const Ogre::LogMessageLevel ogreLevel =
            level == plugin::LogLevel::Error     ? Ogre::LML_CRITICAL
            : level == plugin::LogLevel::Warning ? Ogre::LML_WARNING
                                                 : Ogre::LML_NORMAL;
        // After the Root (and its log) went, the lines go to stderr.
        Ogre::LogManager* logs = Ogre::LogManager::getSingletonPtr();
        if (logs != nullptr) {
            logs->logMessage(std::string("HBAO+: ") + message, ogreLevel);
        } else {
            std::fprintf(stderr, "HBAO+: %s\n", message);
        }
    }

    // FrameListener: the console's snapshot of the frame, and the compositors in step with it.
    bool frameStarted(const Ogre::FrameEvent&) override {
        plugin.BeginFrame();
        const bool enable = plugin.FrameSettings().enable;
        for (auto& [viewport, instance] : viewports) {
            if (instance->getEnabled() != enable) instance->setEnabled(enable);
        }
        return true;
    }

    // Viewport::Listener: a viewport destroyed before ShutDown takes its chain with it.
    void viewportDestroyed(Ogre::Viewport* viewport) override {
        viewports.erase(std::remove_if(viewports.begin(), viewports.end(),
                                       [viewport](const auto& v) { return v.first == viewport; }),
                        viewports.end());
    }

    // CustomCompositionPass: OGRE makes an operation each time it compiles the chain; it holds
    // nothing but where to find its inputs, which it looks up again on every execution (textures
    // are recreated when the viewport is resized).
    class Operation : public Ogre::CompositorInstance::RenderSystemOperation {
    public:
        Operation(State& state, Ogre::CompositorInstance* instance, Ogre::String depth, size_t mrt)
            : state_(state), instance_(instance), depth_(std::move(depth)), mrt_(mrt) {}
        void execute(Ogre::SceneManager*, Ogre::RenderSystem* rs) override {
            state_.lastView = state_.RenderView(*instance_, depth_, mrt_, *rs);
            ++state_.viewsRendered;
        }

    private:
        State& state_;
        Ogre::CompositorInstance* instance_;
        Ogre::String depth_;
        size_t mrt_;
    };
    Ogre::CompositorInstance::RenderSystemOperation* createOperation(
        Ogre::CompositorInstance* instance, const Ogre::CompositionPass* pass) override {
        const Ogre::CompositionPass::InputTex& input = pass->getInput(0);
        return OGRE_NEW Operation(*this, instance, input.name, input.mrtIndex);
    }

    Result RenderView(Ogre::CompositorInstance& instance, const Ogre::String& depthName,
                      size_t depthMrt, Ogre::RenderSystem& rs) {
        const std::string where = "compositor \"" + instance.getCompositor()->getName() +
                                  "\", pass render_custom " + kCustomPassName;
        if (depthName.empty()) {
            return LogFailed(
                Failure(Status::NullArgument,
                        where + ": no input 0 (the depth texture: input 0 NAME [MRT])"));
        }
        const Ogre::TexturePtr& depth = instance.getTextureInstance(depthName, depthMrt);
        if (!depth) {
            return LogFailed(Failure(Status::GLInvalidTextureObject,
                                     where + ": input 0 \"" + depthName + "\" " +
                                         std::to_string(depthMrt) + " is no texture of it"));
        }
        if (!Ogre::PixelUtil::isDepth(depth->getFormat())) {
            return LogFailed(
                Failure(Status::UnsupportedTextureFormat,
                        where + ": input 0 \"" + depthName + "\" " + std::to_string(depthMrt) +
                            " is " + Ogre::PixelUtil::getFormatName(depth->getFormat()) +
                            ", not a depth format (PF_DEPTH16, PF_DEPTH24_STENCIL8, PF_DEPTH32, "
                            "PF_DEPTH32F)"));
        }
        Ogre::Viewport* viewport = rs._getViewport();
        Ogre::Camera* camera = instance.getChain()->getViewport()->getCamera();
        if (viewport == nullptr || camera == nullptr) {
            return LogFailed(Failure(Status::NullArgument, where + ": no viewport or camera"));
        }
        Ogre::RenderTarget& target = *viewport->getTarget();
        Ogre::RenderTarget* depthTarget = depth->getBuffer()->getRenderTarget();
        const bool depthFlipped = depthTarget == nullptr || depthTarget->requiresTextureFlipping();
        if (depthFlipped != target.requiresTextureFlipping()) {
            return LogFailed(Failure(
                Status::InvalidProjectionMatrix,
                where + ": its target \"" + target.getName() +
                    "\" is a window and the depth a texture (OGRE stores them upside down of "
                    "each other): declare the pass in a render texture's target"));
        }

        gl::InputData input;
        // OGRE's GL render systems draw a multisampled render texture into a multisampled
        // renderbuffer and resolve it into the texture, which stays single-sampled (not run
        // here: the tests' window has no FSAA; a texture of another kind is refused by the
        // context, naming its target).
        input.depthTexture.target = GL_TEXTURE_2D;
        depth->getCustomAttribute("GLID", &input.depthTexture.name);
        input.depthTexture.info = {static_cast<uint32_t>(depth->getWidth()),
                                   static_cast<uint32_t>(depth->getHeight()), 1};
        input.depth.type = DepthType::HardwareDepths;
        input.depth.projection =
            ProjectionOf(*camera, depthFlipped, rs.isReverseDepthBufferEnabled());
        input.depth.metersToViewSpaceUnits = options.metersToWorldUnits;

        // The pass writes the target OGRE has bound for it.
        GLint framebuffer = 0;
        getIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
        gl::OutputData output;
        output.desc.blendMode = BlendMode::OverwriteRGB;
        output.target.framebuffer = static_cast<gl::GLuintType>(framebuffer);
        output.target.info = {target.getWidth(), target.getHeight(),
                              std::max(1u, target.getFSAA())};
        plugin::GLView view;
        view.input = input;
        view.output = output;
        const Result r = plugin.RenderView(view);  // the plugin logs its own failures
        return r;
    }

    Result LogFailed(const Result& r) {
        Log(plugin::LogLevel::Error, r.detail);
        return r;
    }
};

OgreHBAO::OgreHBAO(Ogre::Root& root) : state_(std::make_unique<State>(root)) {}

OgreHBAO::~OgreHBAO() {
    ShutDown();
}

plugin::StartupResult OgreHBAO::StartUp(const OgreOptions& options) {
    State& s = *state_;
    const auto refuse = [](plugin::StartupStatus status, const std::string& why) {
        plugin::StartupResult r;
        r.status = status;
        r.detail = why;
        if (Ogre::LogManager* logs = Ogre::LogManager::getSingletonPtr()) {
            logs->logMessage("HBAO+: " + why, Ogre::LML_CRITICAL);
        }
        return r;
    };
    if (s.plugin.Started()) {
        return refuse(plugin::StartupStatus::AlreadyStarted, "OgreHBAO::StartUp: already started");
    }
    Ogre::RenderSystem* rs = s.root.getRenderSystem();
    if (rs == nullptr || !s.root.isInitialised()) {
        return refuse(plugin::StartupStatus::MissingEngineDevice,
                      "OgreHBAO::StartUp: OGRE's Root has no initialised render system yet");
    }
    if (rs->getName() != kGL3PlusName) {
        return refuse(plugin::StartupStatus::BackendNotBuilt,
                      "OgreHBAO::StartUp: the render system is \"" + rs->getName() +
                          "\"; the HBAO+ integration runs on \"" + kGL3PlusName + "\" only");
    }
    s.options = options;
    s.device.getProcAddress = &GetGLProcAddress;
    s.device.framesInFlight = options.framesInFlight;
    s.device.enableTimestamps = options.enableTimestamps;
    s.getIntegerv =
        reinterpret_cast<PFNGLGETINTEGERVPROC>(GetGLProcAddress("glGetIntegerv", nullptr));
    if (s.getIntegerv == nullptr)
        return refuse(plugin::StartupStatus::MissingEngineDevice,
                      "OgreHBAO::StartUp: GLX has no glGetIntegerv");
    plugin::StartupResult started = s.plugin.StartUp(s, options.startup);
    if (!started) return started;
    s.root.addFrameListener(&s);
    s.listening = true;
    return started;
}

Result OgreHBAO::AddToViewport(Ogre::Viewport& viewport) {
    State& s = *state_;
    if (!s.plugin.Started()) {
        return Failure(Status::NullArgument, "OgreHBAO::AddToViewport: not started");
    }
    for (const auto& v : s.viewports) {
        if (v.first == &viewport) return Result{};
    }
    Ogre::CompositorManager& manager = Ogre::CompositorManager::getSingleton();
    if (!manager.getByName(kCompositorName, Ogre::RGN_AUTODETECT)) {
        return Failure(Status::NullArgument,
                       std::string("OgreHBAO::AddToViewport: no compositor \"") + kCompositorName +
                           "\" is loaded: add the integration's Media folder as a resource "
                           "location and initialise its group first");
    }
    Ogre::CompositorInstance* instance = manager.addCompositor(&viewport, kCompositorName);
    if (instance == nullptr) {
        return Failure(Status::NullArgument,
                       std::string("OgreHBAO::AddToViewport: OGRE did not add the compositor \"") +
                           kCompositorName + "\" (OGRE's log says why)");
    }
    instance->setEnabled(s.plugin.Console().Snapshot().enable);
    viewport.addListener(&s);
    s.viewports.emplace_back(&viewport, instance);
    return Result{};
}

plugin::CommandResult OgreHBAO::ExecuteConsoleLine(std::string_view line) {
    return plugin::ExecuteCommand(state_->plugin.Console(), line, plugin::SetBy::Console);
}

void OgreHBAO::ShutDown() {
    State& s = *state_;
    if (Ogre::Root::getSingletonPtr() != &s.root) {
        // The Root went first: OGRE's GL context, and every GL object in it, went with it. The
        // context's Release still calls GL (with no context current, which libglvnd ignores) and
        // frees its own memory; nothing of OGRE's is touched.
        s.viewports.clear();
        s.passRegistered = s.listening = false;
        s.plugin.ShutDown();
        return;
    }
    Ogre::CompositorManager* manager = Ogre::CompositorManager::getSingletonPtr();
    for (auto& [viewport, instance] : s.viewports) {
        viewport->removeListener(&s);
        if (manager != nullptr) manager->removeCompositor(viewport, kCompositorName);
    }
    s.viewports.clear();
    if (s.passRegistered && manager != nullptr) {
        manager->unregisterCustomCompositionPass(kCustomPassName);
    }
    s.passRegistered = false;
    if (s.listening) s.root.removeFrameListener(&s);
    s.listening = false;
    s.plugin.ShutDown();
}

plugin::HBAOPlugin& OgreHBAO::Plugin() {
    return state_->plugin;
}

Result OgreHBAO::LastViewResult() const {
    return state_->lastView;
}

uint64_t OgreHBAO::ViewsRendered() const {
    return state_->viewsRendered;
}

}  // namespace hbao::ogre
