// RobotModel::fromUrdf: urdfdom for the kinematics, a strict reader for the collision
// spheres (UrdfCollisions.h), spheres covering the links that have none (Spherize.h,
// cached: SphereCache.h), and the SRDF's disabled pairs and virtual joint.
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "jitstar/Robot.h"
#include "jitstar/RobotGeometry.h"
#include "jitstar/Spherize.h"
#include "robot/GeneratedSrdf.h"
#include "robot/InputFile.h"
#include "robot/RobotBuilder.h"
#include "robot/SphereCache.h"
#include "robot/SrdfReader.h"
#include "robot/UrdfCollisions.h"

namespace jitstar {

namespace {

using Link = RobotModel::Link;

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

/** Appends ul and its subtree. seen: the links added so far; urdfdom accepts a joint from a
 *  link to itself, which would otherwise recurse without end. */
void addLink(const urdf::LinkConstSharedPtr& ul, int parent,
             const std::map<std::string, LinkCollisions>& collisions, std::vector<Link>& links,
             std::set<const urdf::Link*>& seen, std::vector<std::string>& continuous) {
  if (!seen.insert(ul.get()).second) {
    throw RobotError("link '" + ul->name + "' is its own ancestor (a joint loop)");
  }
  Link l;
  l.name = ul->name;
  l.parent = parent;
  if (const auto& j = ul->parent_joint) {
    l.jointName = j->name;
    l.origin = toIsometry(j->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    switch (j->type) {
      case urdf::Joint::FIXED:
        l.type = RobotModel::JointType::Fixed;
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        l.type = j->type == urdf::Joint::PRISMATIC ? RobotModel::JointType::Prismatic
                                                   : RobotModel::JointType::Revolute;
        if (!(axis.norm() > 1e-9)) throw RobotError("joint '" + j->name + "' has a zero axis");
        l.axis = axis.normalized();
        if (j->type == urdf::Joint::CONTINUOUS) {
          l.lower = -M_PI;
          l.upper = M_PI;
          if (j->limits) l.velocity = j->limits->velocity;
          continuous.push_back("'" + j->name + "'");
        } else if (j->limits) {
          l.lower = j->limits->lower;
          l.upper = j->limits->upper;
          l.velocity = j->limits->velocity;
        } else {
          throw RobotError("joint '" + j->name + "' has no <limit>");
        }
        break;
      default:
        throw RobotError("joint '" + j->name + "' is floating or planar (not supported)");
    }
    if (j->mimic && l.type != RobotModel::JointType::Fixed) {
      l.mimicJoint = j->mimic->joint_name;
      l.mimicMultiplier = j->mimic->multiplier;
      l.mimicOffset = j->mimic->offset;
      if (!(std::isfinite(l.mimicMultiplier) && std::isfinite(l.mimicOffset))) {
        throw RobotError("joint '" + j->name + "': <mimic> multiplier or offset not finite");
      }
    }
  }
  if (!l.origin.matrix().allFinite()) {
    throw RobotError("joint '" + l.jointName + "' has an origin that is not finite");
  }
  const auto c = collisions.find(ul->name);
  if (c != collisions.end()) l.spheres = c->second.spheres;
  const int self = static_cast<int>(links.size());
  links.push_back(std::move(l));
  for (const auto& child : ul->child_links) {
    addLink(child, self, collisions, links, seen, continuous);
  }
}

/** "'a', 'b' and 'c'", at most `shown` names and then how many more. */
std::string listNames(const std::vector<std::string>& names, std::size_t shown) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < shown; ++i) {
    out += (i ? ", " : "") + names[i];
  }
  if (names.size() > shown) out += " and " + std::to_string(names.size() - shown) + " more";
  return out;
}

constexpr std::size_t kNamesShown = 8;       ///< links or pairs listed in one message
constexpr std::size_t kLinkNamesShown = 16;  ///< unknown SRDF link names listed

/** Links whose collision geometry the sphere checker cannot see: spherised (their
 *  spheres set in `collisions`), or, allowed unspherized, warned about. A link with
 *  spheres and other geometry keeps its spheres, and a warning names the rest. */
void spherizeLinks(const std::string& urdfPath, std::map<std::string, LinkCollisions>& collisions,
                   const UrdfLoadOptions& options, std::vector<std::string>& warnings) {
  std::vector<std::string> unspherized;
  for (const auto& [link, c] : collisions) {
    if (c.unchecked.empty()) continue;
    if (c.spheres.empty()) {
      unspherized.push_back(link);
    } else {
      warnings.push_back("link '" + link + "': its " + c.unchecked.front() +
                         " collision geometry is not checked, only its " +
                         std::to_string(c.spheres.size()) + " spheres");
    }
  }
  if (unspherized.empty()) return;
  std::sort(unspherized.begin(), unspherized.end(),
            [&](const std::string& a, const std::string& b) {
              return collisions.at(a).order < collisions.at(b).order;  // the URDF's order
            });
  std::vector<std::string> quoted;
  for (const std::string& l : unspherized) {
    quoted.push_back("'" + l + "' (" + collisions.at(l).unchecked.front() + ")");
  }
  if (options.allowUnspherized) {
    warnings.push_back(std::to_string(unspherized.size()) + " link" +
                       (unspherized.size() == 1 ? " has" : "s have") +
                       " collision geometry but no <sphere>: " + listNames(quoted, kNamesShown) +
                       "; they are not checked for collisions (allowed unspherized)");
    return;
  }
  GeometryOptions geometryOptions;
  geometryOptions.packagePath = options.packagePath;
  geometryOptions.spheresOnlyWhereGiven = true;
  std::vector<LinkGeometry> geometry;
  try {
    geometry = loadCollisionGeometry(urdfPath, geometryOptions);
  } catch (const RobotError& e) {
    throw RobotError(std::string(e.what()) +
                     " (its links are spherized for the sphere checker; --allow-unspherized "
                     "plans without the collision geometry of links without <sphere>s)");
  }
  std::map<std::string, std::vector<LinkGeometry>> byLink;
  for (LinkGeometry& g : geometry) byLink[g.link].push_back(std::move(g));
  SpherizeOptions spherize;
  spherize.maxSpheresPerLink = options.maxSpheresPerLink;
  const std::string folder = options.sphereCache ? sphereCacheDirectory() : "";
  std::vector<std::string> cached, computed;
  std::size_t spheres = 0;
  for (const std::string& link : unspherized) {
    bool fromCache = false;
    const SpherizedLink s = cachedCovering(byLink.at(link), spherize, folder, fromCache, warnings);
    collisions.at(link).spheres = s.spheres;
    spheres += s.spheres.size();
    (fromCache ? cached : computed)
        .push_back("'" + link + "' (" + std::to_string(s.spheres.size()) + ")");
  }
  std::string message = "URDF '" + urdfPath + "': spherized " + std::to_string(unspherized.size()) +
                        " link" + (unspherized.size() == 1 ? "" : "s") +
                        " without <sphere>s into " + std::to_string(spheres) + " covering spheres";
  if (!computed.empty()) {
    message += "; computed" + std::string(folder.empty() ? "" : " and cached") + ": " +
               listNames(computed, kNamesShown);
  }
  if (!cached.empty()) message += "; from the cache: " + listNames(cached, kNamesShown);
  if (!folder.empty()) message += " (cache " + folder + ")";
  warnings.push_back(message);
}

/** The SRDF pairs between links of the URDF; the others are skipped with one warning. */
std::vector<std::pair<std::string, std::string>> knownPairs(const SrdfContents& srdf,
                                                            const std::set<std::string>& links,
                                                            const std::string& srdfPath,
                                                            std::vector<std::string>& warnings) {
  std::vector<std::pair<std::string, std::string>> known;
  std::vector<std::string> unknownPairs;
  std::set<std::string> unknownLinks;
  for (const auto& p : srdf.disabledPairs) {
    if (links.count(p.first) && links.count(p.second)) {
      known.push_back(p);
      continue;
    }
    unknownPairs.push_back("'" + p.first + "'-'" + p.second + "'");
    for (const std::string& l : {p.first, p.second}) {
      if (!links.count(l)) unknownLinks.insert(l);
    }
  }
  if (!unknownPairs.empty()) {
    // Like MoveIt, such pairs are skipped (a robot variant, another robot's SRDF or a typo).
    warnings.push_back("SRDF '" + srdfPath + "': " + std::to_string(unknownPairs.size()) +
                       " <disable_collisions> pair" + (unknownPairs.size() == 1 ? "" : "s") +
                       " skipped, naming links the URDF does not have (" +
                       listNames({unknownLinks.begin(), unknownLinks.end()}, kLinkNamesShown) +
                       "): " + listNames(unknownPairs, kNamesShown));
  }
  return known;
}

/** The arms of SRDF group `name` (its chains, joints and links, and its member groups). */
std::vector<ArmSpec> groupArms(const SrdfContents& srdf, const std::string& name,
                               const std::vector<Link>& links, std::size_t depth) {
  const auto g = std::find_if(srdf.groups.begin(), srdf.groups.end(),
                              [&](const SrdfContents::Group& x) { return x.name == name; });
  if (g == srdf.groups.end()) throw RobotError("no group '" + name + "' in the SRDF");
  if (depth > srdf.groups.size()) throw RobotError("group '" + name + "' contains itself");
  std::vector<ArmSpec> arms;
  const auto add = [&](const ArmSpec& a) {
    const bool known = std::any_of(arms.begin(), arms.end(), [&](const ArmSpec& b) {
      return a.baseLink == b.baseLink && a.tipLink == b.tipLink;
    });
    if (!known) arms.push_back(a);
  };
  for (const auto& [base, tip] : g->chains) add({base, tip});
  if (!g->joints.empty() || !g->links.empty()) {
    for (const ArmSpec& a : RobotBuilder::groupArms(links, g->joints, g->links)) add(a);
  }
  for (const std::string& sub : g->subgroups) {
    for (const ArmSpec& a : groupArms(srdf, sub, links, depth + 1)) add(a);
  }
  return arms;
}

/** True when every pair of links with collision spheres is excluded from self checks. */
bool noSelfChecks(const RobotModel& m) {
  const auto& links = m.links();
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].spheres.empty()) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (links[j].spheres.empty()) continue;
      ++pairs;
      if (!m.collisionDisabled(i, j)) return false;
    }
  }
  return pairs > 0;
}

}  // namespace

