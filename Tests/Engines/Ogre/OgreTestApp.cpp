#include "OgreTestApp.h"

#include <GltfScene.h>

#include <cmath>

namespace hbao::ogre::testing {

namespace {

constexpr const char* kGroup = "HBAOPlusSample";

// One material per glTF base colour, cloned from the sample's lit material.
Ogre::MaterialPtr MaterialOf(const float colour[4]) {
    char name[96];
    std::snprintf(name, sizeof name, "HBAOSample/Lit/%.3f/%.3f/%.3f", colour[0], colour[1],
                  colour[2]);
    Ogre::MaterialManager& materials = Ogre::MaterialManager::getSingleton();
    Ogre::MaterialPtr m = materials.getByName(name, kGroup);
    if (m) return m;
    m = materials.getByName("HBAOSample/Lit", kGroup)->clone(name);
    m->getTechnique(0)->getPass(0)->getFragmentProgramParameters()->setNamedConstant(
        "baseColour", Ogre::ColourValue(colour[0], colour[1], colour[2], 1.0f));
    return m;
}

// The scene's triangles as one manual object, a section per glTF draw; vertices are already in
// world space, so the object's node is the root's.
bool AddScene(Ogre::SceneManager& scene, const mini::GltfScene& gltf) {
    Ogre::ManualObject* object = scene.createManualObject("Courtyard");
    for (const mini::GltfDraw& draw : gltf.draws) {
        object->begin(MaterialOf(draw.baseColor), Ogre::RenderOperation::OT_TRIANGLE_LIST);
        object->estimateVertexCount(draw.indexCount);
        object->estimateIndexCount(draw.indexCount);
        for (uint32_t i = 0; i < draw.indexCount; ++i) {
            const mini::GltfVertex& v = gltf.vertices[gltf.indices[draw.firstIndex + i]];
            object->position(v.position[0], v.position[1], v.position[2]);
            object->normal(v.normal[0], v.normal[1], v.normal[2]);
        }
        for (uint32_t i = 0; i + 2 < draw.indexCount; i += 3)
            object->triangle(i, i + 1, i + 2);
        object->end();
    }
    scene.getRootSceneNode()->attachObject(object);
    return true;
}

// The glTF camera as an OGRE camera: OGRE's cameras also look down -Z with +Y up.
void PlaceCamera(Ogre::Camera& camera, Ogre::SceneNode& node, const mini::GltfCamera& c,
                 double aspect) {
    const glm::dmat4& m = c.cameraToWorld;
    Ogre::Matrix3 axes;
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            axes[row][column] = static_cast<Ogre::Real>(m[column][row]);
        }
    }
    node.setPosition(Ogre::Vector3(Ogre::Real(m[3][0]), Ogre::Real(m[3][1]), Ogre::Real(m[3][2])));
    node.setOrientation(Ogre::Quaternion(axes));
    camera.setFOVy(Ogre::Radian(Ogre::Real(c.yfov)));
    camera.setNearClipDistance(Ogre::Real(c.znear));
    camera.setFarClipDistance(Ogre::Real(c.zfar));
    camera.setAspectRatio(Ogre::Real(aspect));
}

}  // namespace

void OgreApp::AddMedia() {
    Ogre::ResourceGroupManager& groups = Ogre::ResourceGroupManager::getSingleton();
    if (groups.resourceGroupExists(kGroup) && groups.isResourceGroupInitialised(kGroup)) return;
    groups.addResourceLocation(HBAO_OGRE_MEDIA_DIR, "FileSystem", kGroup);
    groups.addResourceLocation(HBAO_OGRE_SAMPLE_MEDIA_DIR, "FileSystem", kGroup);
    groups.initialiseResourceGroup(kGroup);
}

std::unique_ptr<OgreApp> OgreApp::Create(const OgreAppOptions& options, std::string* error) {
    std::unique_ptr<OgreApp> app(new OgreApp());
    try {
        if (!app->Build(options, error)) return nullptr;
    } catch (const Ogre::Exception& e) {
        *error = std::string("OGRE: ") + e.getFullDescription();
        return nullptr;
    }
    return app;
}

bool OgreApp::Build(const OgreAppOptions& options, std::string* error) {
    logs_ = std::make_unique<Ogre::LogManager>();
    logs_->createLog(options.log.empty() ? "hbao-ogre.log" : options.log, true, false,
                     options.log.empty());
    root_ = new Ogre::Root("", "", "");
    root_->loadPlugin(std::string(HBAO_OGRE_PLUGIN_DIR) + "/RenderSystem_GL3Plus");
    Ogre::RenderSystem* rs = root_->getRenderSystemByName("OpenGL 3+ Rendering Subsystem");
    if (rs == nullptr) {
        *error = "OGRE has no GL3Plus render system in " HBAO_OGRE_PLUGIN_DIR;
        return false;
    }
    root_->setRenderSystem(rs);
    root_->initialise(false);
    Ogre::NameValuePairList params;
    params["vsync"] = "false";
    window_ =
        root_->createRenderWindow("HBAO+ in OGRE", options.width, options.height, false, &params);
    window_->setAutoUpdated(true);
    AddMedia();

    mini::GltfScene gltf;
    const mini::GltfLoadResult loaded = mini::LoadGltfScene(options.scene, &gltf);
    if (!loaded.ok) {
        *error = loaded.message;
        return false;
    }
    const mini::GltfCamera* gltfCamera = nullptr;
    for (const mini::GltfCamera& c : gltf.cameras) {
        if (c.name == options.camera) gltfCamera = &c;
    }
    if (gltfCamera == nullptr || gltfCamera->orthographic) {
        *error = options.scene + ": no perspective camera \"" + options.camera + "\"";
        return false;
    }
    scene_ = root_->createSceneManager();
    scene_->setAmbientLight(Ogre::ColourValue(1, 1, 1));
    AddScene(*scene_, gltf);
    camera_ = scene_->createCamera("View");
    Ogre::SceneNode* node = scene_->getRootSceneNode()->createChildSceneNode();
    node->attachObject(camera_);
    PlaceCamera(*camera_, *node, *gltfCamera, double(options.width) / options.height);
    camera_->setAutoAspectRatio(true);
    viewport_ = window_->addViewport(camera_);
    viewport_->setBackgroundColour(Ogre::ColourValue(0.55f, 0.7f, 0.9f, 1.0f));
    return true;
}

OgreApp::~OgreApp() {
    delete root_;
}

bool OgreApp::RenderFrame() {
    return root_->renderOneFrame();
}

std::vector<uint8_t> OgreApp::ReadWindow() const {
    const unsigned w = window_->getWidth(), h = window_->getHeight();
    std::vector<uint8_t> pixels(size_t(w) * h * 4);
    Ogre::PixelBox box(w, h, 1, Ogre::PF_BYTE_RGBA, pixels.data());
    window_->copyContentsToMemory(Ogre::Box(0, 0, w, h), box, Ogre::RenderTarget::FB_AUTO);
    return pixels;
}

void OgreApp::Resize(unsigned width, unsigned height) {
    window_->resize(width, height);
    window_->windowMovedOrResized();
}

}  // namespace hbao::ogre::testing
