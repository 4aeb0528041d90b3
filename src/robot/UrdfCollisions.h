// The collision spheres of a URDF, read strictly from its <collision> elements.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

/** The collision geometry of one link. */
struct LinkCollisions {
  std::vector<LinkSphere> spheres;     ///< centre in the link frame
  std::vector<std::string> unchecked;  ///< other geometry kinds: mesh, box, cylinder, capsule
};

/** Reads every link's <collision> elements. urdfdom drops an element it cannot parse (a
 *  radius "0,06", "nan" or "1e6x", a missing radius, a NaN origin) with a console warning
 *  and loads the link without it; here each number must parse completely and be finite,
 *  so such a link is a RobotError naming it. Keyed by link name. */
std::map<std::string, LinkCollisions> readUrdfCollisions(const std::string& urdfText);

}  // namespace jitstar
