#pragma once

#include <string>

namespace ob {

//! Project version, e.g. "0.1.0".
std::string versionString();
//! `git describe --always --dirty` of the tree that was built, or "unknown".
std::string gitRevision();

}  // namespace ob
