// The collision spheres of a URDF, read strictly from its <collision> elements.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

/** A <collision> element that is not a sphere, its numbers read strictly. */
struct CollisionShape {
  std::string kind;                                         ///< mesh, box, cylinder or capsule
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< in the link frame
  /** box: size (3); cylinder, capsule: radius, length; mesh: none. Empty when the shape
   *  lacks the attribute. */
  std::vector<double> dims;
  std::string filename;                            ///< mesh
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};  ///< mesh (1 1 1 when not given)
};

/** The collision geometry of one link. */
struct LinkCollisions {
  std::size_t order{0};                ///< the link's place in the document
  std::vector<LinkSphere> spheres;     ///< centre in the link frame
  std::vector<std::string> unchecked;  ///< other geometry kinds: mesh, box, cylinder, capsule
  std::vector<CollisionShape> shapes;  ///< the other geometry (unchecked's elements)
};

/** Reads every link's <collision> elements. urdfdom drops an element it cannot parse (a
 *  radius "0,06", "nan" or "1e6x", a missing radius, a NaN origin) with a console warning
 *  and loads the link without it; here each number must parse completely and be finite,
 *  so such a link is a RobotError naming it. Keyed by link name. */
std::map<std::string, LinkCollisions> readUrdfCollisions(const std::string& urdfText);

}  // namespace jitstar
