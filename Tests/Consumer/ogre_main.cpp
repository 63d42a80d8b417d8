// An OGRE application's view of the installed Ogre component: its headers compile, its library
// links, and the compositor its header names is in the media folder the package gives.
#include <hbao_ogre/OgreHBAO.h>
#include <hbao_ogre/OgreProjection.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

int main() {
    std::ifstream file(std::string(HBAO_OGRE_MEDIA_DIR) + "/HBAOPlus.compositor");
    std::stringstream text;
    text << file.rdbuf();
    const std::string wanted = std::string("compositor ") + hbao::ogre::kCompositorName;
    const std::string pass = std::string("render_custom ") + hbao::ogre::kCustomPassName;
    if (text.str().find(wanted) == std::string::npos ||
        text.str().find(pass) == std::string::npos) {
        std::fprintf(stderr, "%s/HBAOPlus.compositor has no \"%s\" with \"%s\"\n",
                     HBAO_OGRE_MEDIA_DIR, wanted.c_str(), pass.c_str());
        return 1;
    }
    // Linked, not called: ProjectionOf needs OGRE's render system.
    volatile auto projectionOf = &hbao::ogre::ProjectionOf;
    std::printf("HBAO+ OGRE component: %s, ProjectionOf at %p\n", wanted.c_str(),
                reinterpret_cast<void*>(projectionOf));
    return 0;
}
