// Builds a RobotModel from links in parent-before-child order (used by the loaders).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

class RobotBuilder {
 public:
  /** Assigns state coordinates (arm by arm; mimic joints never are one), detects arms
   *  when none are given, and builds the self-collision exclusions (adjacent links,
   *  rigidly joined links and the named pairs). Throws RobotError for unknown links,
   *  broken chains, joint limits that are not finite, beyond kMaxJointLimit or reversed,
   *  and mimic joints whose master is unknown, a mimic or planned. */
  static RobotModel build(std::string name, std::vector<RobotModel::Link> links,
                          const std::vector<ArmSpec>& arms,
                          const std::vector<std::pair<std::string, std::string>>& disabled);
  /** The arms of an SRDF group given by joints and links (see RobotModel::selectGroup).
   *  Throws RobotError for a joint or link the robot does not have. */
  static std::vector<ArmSpec> groupArms(const std::vector<RobotModel::Link>& links,
                                        const std::vector<std::string>& joints,
                                        const std::vector<std::string>& linkNames);
  /** Arms found automatically (see RobotModel::fromUrdf). */
  static std::vector<ArmSpec> detectArms(const std::vector<RobotModel::Link>& links);
};

}  // namespace jitstar
