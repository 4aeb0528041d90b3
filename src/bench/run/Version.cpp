#include "jitstar/Version.h"

#include <ompl/config.h>

#include "jitstar/GitCommit.h"

#ifndef JITSTAR_VERSION
#define JITSTAR_VERSION "unknown"
#endif

namespace jitstar {

std::string projectVersion() { return JITSTAR_VERSION; }

std::string gitCommit() { return JITSTAR_GIT_COMMIT; }

std::string omplVersion() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

}  // namespace jitstar
