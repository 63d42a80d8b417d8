// A small OGRE 1.12 application for the integration's sample and tests: a Root with no
// plugins.cfg, the GL3Plus render system loaded from OGRE's plugin folder, one render window on
// the X display (Xvfb in the tests), the bundled courtyard glTF as OGRE manual objects lit by the
// sample's own material, and the glTF's camera of a given name. Everything is OGRE's: it draws
// nothing itself.
#pragma once

#include <Ogre.h>

#include <memory>
#include <string>

namespace hbao::ogre::testing {

struct OgreAppOptions {
    unsigned width = 320, height = 180;
    std::string camera = "overview";  // a camera of the glTF file, by name
    std::string scene = HBAO_OGRE_COURTYARD;
    std::string log;  // OGRE's log file ("": none is written)
};

class OgreApp {
public:
    // Null, with *error saying why, where OGRE, the display or the scene fails.
    static std::unique_ptr<OgreApp> Create(const OgreAppOptions& options, std::string* error);
    ~OgreApp();

    Ogre::Root& root() { return *root_; }
    Ogre::RenderWindow& window() { return *window_; }
    Ogre::Viewport& viewport() { return *viewport_; }
    Ogre::Camera& camera() { return *camera_; }
    Ogre::SceneManager& scene() { return *scene_; }

    // One frame through Root::renderOneFrame (which updates the window, its compositors
    // included), then the window's pixels, top row first, RGBA8.
    bool RenderFrame();
    std::vector<uint8_t> ReadWindow() const;
    // Resizes the window and its viewport (the compositors' textures follow).
    void Resize(unsigned width, unsigned height);

    // The integration's Media folder and the sample's, as resource locations of one group, then
    // that group initialised; call before the scene's materials are used.
    static void AddMedia();

private:
    OgreApp() = default;
    bool Build(const OgreAppOptions& options, std::string* error);
    std::unique_ptr<Ogre::LogManager> logs_;
    Ogre::Root* root_ = nullptr;
    Ogre::RenderWindow* window_ = nullptr;
    Ogre::SceneManager* scene_ = nullptr;
    Ogre::Camera* camera_ = nullptr;
    Ogre::Viewport* viewport_ = nullptr;
};

}  // namespace hbao::ogre::testing
