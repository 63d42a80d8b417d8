// The built-in scenes of the mini-engine, each with a few cameras.
#pragma once

#include <string>
#include <vector>

#include "ProceduralScene.h"

namespace hbao::mini {

struct CatalogEntry {
    std::string name;
    std::string description;
    scenes::Scene (*make)();
    // Eye and target of each camera; all look with a 60-degree vertical field of view.
    std::vector<std::pair<glm::dvec3, glm::dvec3>> cameras;
};

const std::vector<CatalogEntry>& SceneCatalog();
const CatalogEntry* FindScene(const std::string& name);

}  // namespace hbao::mini
