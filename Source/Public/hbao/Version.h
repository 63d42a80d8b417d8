// The library version and the check a context makes of the header it was compiled against.
#pragma once

#include <cstdint>

namespace hbao {

struct Version {
    uint32_t major = 0;
    uint32_t minor = 0;
    uint32_t patch = 0;
};

// The version of the headers an application was compiled with. Contexts are created with it, so a
// library built from other headers refuses with Status::VersionMismatch instead of misreading
// structures whose layout changed.
inline constexpr Version kHeaderVersion{0, 1, 0};

// The version the library itself was built as.
Version GetLibraryVersion();

}  // namespace hbao
