// computeSelfCollisionPairs: MoveIt Setup Assistant's search for the link pairs a
// self-collision check can skip, on the collision spheres; selfCollisionSrdf writes them.
#include "jitstar/SelfCollisionPairs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

namespace jitstar {

namespace {

using Link = RobotModel::Link;

bool movable(const Link& l) {
  return l.type != RobotModel::JointType::Fixed && l.mimicJoint.empty();
}

/** MoveIt's default value of a joint: 0, or the middle of its limits when 0 is outside. */
double defaultValue(const Link& l) {
  return l.lower <= 0.0 && 0.0 <= l.upper ? 0.0 : 0.5 * (l.lower + l.upper);
}

Eigen::Isometry3d jointMotion(const Link& l, double v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (l.type == RobotModel::JointType::Revolute) {
    t.linear() = Eigen::AngleAxisd(v, l.axis).toRotationMatrix();
  } else if (l.type == RobotModel::JointType::Prismatic) {
    t.translation() = v * l.axis;
  }
  return t;
}

/** The links' spheres in the world for joint values given per link (every link with a
 *  movable or mimic joint), and the pair tests on them. */
class SphereLinks {
 public:
  explicit SphereLinks(const RobotModel& robot) : links_(robot.links()) {
    std::map<std::string, std::size_t> byJoint;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (!links_[i].jointName.empty()) byJoint[links_[i].jointName] = i;
    }
    master_.assign(links_.size(), -1);
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const Link& l = links_[i];
      if (l.type == RobotModel::JointType::Fixed || l.mimicJoint.empty()) continue;
      const auto m = byJoint.find(l.mimicJoint);
      if (m != byJoint.end()) master_[i] = static_cast<int>(m->second);
    }
    world_.resize(links_.size());
    bound_.resize(links_.size());
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const auto& s = links_[i].spheres;
      world_[i].resize(s.size());
      if (s.empty()) continue;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const LinkSphere& x : s) c += x.center;
      c /= static_cast<double>(s.size());
      double r = 0.0;
      for (const LinkSphere& x : s) r = std::max(r, (x.center - c).norm() + x.radius);
      bound_[i] = {c, r};
    }
    poses_.resize(links_.size());
    boundWorld_.resize(links_.size());
  }

  /** Places every link for the joint values (one per link; used for movable joints). */
  void place(const std::vector<double>& value) {
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const Link& l = links_[i];
      double v = 0.0;
      if (l.type != RobotModel::JointType::Fixed) {
        if (l.mimicJoint.empty()) {
          v = value[i];
        } else {
          const double m =
              master_[i] >= 0 ? value[static_cast<std::size_t>(master_[i])] : l.fixedValue;
          v = l.mimicMultiplier * m + l.mimicOffset;
        }
      }
      const Eigen::Isometry3d local = l.origin * jointMotion(l, v);
      poses_[i] = l.parent < 0 ? local : poses_[static_cast<std::size_t>(l.parent)] * local;
      const auto& s = l.spheres;
      for (std::size_t k = 0; k < s.size(); ++k) world_[i][k] = poses_[i] * s[k].center;
      if (!s.empty()) boundWorld_[i] = poses_[i] * bound_[i].center;
    }
  }

  /** True when a sphere of link a touches a sphere of link b (as placed). */
  bool touch(std::size_t a, std::size_t b) const {
    const double rb = bound_[a].radius + bound_[b].radius;
    if ((boundWorld_[a] - boundWorld_[b]).squaredNorm() > rb * rb) return false;
    const auto& sa = links_[a].spheres;
    const auto& sb = links_[b].spheres;
    for (std::size_t i = 0; i < sa.size(); ++i) {
      for (std::size_t j = 0; j < sb.size(); ++j) {
        const double r = sa[i].radius + sb[j].radius;
        if ((world_[a][i] - world_[b][j]).squaredNorm() <= r * r) return true;
      }
    }
    return false;
  }

 private:
  const std::vector<Link>& links_;
  std::vector<int> master_;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<std::vector<Eigen::Vector3d>> world_;
  std::vector<LinkSphere> bound_;  ///< per link: a sphere around all of its spheres
  std::vector<Eigen::Vector3d> boundWorld_;
};

/** Pairs (a < b) of links with spheres joined by a joint, directly or through a chain of
 *  links without spheres (MoveIt's connection graph, where a link without geometry joins
 *  its neighbours). */
