// spherizedUrdf: a URDF with its links' non-sphere collision elements replaced by spheres.
#include <tinyxml.h>

#include <cstdio>
#include <map>

#include "jitstar/Spherize.h"

namespace jitstar {

namespace {

std::string number(double v) {
  char out[32];
  std::snprintf(out, sizeof out, "%.17g", v);
  return out;
}

bool isSphere(const TiXmlElement& collision) {
  const TiXmlElement* geometry = collision.FirstChildElement("geometry");
  const TiXmlElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
  return shape && std::string(shape->Value()) == "sphere";
}

}  // namespace

std::string spherizedUrdf(const std::string& urdfText, const std::vector<SpherizedLink>& links) {
  TiXmlDocument doc;
  doc.Parse(urdfText.c_str());
  if (doc.Error()) throw RobotError(std::string("not valid XML: ") + doc.ErrorDesc());
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw RobotError("no <robot> element");
  std::map<std::string, const SpherizedLink*> byName;
  for (const SpherizedLink& l : links) byName[l.link] = &l;
  for (TiXmlElement* link = robot->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (!name || !byName.count(name)) continue;
    std::vector<TiXmlElement*> replaced;
    bool hasSphere = false;
    for (TiXmlElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      if (isSphere(*c)) {
        hasSphere = true;
      } else {
        replaced.push_back(c);
      }
    }
    if (hasSphere || replaced.empty()) continue;  // its spheres are its model
    const SpherizedLink& s = *byName.at(name);
    for (std::size_t i = s.keptSpheres; i < s.spheres.size(); ++i) {
      const LinkSphere& b = s.spheres[i];
      TiXmlElement collision("collision");
      TiXmlElement origin("origin");
      origin.SetAttribute(
          "xyz", number(b.center.x()) + " " + number(b.center.y()) + " " + number(b.center.z()));
      origin.SetAttribute("rpy", "0 0 0");
      TiXmlElement geometry("geometry");
      TiXmlElement sphere("sphere");
      sphere.SetAttribute("radius", number(b.radius));
      geometry.InsertEndChild(sphere);
      collision.InsertEndChild(origin);
      collision.InsertEndChild(geometry);
      link->InsertBeforeChild(replaced.front(), collision);
    }
    for (TiXmlElement* c : replaced) link->RemoveChild(c);
  }
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return printer.Str();
}

}  // namespace jitstar
