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
  return parseSrdf(text, path);
}

SrdfContents parseSrdf(const std::string& text, const std::string& path) {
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
    const char* reason = e->Attribute("reason");
    out.disabledReasons.emplace_back(reason ? reason : "");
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
  for (const TiXmlElement* e = robot->FirstChildElement("group"); e;
       e = e->NextSiblingElement("group")) {
    const char* name = e->Attribute("name");
    if (!name || !*name) throw RobotError("SRDF '" + path + "': <group> without a name");
    SrdfContents::Group g;
    g.name = name;
    const std::string where = "SRDF '" + path + "': group '" + g.name + "'";
    for (const TiXmlElement* m = e->FirstChildElement(); m; m = m->NextSiblingElement()) {
      const std::string kind = m->Value();
      if (kind == "chain") {
        const char* base = m->Attribute("base_link");
        const char* tip = m->Attribute("tip_link");
        if (!base || !tip) throw RobotError(where + ": <chain> without base_link/tip_link");
        g.chains.emplace_back(base, tip);
        continue;
      }
      if (kind != "joint" && kind != "link" && kind != "group") continue;  // not a member
      const char* member = m->Attribute("name");
      if (!member) throw RobotError(where + ": <" + kind + "> without a name");
      if (kind == "joint") {
        g.joints.emplace_back(member);
      } else if (kind == "link") {
        g.links.emplace_back(member);
      } else {
        g.subgroups.emplace_back(member);
      }
    }
    out.groups.push_back(std::move(g));
  }
  return out;
}

}  // namespace jitstar