std::set<std::pair<std::size_t, std::size_t>> adjacentPairs(const std::vector<Link>& links) {
  const std::size_t n = links.size();
  std::vector<std::vector<std::size_t>> neighbours(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (links[i].parent < 0) continue;
    const auto p = static_cast<std::size_t>(links[i].parent);
    neighbours[i].push_back(p);
    neighbours[p].push_back(i);
  }
  std::set<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t a = 0; a < n; ++a) {
    if (links[a].spheres.empty()) continue;
    // Walk from a through links without spheres; every link with spheres met is adjacent.
    std::vector<char> seen(n, 0);
    std::vector<std::size_t> stack{a};
    seen[a] = 1;
    while (!stack.empty()) {
      const std::size_t x = stack.back();
      stack.pop_back();
      for (const std::size_t y : neighbours[x]) {
        if (seen[y]) continue;
        seen[y] = 1;
        if (links[y].spheres.empty()) {
          stack.push_back(y);
        } else {
          out.emplace(std::min(a, y), std::max(a, y));
        }
      }
    }
  }
  return out;
}

/** A double in [0, 1) from 53 bits of the generator (the same on every platform, unlike
 *  std::uniform_real_distribution). */
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/** Group names for the arms: the tip link's name up to its first '_' plus "_arm"
 *  ("panda_hand" -> "panda_arm", "left_gripper_base" -> "left_arm"), or "arm", "arm_2"
 *  where that is missing or taken. */
std::vector<std::string> armGroupNames(const RobotModel& robot) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (std::size_t a = 0; a < robot.numArms(); ++a) {
    const std::string& tip = robot.arm(a).tipLink;
    const auto underscore = tip.find('_');
    std::string name =
        underscore != std::string::npos && underscore > 0 ? tip.substr(0, underscore) + "_arm" : "";
    for (std::size_t k = 1; name.empty() || used.count(name) || robot.hasJoint(name); ++k) {
      name = k == 1 ? "arm" : "arm_" + std::to_string(k);
    }
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

}  // namespace

const char* disableReasonName(DisableReason reason) {
  switch (reason) {
    case DisableReason::Adjacent:
      return "Adjacent";
    case DisableReason::Default:
      return "Default";
    case DisableReason::Always:
      return "Always";
    case DisableReason::Never:
      return "Never";
  }
  return "Never";
}

std::size_t SelfCollisionPairs::count(DisableReason reason) const {
  return static_cast<std::size_t>(std::count_if(
      pairs.begin(), pairs.end(), [&](const DisabledPair& p) { return p.reason == reason; }));
}

Eigen::VectorXd defaultConfiguration(const RobotModel& robot) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(robot.dof()));
  for (const Link& l : robot.links()) {
    if (l.coordinate >= 0) q[l.coordinate] = defaultValue(l);
  }
  return q;
}

