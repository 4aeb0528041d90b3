// The SRDF fromUrdf generates for a URDF given without one (UrdfLoadOptions::
// autoSelfCollisionPairs): the self-collision pairs of SelfCollisionPairs.h, kept in the
// user's cache folder so that a URDF is searched once.
#pragma once

#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

/** The user's cache folder for jitstar: $JITSTAR_CACHE_DIR, else $XDG_CACHE_HOME/jitstar,
 *  else $HOME/.cache/jitstar (empty when none of them is set). */
std::string userCacheDirectory();

/** The generated SRDF's text for the robot (loaded from urdfText, with its collision
 *  spheres and arms, no pairs disabled beyond the builder's), read from the cache when it
 *  holds one for the same URDF text, sphere model and search options, else generated and
 *  written there. The cache file's name is a hash of all of them, so it is never stale. A
 *  cache that cannot be read or written adds a warning; `note` is set to a one-line
 *  account of what was used (counts per reason, where it is cached). */
std::string generatedSrdf(const RobotModel& robot, const std::string& urdfText, std::string& note,
                          std::vector<std::string>& warnings);

}  // namespace jitstar
