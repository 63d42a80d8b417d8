// The check every CreateContext makes of the header version the application was built with.
#pragma once

#include <hbao/Status.h>
#include <hbao/Version.h>

namespace hbao::core {

// Headers of another major or minor version may lay structures out differently: refuse them.
// A different patch version only fixes behaviour and is accepted.
Result CheckHeaderVersion(const Version& headerVersion);

}  // namespace hbao::core
