// Loading console-variable values from ini files: Config/DefaultHBAO.ini ([SystemSettings]), a
// user's file on top, and the quality presets of Config/HBAOQualityPresets.ini.
#pragma once

#include <hbao_plugin/ConsoleRegistry.h>

#include <string>
#include <string_view>
#include <vector>

namespace hbao::plugin {

struct LoadReport {
    bool opened = false;
    int applied = 0;                    // values set
    std::vector<std::string> problems;  // "FILE:LINE: what was wrong", one per bad line
    bool Ok() const { return opened && problems.empty(); }
};

// Applies every `r.HBAO.* = value` of `section` with the given source. Names and sections are
// case-insensitive, as at the console (`R.hbao.radius` is r.HBAO.Radius, `[systemsettings]` is
// [SystemSettings]); keys of other prefixes belong to other systems and are skipped. Lines are
// read whole, of any length; a leading UTF-8 byte-order mark is skipped. A bad line (unknown
// r.HBAO. variable, refused value, an r.HBAO. key outside `section`, missing '=', unterminated
// section, binary garbage) is reported with its file and line and skipped; the rest of the file
// still applies. Only a regular file is opened: a folder, a FIFO or a device is reported as not
// one.
LoadReport LoadConfigFile(ConsoleRegistry& registry, const std::string& path,
                          const std::string& section, SetBy source = SetBy::ConfigFile);

// Every section of the presets file becomes a preset of r.HBAO.Quality; the file is read as
// LoadConfigFile reads one.
LoadReport LoadQualityPresets(ConsoleRegistry& registry, const std::string& path);

// The same on text already read (the engine may keep its ini files elsewhere); sourceName stands
// for the path in the problems ("NAME:LINE: ...").
LoadReport LoadConfigText(ConsoleRegistry& registry, std::string_view text,
                          const std::string& sourceName, const std::string& section,
                          SetBy source = SetBy::ConfigFile);
LoadReport LoadQualityPresetsText(ConsoleRegistry& registry, std::string_view text,
                                  const std::string& sourceName);

}  // namespace hbao::plugin
