// What the plugin renders a view with: the HBAO+ parameters plus the plugin's own switches. The
// console variables (ConsoleVariables.h) read and write exactly this.
#pragma once

#include <hbao/HBAO.h>

namespace hbao::plugin {

struct ViewSettings {
    bool enable = true;  // r.HBAO.Enable: off skips the whole post-process stage
    RenderMask debugView = RenderMask::AmbientOcclusion;  // r.HBAO.DebugView
    Parameters parameters;
};

}  // namespace hbao::plugin
