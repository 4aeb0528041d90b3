// The parts of a MoveIt SRDF the robot model uses.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace jitstar {

struct SrdfContents {
  /** <disable_collisions link1 link2>, as written (links not checked against a URDF). */
  std::vector<std::pair<std::string, std::string>> disabledPairs;
  std::vector<std::string> disabledReasons;  ///< each pair's reason attribute ("" if none)
  /** <virtual_joint>: how the robot's root link is attached to a frame outside it. */
  struct VirtualJoint {
    std::string name, parentFrame, childLink;
  };
  std::vector<VirtualJoint> virtualJoints;
  /** <group>: its <chain>s (base, tip), <joint>s, <link>s and member <group>s, by name. */
  struct Group {
    std::string name;
    std::vector<std::pair<std::string, std::string>> chains;
    std::vector<std::string> joints, links, subgroups;
  };
  std::vector<Group> groups;
};

/** Reads an SRDF file (readInputFile limits); throws RobotError naming the file. */
SrdfContents readSrdf(const std::string& path);
/** The same for SRDF text; `path` names it in messages. */
SrdfContents parseSrdf(const std::string& text, const std::string& path);

}  // namespace jitstar
