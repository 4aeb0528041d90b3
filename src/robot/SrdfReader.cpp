#include "robot/SrdfReader.h"

#include <tinyxml.h>

#include "jitstar/Robot.h"
#include "robot/InputFile.h"

namespace jitstar {

SrdfContents readSrdf(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path, "SRDF");
  } catch (const InputFileError& e) {
    throw RobotError(e.what());
  }
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) throw RobotError("cannot read SRDF '" + path + "': " + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw RobotError("SRDF '" + path + "' has no <robot> element");
  SrdfContents out;
  for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (!a || !b) {
      throw RobotError("SRDF '" + path + "': <disable_collisions> without link1/link2");
    }
    out.disabledPairs.emplace_back(a, b);
  }
  for (const TiXmlElement* e = robot->FirstChildElement("virtual_joint"); e;
       e = e->NextSiblingElement("virtual_joint")) {
    const char* name = e->Attribute("name");
    const char* parent = e->Attribute("parent_frame");
    const char* child = e->Attribute("child_link");
    if (!parent || !child || !*parent || !*child) {
      throw RobotError("SRDF '" + path + "': <virtual_joint> without parent_frame/child_link");
    }
    out.virtualJoints.push_back({name ? name : "", parent, child});
  }
  return out;
}

}  // namespace jitstar
