#include "robot/RobotBuilder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace jitstar {

namespace {

using Link = RobotModel::Link;

std::vector<std::vector<std::size_t>> childrenOf(const std::vector<Link>& links) {
  std::vector<std::vector<std::size_t>> children(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].parent >= 0) children[static_cast<std::size_t>(links[i].parent)].push_back(i);
  }
  return children;
}

/** A joint the planner may move: not fixed, and no mimic of another joint. */
bool movable(const Link& l) {
  return l.type != RobotModel::JointType::Fixed && l.mimicJoint.empty();
}

/** The limits of a movable joint: finite, within kMaxJointLimit, lower <= upper. */
void checkLimits(const Link& l) {
  if (l.type == RobotModel::JointType::Fixed) return;
  const bool finite = std::isfinite(l.lower) && std::isfinite(l.upper);
  if (finite && std::abs(l.lower) <= kMaxJointLimit && std::abs(l.upper) <= kMaxJointLimit &&
      l.lower <= l.upper) {
    return;
  }
  std::ostringstream os;
  os.precision(17);
  os << "joint '" << l.jointName << "' has limits [" << l.lower << ", " << l.upper << "]: ";
  if (!finite || std::abs(l.lower) > kMaxJointLimit || std::abs(l.upper) > kMaxJointLimit) {
    os << "limits must be finite and at most " << kMaxJointLimit << " in magnitude";
  } else {
    os << "the lower limit is above the upper limit";
  }
  throw RobotError(os.str());
}

/** The tip of a chain ending at link `last`: followed along single fixed children. */
std::size_t extendTip(const std::vector<Link>& links,
                      const std::vector<std::vector<std::size_t>>& children, std::size_t tip) {
  while (children[tip].size() == 1 &&
         links[children[tip][0]].type == RobotModel::JointType::Fixed) {
    tip = children[tip][0];
  }
  return tip;
}

}  // namespace

std::vector<ArmSpec> RobotBuilder::groupArms(const std::vector<Link>& links,
                                             const std::vector<std::string>& joints,
                                             const std::vector<std::string>& linkNames) {
  const auto children = childrenOf(links);
  std::set<std::size_t> inGroup;  // links whose (movable) joint is in the group
  std::set<std::size_t> listed;   // links named by the group
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& l = links[i];
    const bool joint = std::find(joints.begin(), joints.end(), l.jointName) != joints.end() &&
                       !l.jointName.empty();
    const bool link = std::find(linkNames.begin(), linkNames.end(), l.name) != linkNames.end();
    if (link) listed.insert(i);
    if ((joint || link) && movable(l)) inGroup.insert(i);
  }
  for (const std::string& j : joints) {
    if (std::none_of(links.begin(), links.end(), [&](const Link& l) { return l.jointName == j; })) {
      throw RobotError("joint '" + j + "' is not a joint of the robot");
    }
  }
  for (const std::string& n : linkNames) {
    if (std::none_of(links.begin(), links.end(), [&](const Link& l) { return l.name == n; })) {
      throw RobotError("link '" + n + "' is not a link of the robot");
    }
  }
  /** The nearest ancestor link (or itself excluded) whose joint is movable, -1 if none. */
  const auto movableAbove = [&](std::size_t i) {
    for (int k = links[i].parent; k >= 0; k = links[static_cast<std::size_t>(k)].parent) {
      if (movable(links[static_cast<std::size_t>(k)])) return k;
    }
    return -1;
  };
  std::vector<ArmSpec> arms;
  for (const std::size_t bottom : inGroup) {
    const bool hasBelow = std::any_of(inGroup.begin(), inGroup.end(), [&](std::size_t o) {
      return movableAbove(o) == static_cast<int>(bottom);
    });
    if (hasBelow) continue;
    std::size_t top = bottom;
    for (int up = movableAbove(top); up >= 0 && inGroup.count(static_cast<std::size_t>(up));
         up = movableAbove(top)) {
      top = static_cast<std::size_t>(up);
    }
    const int base = links[top].parent;
    if (base < 0) continue;  // a root link has no joint
    // The tip: the deepest listed link below `bottom` across fixed joints only.
    std::size_t tip = bottom;
    for (const std::size_t l : listed) {
      if (l <= tip) continue;
      bool below = false;
      for (int k = static_cast<int>(l); k >= 0; k = links[static_cast<std::size_t>(k)].parent) {
        if (static_cast<std::size_t>(k) == tip) {
          below = true;
          break;
        }
        if (links[static_cast<std::size_t>(k)].type != RobotModel::JointType::Fixed) break;
      }
      if (below) tip = l;
    }
    if (tip == bottom) tip = extendTip(links, children, tip);
    arms.push_back({links[static_cast<std::size_t>(base)].name, links[tip].name});
  }
  return arms;
}

