// HBAO+ as a post-process of OGRE 1.12 on its GL3Plus render system: the plugin started with an
// EngineAdapter of OGRE's, the custom composition pass "HBAOPlus" that a compositor script enables
// with one line, and the console (command line, ini, console lines) routed to the plugin.
//
// An application adds, after Root::initialise and the first render window:
//
//   hbao::ogre::OgreHBAO hbao(*root);
//   hbao::ogre::OgreOptions options;          // plugin.json, Config/, argc/argv, a user ini
//   if (!hbao.StartUp(options)) ...           // names what is wrong
//   ResourceGroupManager: add the Media folder (the compositor, its material and their GLSL:
//     Plugin/Integrations/Ogre/Media in the source tree, ${HBAOPlus_OGRE_MEDIA_DIR} installed)
//   hbao.AddToViewport(*viewport);            // the "HBAOPlus" compositor, on per r.HBAO.Enable
//   ... render frames; hbao.ExecuteConsoleLine("r.HBAO.Radius 2") from the game's console ...
//   hbao.ShutDown();                          // before the Root is deleted (the destructor does
//   it)
#pragma once

#include <hbao_plugin/ConsoleCommands.h>
#include <hbao_plugin/HBAOPlugin.h>

#include <memory>
#include <string>
#include <string_view>

namespace Ogre {
class Root;
class Viewport;
class CompositorInstance;
}  // namespace Ogre

namespace hbao::ogre {

// The name a compositor script gives the pass: `pass render_custom HBAOPlus { input 0 scene 1 }`,
// where input 0 is the depth texture (a PF_DEPTH* texture of the compositor, or the depth member
// of a multiple-render-target texture). The pass writes the AO (OverwriteRGB) into the colour
// attachment of the target it is declared in.
inline constexpr const char* kCustomPassName = "HBAOPlus";
// The ready compositor of Media/HBAOPlus.compositor: the scene into a colour + depth
// texture, the AO into a texture of its own, the scene multiplied by it onto the viewport.
inline constexpr const char* kCompositorName = "HBAOPlus";

struct OgreOptions {
    plugin::StartupOptions startup;  // descriptor, Config/, user ini, command line (-cvar)
    // World units per metre: r.HBAO.Radius is in metres.
    float metersToWorldUnits = 1.0f;
    uint32_t framesInFlight = 2;
    bool enableTimestamps = false;  // HBAOPlugin::GetTimings
};

class OgreHBAO {
public:
    explicit OgreHBAO(Ogre::Root& root);
    ~OgreHBAO();  // ShutDown()
    OgreHBAO(const OgreHBAO&) = delete;
    OgreHBAO& operator=(const OgreHBAO&) = delete;

    // Refuses a render system other than GL3Plus, or one not initialised, and whatever the plugin
    // refuses (its log lines go to OGRE's log). Registers the custom composition pass and a frame
    // listener that takes the console's snapshot each frame.
    plugin::StartupResult StartUp(const OgreOptions& options);
    // Adds the "HBAOPlus" compositor to the viewport's chain (enabled as r.HBAO.Enable says) and
    // keeps it in step with r.HBAO.Enable each frame: off, the compositor instance is disabled,
    // not removed, so its textures and the HBAO+ context stay for when it is on again.
    Result AddToViewport(Ogre::Viewport& viewport);
    // A console line as the game's console would send it ("r.HBAO.Radius 2", "r.HBAO.List").
    plugin::CommandResult ExecuteConsoleLine(std::string_view line);
    // Releases the HBAO+ context (with OGRE's GL context current, as it is between frames),
    // removes the compositors this added and unregisters the pass. Call it before deleting the
    // Root; it is safe to call twice.
    void ShutDown();

    plugin::HBAOPlugin& Plugin();
    // The result of the newest view the pass rendered (a failure is also in OGRE's log), and how
    // many views it has rendered.
    Result LastViewResult() const;
    uint64_t ViewsRendered() const;

    struct State;

private:
    std::unique_ptr<State> state_;
};

}  // namespace hbao::ogre
