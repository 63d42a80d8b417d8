// The mini-engine: the plugin and the public API are fine, the library's internals are not.
#pragma once
#include <hbao_plugin/HBAOPlugin.h>
#include "../../Source/Core/Upward.h"
#include "HBAOShared.h"
#include "Reference/Image.h"