std::vector<ArmSpec> RobotBuilder::detectArms(const std::vector<Link>& links) {
  const auto children = childrenOf(links);
  // One candidate per leaf: the movable joints from its root, and where the chain ends.
  std::map<std::vector<std::size_t>, ArmSpec> chains;
  for (std::size_t leaf = 0; leaf < links.size(); ++leaf) {
    if (!children[leaf].empty()) continue;
    std::vector<std::size_t> joints;
    for (int i = static_cast<int>(leaf); i >= 0; i = links[static_cast<std::size_t>(i)].parent) {
      if (movable(links[static_cast<std::size_t>(i)])) {
        joints.push_back(static_cast<std::size_t>(i));
      }
    }
    if (joints.empty()) continue;
    std::reverse(joints.begin(), joints.end());
    const std::size_t tip = extendTip(links, children, joints.back());
    const int baseParent = links[joints.front()].parent;
    const std::size_t base = baseParent >= 0 ? static_cast<std::size_t>(baseParent) : 0;
    chains.emplace(joints, ArmSpec{links[base].name, links[tip].name});
  }
  // Drop chains whose joints are a prefix of another chain's (a shorter branch).
  std::vector<std::pair<std::string, ArmSpec>> arms;
  for (const auto& [joints, spec] : chains) {
    bool prefix = false;
    for (const auto& [other, unused] : chains) {
      (void)unused;
      if (other.size() > joints.size() && std::equal(joints.begin(), joints.end(), other.begin())) {
        prefix = true;
      }
    }
    if (!prefix) arms.emplace_back(links[joints.front()].jointName, spec);
  }
  std::sort(arms.begin(), arms.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ArmSpec> out;
  for (auto& a : arms) out.push_back(a.second);
  return out;
}

RobotModel RobotBuilder::build(std::string name, std::vector<Link> links,
                               const std::vector<ArmSpec>& armSpecs,
                               const std::vector<std::pair<std::string, std::string>>& disabled) {
  if (links.empty()) throw RobotError("robot '" + name + "' has no links");
  std::map<std::string, std::size_t> byName;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].parent >= static_cast<int>(i)) {
      throw RobotError("link '" + links[i].name + "' is listed before its parent");
    }
    if (!byName.emplace(links[i].name, i).second) {
      throw RobotError("duplicate link name '" + links[i].name + "'");
    }
    links[i].coordinate = -1;
    checkLimits(links[i]);
  }
  const auto find = [&](const std::string& link, const char* what) {
    const auto it = byName.find(link);
    if (it == byName.end()) {
      throw RobotError(std::string(what) + " link '" + link + "' is not a link of robot '" + name +
                       "'");
    }
    return it->second;
  };

  RobotModel m;
  m.name_ = std::move(name);
  const std::vector<ArmSpec> specs = armSpecs.empty() ? detectArms(links) : armSpecs;
  if (specs.empty()) throw RobotError("robot '" + m.name_ + "' has no movable joints");
  std::vector<double> lower, upper;
  for (const ArmSpec& spec : specs) {
    RobotModel::ArmChain chain;
    chain.spec = spec;
    chain.base = find(spec.baseLink, "arm base");
    chain.tip = find(spec.tipLink, "arm tip");
    int i = static_cast<int>(chain.tip);
    for (; i >= 0 && static_cast<std::size_t>(i) != chain.base;
         i = links[static_cast<std::size_t>(i)].parent) {
      if (movable(links[static_cast<std::size_t>(i)])) {
        chain.jointLinks.push_back(static_cast<std::size_t>(i));
      }
    }
    if (i < 0) {
      throw RobotError("arm tip '" + spec.tipLink + "' is not below its base '" + spec.baseLink +
                       "'");
    }
    if (chain.jointLinks.empty()) {
      throw RobotError("arm '" + spec.baseLink + "' -> '" + spec.tipLink +
                       "' has no movable joints");
    }
    std::reverse(chain.jointLinks.begin(), chain.jointLinks.end());
    for (int k = static_cast<int>(chain.tip); k >= 0;
         k = links[static_cast<std::size_t>(k)].parent) {
      chain.path.push_back(static_cast<std::size_t>(k));
    }
    std::reverse(chain.path.begin(), chain.path.end());
    for (const std::size_t j : chain.jointLinks) {
      Link& l = links[j];
      if (l.coordinate >= 0) continue;  // shared by an earlier arm
      l.coordinate = static_cast<int>(m.jointNames_.size());
      m.jointNames_.push_back(l.jointName);
      lower.push_back(l.lower);
      upper.push_back(l.upper);
    }
    m.arms_.push_back(std::move(chain));
  }
  // Mimic joints follow a master that is held (not planned): a planned master would move
  // them within a motion, which the checkers do not model.
  for (const Link& l : links) {
    if (l.mimicJoint.empty() || l.type == RobotModel::JointType::Fixed) continue;
    const auto master = std::find_if(links.begin(), links.end(),
                                     [&](const Link& o) { return o.jointName == l.mimicJoint; });
    if (master == links.end()) {
      throw RobotError("joint '" + l.jointName + "' mimics '" + l.mimicJoint +
                       "', which is not a joint of robot '" + m.name_ + "'");
    }
    if (!master->mimicJoint.empty()) {
      throw RobotError("joint '" + l.jointName + "' mimics '" + l.mimicJoint +
                       "', itself a mimic joint (mimic chains are not supported)");
    }
    if (master->coordinate >= 0) {
      throw RobotError("joint '" + l.jointName + "' mimics '" + l.mimicJoint +
                       "', a planned joint: mimic joints of planned joints are not supported "
                       "(the collision checker would not move them with their master)");
    }
  }
  m.lower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  m.upper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));

  // Self-collision exclusions: adjacent links, links of one rigid body, named pairs.
  const std::size_t n = links.size();
  std::vector<std::size_t> body(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool rigid = links[i].parent >= 0 && links[i].type == RobotModel::JointType::Fixed;
    body[i] = rigid ? body[static_cast<std::size_t>(links[i].parent)] : i;
  }
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  const auto add = [&](std::size_t a, std::size_t b) {
    if (a != b) pairs.emplace(std::min(a, b), std::max(a, b));
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (links[i].parent >= 0) add(i, static_cast<std::size_t>(links[i].parent));
    for (std::size_t j = 0; j < i; ++j) {
      if (body[i] == body[j]) add(i, j);
    }
  }
  for (const auto& [a, b] : disabled)
    add(find(a, "disabled-collision"), find(b, "disabled-collision"));
  // A root link placed at the world origin is another name of the world frame.
  for (const Link& l : links) {
    if (l.parent < 0 && l.origin.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
      m.worldFrames_.push_back(l.name);
    }
  }
  m.links_ = std::move(links);
  m.disabled_.assign(pairs.begin(), pairs.end());
  m.disabledMatrix_.assign(n * n, 0);
  for (const auto& [a, b] : m.disabled_) {
    m.disabledMatrix_[a * n + b] = 1;
    m.disabledMatrix_[b * n + a] = 1;
  }
  m.followMimics();
  return m;
}

}  // namespace jitstar
