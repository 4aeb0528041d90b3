// The pose goal of a moveit_msgs/Constraints (position and orientation constraints).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "jitstar/PoseGoal.h"

namespace jitstar::scene {

/** One PoseTarget per link named by the constraints: each link needs one position
 *  constraint (a constraint_region of one SPHERE primitive, whose radius is the
 *  tolerance, and its primitive_poses[0].position; target_point_offset zero) and one
 *  orientation constraint (orientation quaternion, absolute_x/y/z_axis_tolerance,
 *  parameterization 0 or 1). header.frame_id goes to PoseTarget::frame. Empty when the
 *  constraints have neither. Throws SceneError naming the field. */
std::vector<PoseTarget> parsePoseConstraints(const YAML::Node& constraints,
                                             const std::string& where);

}  // namespace jitstar::scene
