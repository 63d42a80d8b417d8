#include "SceneCatalog.h"

namespace hbao::mini {

const std::vector<CatalogEntry>& SceneCatalog() {
    static const std::vector<CatalogEntry> catalog = {
        {"courtyard",
         "walls, columns, steps, a corner box, a railing and a figure",
         scenes::Courtyard,
         {{{-2, 3, -6}, {0, 1, 4}}, {{5, 1.7, 0}, {-4, 1, 7}}, {{-6, 6, 0}, {-4, 0, 8}}}},
        {"crease",
         "a floor meeting a wall at 90 degrees",
         [] { return scenes::Crease(90.0); },
         {{{-4, 3, 0.5}, {0, 0.5, 0}}}},
        {"figure",
         "a low foreground box in front of a wall-floor crease",
         scenes::FigureBeforeWall,
         {{{0, 0.6, -1}, {0, 0.4, 6}}}},
        {"floor",
         "an infinite flat floor: nothing to occlude",
         scenes::FlatFloor,
         {{{0, 2, -4}, {0, 0, 2}}}},
    };
    return catalog;
}

const CatalogEntry* FindScene(const std::string& name) {
    for (const CatalogEntry& entry : SceneCatalog())
        if (entry.name == name) return &entry;
    return nullptr;
}

}  // namespace hbao::mini
