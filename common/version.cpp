#include "common/version.hpp"

#include "common/version_info.hpp"  // generated at build time (cmake/GenerateVersion.cmake)

namespace ob {

std::string versionString() { return OB_VERSION_STRING; }
std::string gitRevision() { return OB_GIT_REVISION; }

}  // namespace ob
