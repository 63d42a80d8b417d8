// Loading console-variable values from an ini file (Config/DefaultHBAO.ini and the quality presets
// in Config/HBAOQualityPresets.ini).
#pragma once

#include <hbao_plugin/ViewSettings.h>

#include <string>

namespace hbao::plugin {

struct LoadResult {
    bool ok = true;
    std::string message;  // "FILE:LINE: what was wrong" for the first bad line
};

// Applies every `r.HBAO.* = value` of `section`. Keys of other prefixes belong to other systems and
// are skipped; an unknown r.HBAO. key or a refused value fails with its file and line, and the
// lines before it stay applied.
LoadResult LoadConfigFile(const std::string& path, const std::string& section,
                          ViewSettings& settings);

}  // namespace hbao::plugin
