// Builds a RobotModel from links in parent-before-child order (used by the loaders).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

class RobotBuilder {
 public:
  /** Assigns state coordinates (arm by arm), detects arms when none are given, and
   *  builds the self-collision exclusions (adjacent links, rigidly joined links and the
   *  named pairs). Throws RobotError for unknown links or broken chains. */
  static RobotModel build(std::string name, std::vector<RobotModel::Link> links,
                          const std::vector<ArmSpec>& arms,
                          const std::vector<std::pair<std::string, std::string>>& disabled);
  /** Arms found automatically (see RobotModel::fromUrdf). */
  static std::vector<ArmSpec> detectArms(const std::vector<RobotModel::Link>& links);
};

}  // namespace jitstar
