// What a build is: the project's version, the commit it was built from and the OMPL it
// was built against (for `jitstar --version`, benchmark.json and the OMPL logs).
#pragma once

#include <string>

namespace jitstar {

/** The project version (CMake's project VERSION), e.g. "0.1.0". */
std::string projectVersion();
/** The git commit of the source tree at build time (12 hex digits, "-dirty" when the tree
 *  had uncommitted changes), or "unknown" outside a git tree. */
std::string gitCommit();
/** The OMPL version, "MAJOR.MINOR.PATCH" from ompl/config.h's version macros (Debian's
 *  OMPL_VERSION string is empty). */
std::string omplVersion();

}  // namespace jitstar