SelfCollisionPairs computeSelfCollisionPairs(const RobotModel& robot,
                                             const SelfCollisionOptions& options) {
  if (options.samples == 0) {
    throw std::invalid_argument("self-collision pairs: the number of samples must be at least 1");
  }
  if (!(options.alwaysFraction > 0.0 && options.alwaysFraction <= 1.0)) {
    throw std::invalid_argument("self-collision pairs: the 'always' fraction must be in (0, 1]");
  }
  const std::vector<Link>& links = robot.links();
  const std::size_t n = links.size();
  SelfCollisionPairs out;
  out.samples = options.samples;
  out.seed = options.seed;
  std::vector<std::size_t> withSpheres;
  for (std::size_t i = 0; i < n; ++i) {
    if (!links[i].spheres.empty()) withSpheres.push_back(i);
  }
  const auto adjacent = adjacentPairs(links);
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  for (std::size_t x = 0; x < withSpheres.size(); ++x) {
    for (std::size_t y = x + 1; y < withSpheres.size(); ++y) {
      const std::size_t a = withSpheres[x], b = withSpheres[y];
      ++out.linkPairs;
      if (!adjacent.count({a, b})) candidates.emplace_back(a, b);
    }
  }
  const auto add = [&](std::size_t a, std::size_t b, DisableReason r) {
    out.pairs.push_back({links[a].name, links[b].name, r});
  };
  for (const auto& [a, b] : adjacent) add(a, b, DisableReason::Adjacent);

  SphereLinks placed(robot);
  std::vector<double> value(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (movable(links[i])) value[i] = defaultValue(links[i]);
  }
  placed.place(value);
  std::vector<std::pair<std::size_t, std::size_t>> sampled;
  for (const auto& [a, b] : candidates) {
    if (placed.touch(a, b)) {
      add(a, b, DisableReason::Default);
    } else {
      sampled.emplace_back(a, b);
    }
  }

  // Every sample tests the pairs still undecided: a pair seen both in and out of
  // collision often enough to be neither "Always" nor "Never" is dropped.
  const double samples = static_cast<double>(options.samples);
  const double alwaysHits = options.alwaysFraction * samples;
  const std::size_t maxMisses = static_cast<std::size_t>(std::floor(samples - alwaysHits));
  std::vector<std::size_t> hits(sampled.size(), 0), misses(sampled.size(), 0);
  std::vector<std::size_t> open(sampled.size());
  for (std::size_t k = 0; k < open.size(); ++k) open[k] = k;
  std::mt19937_64 rng(options.seed);
  for (std::size_t s = 0; s < options.samples && !open.empty(); ++s) {
    for (std::size_t i = 0; i < n; ++i) {
      if (movable(links[i]))
        value[i] = links[i].lower + unit(rng) * (links[i].upper - links[i].lower);
    }
    placed.place(value);
    std::size_t kept = 0;
    for (const std::size_t k : open) {
      if (placed.touch(sampled[k].first, sampled[k].second)) {
        ++hits[k];
      } else {
        ++misses[k];
      }
      if (!(hits[k] > 0 && misses[k] > maxMisses)) open[kept++] = k;
    }
    open.resize(kept);
  }
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    if (hits[k] == 0) continue;
    if (static_cast<double>(hits[k]) >= alwaysHits && misses[k] <= maxMisses) {
      add(sampled[k].first, sampled[k].second, DisableReason::Always);
    }
  }
  for (std::size_t k = 0; k < sampled.size(); ++k) {
    if (hits[k] == 0) add(sampled[k].first, sampled[k].second, DisableReason::Never);
  }
  std::map<std::string, std::size_t> order;
  for (std::size_t i = 0; i < n; ++i) order[links[i].name] = i;
  std::stable_sort(out.pairs.begin(), out.pairs.end(),
                   [&](const DisabledPair& x, const DisabledPair& y) {
                     if (x.reason != y.reason) return x.reason < y.reason;
                     const auto kx = std::make_pair(order[x.link1], order[x.link2]);
                     const auto ky = std::make_pair(order[y.link1], order[y.link2]);
                     return kx < ky;
                   });
  return out;
}

std::string selfCollisionSrdf(const RobotModel& robot, const SelfCollisionPairs& pairs,
                              const std::string& comment) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  if (!comment.empty()) {
    std::string safe = comment;  // "--" may not appear in an XML comment
    for (std::size_t p = safe.find("--"); p != std::string::npos; p = safe.find("--", p)) {
      safe.replace(p, 2, "- -");
    }
    os << "<!-- " << safe << " -->\n";
  }
  os << "<robot name=\"" << xmlEscape(robot.name()) << "\">\n";
  const std::vector<std::string> groups = armGroupNames(robot);
  for (std::size_t a = 0; a < robot.numArms(); ++a) {
    os << "  <group name=\"" << xmlEscape(groups[a]) << "\">\n"
       << "    <chain base_link=\"" << xmlEscape(robot.arm(a).baseLink) << "\" tip_link=\""
       << xmlEscape(robot.arm(a).tipLink) << "\"/>\n"
       << "  </group>\n";
  }
  if (robot.numArms() > 1) {
    std::string all = robot.numArms() == 2 ? "both_arms" : "all_arms";
    while (std::find(groups.begin(), groups.end(), all) != groups.end()) all += "_group";
    os << "  <group name=\"" << all << "\">\n";
    for (const std::string& g : groups) os << "    <group name=\"" << xmlEscape(g) << "\"/>\n";
    os << "  </group>\n";
  }
  std::string root;
  for (const Link& l : robot.links()) {
    if (l.parent < 0) {
      root = l.name;
      break;
    }
  }
  if (!root.empty() && root != "world") {
    os << "  <virtual_joint name=\"virtual_joint\" type=\"fixed\" parent_frame=\"world\" "
          "child_link=\""
       << xmlEscape(root) << "\"/>\n";
  }
  for (const DisabledPair& p : pairs.pairs) {
    os << "  <disable_collisions link1=\"" << xmlEscape(p.link1) << "\" link2=\""
       << xmlEscape(p.link2) << "\" reason=\"" << disableReasonName(p.reason) << "\"/>\n";
  }
  os << "</robot>\n";
  return os.str();
}

}  // namespace jitstar
