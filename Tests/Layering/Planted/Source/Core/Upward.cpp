// A tree of the repository's shape with one upward include per rule, for the layering check's own
// test. Never compiled.
#include "Core/Upward.h"
#include <hbao_plugin/HBAOPlugin.h>
#include "../../Tests/MiniEngine/Engine.h"
#include "Engine.h"
