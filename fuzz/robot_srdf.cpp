// Fuzzes the SRDF part of RobotModel::fromUrdf (TinyXML, disabled collision pairs) with a
// fixed small URDF: any SRDF either throws RobotError or gives a consistent model.
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "RobotChecks.h"
#include "jitstar/Robot.h"

namespace {

const char* const kUrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="lower"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="wrist" type="fixed"><parent link="lower"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
</robot>
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string urdf = [] {
    const std::string text = kUrdf;
    return jitstar::fuzz::writeInput(reinterpret_cast<const std::uint8_t*>(text.data()),
                                     text.size(), ".fixed.urdf");
  }();
  const std::string srdf = jitstar::fuzz::writeInput(data, size, ".srdf");
  try {
    const jitstar::RobotModel model = jitstar::RobotModel::fromUrdf(urdf, srdf);
    jitstar::fuzz::require(model.dof() == 2);
    for (const auto& [a, b] : model.disabledCollisionPairs()) {
      jitstar::fuzz::require(a < b && b < model.links().size());
      jitstar::fuzz::require(model.collisionDisabled(a, b) && model.collisionDisabled(b, a));
    }
    jitstar::fuzz::checkRobot(model);
  } catch (const jitstar::RobotError&) {
  }
  return 0;
}
