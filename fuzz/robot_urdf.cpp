// Fuzzes RobotModel::fromUrdf (urdfdom): any file either throws RobotError or loads a
// model whose kinematics evaluate (RobotChecks.h).
#include <cstddef>
#include <cstdint>

#include "FuzzInput.h"
#include "RobotChecks.h"
#include "jitstar/Robot.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = jitstar::fuzz::writeInput(data, size, ".urdf");
  try {
    jitstar::fuzz::checkRobot(jitstar::RobotModel::fromUrdf(path));
  } catch (const jitstar::RobotError&) {
    // rejected with a message: the intended outcome for bad input
  }
  return 0;
}
