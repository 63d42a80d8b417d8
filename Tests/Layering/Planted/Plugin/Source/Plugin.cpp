// The plugin: its own files and the installed headers are fine, the library's internals are not.
#include "Plugin.h"
#include <RHI/Vulkan/VulkanContext.h>
#include <hbao/HBAO.h>
#include "Core/ResultBuilder.h"
#include "NotInThePlugin.h"
