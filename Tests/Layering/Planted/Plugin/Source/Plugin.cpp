// The plugin: its own files and the installed headers are fine, the library's internals are not.
#include <hbao/HBAO.h>
#include "Plugin.h"
#include "Core/ResultBuilder.h"
#include <RHI/Vulkan/VulkanContext.h>
#include "NotInThePlugin.h"
