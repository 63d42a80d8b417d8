#include "Core/VersionCheck.h"

#include "Core/ResultBuilder.h"
#include "HBAOVersion.h"

namespace hbao {

Version GetLibraryVersion() {
    return Version{HBAO_VERSION_MAJOR, HBAO_VERSION_MINOR, HBAO_VERSION_PATCH};
}

namespace core {

Result CheckHeaderVersion(const Version& headerVersion) {
    const Version library = GetLibraryVersion();
    if (headerVersion.major != library.major || headerVersion.minor != library.minor) {
        return Fail(Status::VersionMismatch, "headerVersion %u.%u.%u, library %u.%u.%u",
                    headerVersion.major, headerVersion.minor, headerVersion.patch, library.major,
                    library.minor, library.patch);
    }
    return Success();
}

}  // namespace core
}  // namespace hbao
