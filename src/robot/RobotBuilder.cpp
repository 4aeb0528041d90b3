#include "robot/RobotBuilder.h"

#include <algorithm>
#include <map>
#include <set>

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

}  // namespace

std::vector<ArmSpec> RobotBuilder::detectArms(const std::vector<Link>& links) {
  const auto children = childrenOf(links);
  // One candidate per leaf: the movable joints from its root, and where the chain ends.
  std::map<std::vector<std::size_t>, ArmSpec> chains;
  for (std::size_t leaf = 0; leaf < links.size(); ++leaf) {
    if (!children[leaf].empty()) continue;
    std::vector<std::size_t> joints;
    for (int i = static_cast<int>(leaf); i >= 0; i = links[static_cast<std::size_t>(i)].parent) {
      if (links[static_cast<std::size_t>(i)].type != RobotModel::JointType::Fixed) {
        joints.push_back(static_cast<std::size_t>(i));
      }
    }
    if (joints.empty()) continue;
    std::reverse(joints.begin(), joints.end());
    std::size_t tip = joints.back();
    while (children[tip].size() == 1 &&
           links[children[tip][0]].type == RobotModel::JointType::Fixed) {
      tip = children[tip][0];
    }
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
      if (links[static_cast<std::size_t>(i)].type != RobotModel::JointType::Fixed) {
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
      if (!(l.lower <= l.upper)) {
        throw RobotError("joint '" + l.jointName + "' has lower limit above upper limit");
      }
      l.coordinate = static_cast<int>(m.jointNames_.size());
      m.jointNames_.push_back(l.jointName);
      lower.push_back(l.lower);
      upper.push_back(l.upper);
    }
    m.arms_.push_back(std::move(chain));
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
  return m;
}

}  // namespace jitstar
