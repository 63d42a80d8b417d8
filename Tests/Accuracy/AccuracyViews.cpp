#include "AccuracyViews.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "CommandLine.h"
#include "ProceduralMeshes.h"

namespace hbao::accuracy {

std::vector<View> TrainingViews() {
    return {
        {"courtyard", "overview", {1.0, 2.0}},
        {"courtyard", "figure", {0.5, 2.0}},
        {"assimp:glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
         "auto",
         {0.02, 0.05},
         true},
        {"procedural:spheres-by-a-wall", "front", {0.5, 1.0}},
        {"procedural:box-field", "above", {0.5, 1.0}},
    };
}

mini::GltfScene LoadViewScene(const std::string& scene) {
    if (scene == "procedural:spheres-by-a-wall") return SpheresByAWall();
    if (scene == "procedural:box-field") return BoxField();
    std::string path = scene == "courtyard" ? mini::BundledScenePath() : scene;
    if (path.rfind("assimp:", 0) == 0) path = "/usr/share/assimp/models/" + path.substr(7);
    mini::GltfScene s;
    std::string error;
    if (!mini::LoadScene(path, &s, &error)) throw std::runtime_error(error);
    return s;
}

std::string ViewTag(const View& view, double radius) {
    std::string tag = std::filesystem::path(view.scene).stem().string() + "-" + view.camera + "-r" +
                      std::to_string(radius).substr(0, 5);
    std::replace(tag.begin(), tag.end(), ':', '-');
    return tag;
}

}  // namespace hbao::accuracy
