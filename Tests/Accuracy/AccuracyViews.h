// The views the accuracy figures are measured on, shared by the time-against-error benchmark and
// the calibration: a scene ("courtyard", "assimp:<path under /usr/share/assimp/models>",
// "procedural:<name>" or a file path), a camera choice of the mini-engine and radii in metres or,
// relative, as fractions of the scene's bounding-box diagonal.
#pragma once

#include <string>
#include <vector>

#include "GltfScene.h"

namespace hbao::accuracy {

struct View {
    std::string scene, camera;
    std::vector<double> radii;
    bool radiiRelative = false;
};

// The training views: the courtyard's overview and figure cameras, assimp's 2CylinderEngine and
// two procedural scenes, two radii each.
std::vector<View> TrainingViews();

// Loads a view's scene (throws std::runtime_error naming the file on failure).
mini::GltfScene LoadViewScene(const std::string& scene);

// A file name for one view at one radius: "<scene stem>-<camera>-r<radius>".
std::string ViewTag(const View& view, double radius);

}  // namespace hbao::accuracy