RobotModel RobotModel::fromUrdf(const std::string& urdfPath, const std::string& srdfPath,
                                std::vector<ArmSpec> arms, const UrdfLoadOptions& options) {
  std::string text;
  try {
    text = readInputFile(urdfPath, "URDF");
  } catch (const InputFileError& e) {
    throw RobotError(e.what());
  }
  std::map<std::string, LinkCollisions> collisions;
  std::vector<std::string> warnings;
  try {
    collisions = readUrdfCollisions(text);
  } catch (const RobotError& e) {
    throw RobotError("URDF '" + urdfPath + "': " + e.what());
  }
  spherizeLinks(urdfPath, collisions, options, warnings);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model || !model->getRoot()) throw RobotError("URDF '" + urdfPath + "' does not parse");
  std::vector<Link> links;
  std::set<const urdf::Link*> seen;
  std::vector<std::string> continuous;
  try {
    addLink(model->getRoot(), -1, collisions, links, seen, continuous);
  } catch (const RobotError& e) {
    throw RobotError("URDF '" + urdfPath + "': " + e.what());
  }
  std::set<std::string> names;
  for (const Link& l : links) names.insert(l.name);
  std::string name = model->getName();
  if (name.empty()) {
    const auto slash = urdfPath.find_last_of('/');
    name = urdfPath.substr(slash == std::string::npos ? 0 : slash + 1);
    name = name.substr(0, name.find('.'));
  }
  SrdfContents srdf;
  std::string srdfName = srdfPath;  // names the SRDF in messages
  if (!srdfPath.empty()) {
    srdf = readSrdf(srdfPath);
  } else if (options.autoSelfCollisionPairs) {
    RobotModel bare;
    try {
      bare = RobotBuilder::build(name, links, arms, {});
    } catch (const RobotError& e) {
      throw RobotError("URDF '" + urdfPath + "': " + e.what());
    }
    std::string note;
    const std::string generated = generatedSrdf(bare, text, note, warnings);
    srdfName = "generated for '" + urdfPath + "'";
    srdf = parseSrdf(generated, srdfName);
    warnings.push_back(note);
  }
  const auto disabled = knownPairs(srdf, names, srdfName, warnings);
  if (!continuous.empty()) {
    warnings.push_back("URDF '" + urdfPath + "': continuous joint" +
                       (continuous.size() == 1 ? " " : "s ") + listNames(continuous, kNamesShown) +
                       (continuous.size() == 1 ? " is" : " are") +
                       " bounded to [-pi, pi] without wrap-around: a motion across +-pi goes the "
                       "long way round");
  }
  RobotModel m;
  try {
    m = RobotBuilder::build(name, links, arms, disabled);
  } catch (const RobotError& e) {
    throw RobotError("URDF '" + urdfPath + "': " + e.what());
  }
  // Warned about when the SRDF's pairs (not the joints alone) leave nothing to check.
  if (!disabled.empty() && noSelfChecks(m) &&
      !noSelfChecks(RobotBuilder::build(name, links, arms, {}))) {
    warnings.push_back("SRDF '" + srdfName +
                       "': its <disable_collisions> pairs exclude every pair of links with "
                       "collision spheres: no self-collisions are checked");
  }
  for (const auto& g : srdf.groups) {
    Group group;
    try {
      group.arms = groupArms(srdf, g.name, links, 0);
      if (group.arms.empty()) group.error = "it has no movable joints";
    } catch (const RobotError& e) {
      group.error = e.what();
    }
    m.groups_.emplace_back(g.name, std::move(group));
  }
  for (const auto& v : srdf.virtualJoints) {
    // The root link sits at the world origin, so the virtual joint's parent frame is the
    // world frame too (its transform, for a floating joint a state, is taken as identity).
    if (m.isWorldFrame(v.childLink)) {
      if (!m.isWorldFrame(v.parentFrame)) m.worldFrames_.push_back(v.parentFrame);
    } else {
      warnings.push_back("SRDF '" + srdfName + "': virtual joint '" + v.name + "' attaches link '" +
                         v.childLink + "', which is not the URDF's root link; frame '" +
                         v.parentFrame + "' is not taken as the world frame");
    }
  }
  m.warnings_ = std::move(warnings);
  return m;
}

}  // namespace jitstar
