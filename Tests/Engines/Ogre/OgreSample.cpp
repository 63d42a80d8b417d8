// The OGRE sample: the bundled courtyard in OGRE 1.12 (GL3Plus, on the X display), rendered with
// the HBAOPlus compositor off and on, written as PNGs:
//
//   hbao_ogre_sample --out DIR [--width W] [--height H] [--camera NAME] [--ini FILE]
//                    [-cvar r.HBAO.Radius=2 ...] [--console "r.HBAO.Quality High" ...]
//
// DIR/without_hbao.png and DIR/with_hbao.png are OGRE's window; DIR/ao.png is the AO texture the
// pass wrote; DIR/ogre.log is OGRE's log, the plugin's lines among it. -cvar, --ini and --console
// lines reach the plugin's console as an engine's would.
#include <hbao_ogre/OgreHBAO.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "OgreTestApp.h"

namespace {

using hbao::ogre::testing::OgreApp;

bool WritePng(const std::string& path, unsigned w, unsigned h, const std::vector<uint8_t>& rgba) {
    if (stbi_write_png(path.c_str(), int(w), int(h), 4, rgba.data(), int(w) * 4) == 0) {
        std::fprintf(stderr, "hbao_ogre_sample: cannot write %s\n", path.c_str());
        return false;
    }
    std::printf("wrote %s\n", path.c_str());
    return true;
}

// The AO texture of the viewport's HBAOPlus compositor, top row first (OGRE keeps render
// textures upside down in GL; blitToMemory returns them the right way up).
std::vector<uint8_t> ReadAO(OgreApp& app) {
    Ogre::CompositorChain* chain =
        Ogre::CompositorManager::getSingleton().getCompositorChain(&app.viewport());
    Ogre::CompositorInstance* instance = chain->getCompositor(hbao::ogre::kCompositorName);
    const Ogre::TexturePtr& ao = instance->getTextureInstance("ao", 0);
    std::vector<uint8_t> pixels(size_t(ao->getWidth()) * ao->getHeight() * 4);
    Ogre::PixelBox box(ao->getWidth(), ao->getHeight(), 1, Ogre::PF_BYTE_RGBA, pixels.data());
    ao->getBuffer()->blitToMemory(box);
    // The pass writes RGB and keeps the texture's alpha, which nothing has written.
    for (size_t i = 3; i < pixels.size(); i += 4)
        pixels[i] = 255;
    return pixels;
}

int Usage(const char* why) {
    std::fprintf(stderr,
                 "hbao_ogre_sample: %s\nusage: hbao_ogre_sample --out DIR [--width W] "
                 "[--height H] [--camera NAME] [--ini FILE] [-cvar NAME=VALUE] "
                 "[--console LINE]\n",
                 why);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    hbao::ogre::testing::OgreAppOptions appOptions;
    std::string out, ini;
    std::vector<std::string> consoleLines;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--out" && hasValue) {
            out = argv[++i];
        } else if (a == "--width" && hasValue) {
            appOptions.width = unsigned(std::strtoul(argv[++i], nullptr, 10));
        } else if (a == "--height" && hasValue) {
            appOptions.height = unsigned(std::strtoul(argv[++i], nullptr, 10));
        } else if (a == "--camera" && hasValue) {
            appOptions.camera = argv[++i];
        } else if (a == "--ini" && hasValue) {
            ini = argv[++i];
        } else if (a == "--console" && hasValue) {
            consoleLines.push_back(argv[++i]);
        } else if (a == "-cvar" && hasValue) {
            ++i;  // the plugin reads -cvar from the command line itself
        } else if (a.rfind("-cvar=", 0) != 0) {
            return Usage(("unknown argument " + a).c_str());
        }
    }
    if (out.empty()) return Usage("--out is required");
    if (appOptions.width < 8 || appOptions.height < 8 || appOptions.width > 8192 ||
        appOptions.height > 8192) {
        return Usage("--width and --height must be within 8..8192");
    }

    appOptions.log = out + "/ogre.log";
    std::string error;
    std::unique_ptr<OgreApp> app = OgreApp::Create(appOptions, &error);
    if (!app) {
        std::fprintf(stderr, "hbao_ogre_sample: %s\n", error.c_str());
        return 1;
    }
    int status = 0;
    {
        hbao::ogre::OgreHBAO hbao(app->root());
        hbao::ogre::OgreOptions options;
        options.startup.descriptorPath = HBAO_PLUGIN_DESCRIPTOR;
        options.startup.configDirectory = HBAO_CONFIG_DIR;
        options.startup.userConfig = ini;
        options.startup.argc = argc;
        options.startup.argv = argv;
        const hbao::plugin::StartupResult started = hbao.StartUp(options);
        if (!started) {
            std::fprintf(stderr, "hbao_ogre_sample: HBAO+ did not start: %s\n",
                         started.detail.c_str());
            return 1;
        }
        for (const std::string& line : consoleLines) {
            const hbao::plugin::CommandResult r = hbao.ExecuteConsoleLine(line);
            std::printf("> %s\n%s\n", line.c_str(), r.output.c_str());
            if (!r.ok) status = 1;
        }
        const hbao::Result added = hbao.AddToViewport(app->viewport());
        if (!added) {
            std::fprintf(stderr, "hbao_ogre_sample: %s\n", added.detail);
            return 1;
        }
        const bool enabled = hbao.Plugin().Console().Snapshot().enable;
        const unsigned w = app->window().getWidth(), h = app->window().getHeight();
        hbao.ExecuteConsoleLine("r.HBAO.Enable 0");
        app->RenderFrame();
        if (!WritePng(out + "/without_hbao.png", w, h, app->ReadWindow())) status = 1;
        hbao.ExecuteConsoleLine(enabled ? "r.HBAO.Enable 1" : "r.HBAO.Enable 0");
        app->RenderFrame();
        if (!hbao.LastViewResult()) {
            std::fprintf(stderr, "hbao_ogre_sample: the HBAO+ pass failed: %s\n",
                         hbao.LastViewResult().detail);
            status = 1;
        }
        if (!WritePng(out + "/with_hbao.png", w, h, app->ReadWindow())) status = 1;
        if (enabled && !WritePng(out + "/ao.png", w, h, ReadAO(*app))) status = 1;
        hbao.ShutDown();
    }
    app.reset();
    return status;
}
