// MeshChecker: the robot's original collision geometry (RobotGeometry.h) and the scene's
// primitives as FCL objects, placed by RobotModel::linkPoses.
#include "jitstar/MeshCheck.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "jitstar/DataFiles.h"
#include "jitstar/RobotGeometry.h"

namespace jitstar {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

Geometry robotShape(const LinkGeometry& g) {
  switch (g.type) {
    case LinkGeometry::Type::Box:
      return std::make_shared<fcl::Boxd>(g.dims[0], g.dims[1], g.dims[2]);
    case LinkGeometry::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(g.dims[0], g.dims[1]);
    case LinkGeometry::Type::Sphere:
      return std::make_shared<fcl::Sphered>(g.dims[0]);
    case LinkGeometry::Type::Mesh:
      break;
  }
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(g.triangles.size()), static_cast<int>(g.vertices.size()));
  std::vector<fcl::Vector3d> points(g.vertices.begin(), g.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(g.triangles.size());
  for (const Eigen::Vector3i& t : g.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

Geometry sceneShape(const ScenePrimitive& p) {
  const auto& d = p.dimensions;
  switch (p.type) {
    case ScenePrimitive::Type::Box:
      return std::make_shared<fcl::Boxd>(d[0], d[1], d[2]);
    case ScenePrimitive::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(d[1], d[0]);
    case ScenePrimitive::Type::Sphere:
      break;
  }
  return std::make_shared<fcl::Sphered>(d[0]);
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

}  // namespace

struct MeshChecker::Impl {
  const RobotModel& robot;
  struct Part {
    std::size_t link;
    Eigen::Isometry3d origin;
    fcl::CollisionObjectd object;
  };
  std::vector<Part> parts;
  std::vector<fcl::CollisionObjectd> scene;
  std::vector<std::string> sceneNames;
  std::vector<std::pair<std::size_t, std::size_t>> selfPairs;  ///< part indices
  std::vector<std::string> warnings;
  std::vector<Eigen::Isometry3d> poses;

  Impl(const RobotModel& r, const std::vector<LinkGeometry>& geometry, const Scene& s) : robot(r) {
    const auto& links = robot.links();
    std::map<std::string, std::size_t> byName;
    for (std::size_t i = 0; i < links.size(); ++i) byName[links[i].name] = i;
    std::set<std::string> missing;
    for (const LinkGeometry& g : geometry) {
      std::vector<std::size_t> targets;
      if (const auto it = byName.find(g.link); it != byName.end()) {
        targets.push_back(it->second);
      } else {
        // A combined model's prefixed copies (two-pandas: left_panda_link1, right_...).
        for (std::size_t i = 0; i < links.size(); ++i) {
          const std::string& n = links[i].name;
          if (n.size() > g.link.size() + 1 &&
              n.compare(n.size() - g.link.size(), g.link.size(), g.link) == 0 &&
              n[n.size() - g.link.size() - 1] == '_') {
            targets.push_back(i);
          }
        }
      }
      if (targets.empty()) {
        missing.insert(g.link);
        continue;
      }
      const Geometry shape = robotShape(g);
      for (const std::size_t link : targets) {
        parts.push_back({link, g.origin, fcl::CollisionObjectd(shape)});
      }
    }
    for (const std::string& m : missing) {
      warnings.push_back("mesh check: the collision geometry of link '" + m +
                         "' is left out (robot '" + robot.name() + "' has no such link)");
    }
    for (const ScenePrimitive& p : s.primitives) {
      scene.emplace_back(sceneShape(p), fcl::Transform3d(p.pose.matrix()));
      scene.back().computeAABB();
      sceneNames.push_back(p.object);
    }
    for (std::size_t i = 0; i < parts.size(); ++i) {
      for (std::size_t j = i + 1; j < parts.size(); ++j) {
        const std::size_t a = parts[i].link, b = parts[j].link;
        if (a != b && !robot.collisionDisabled(a, b)) selfPairs.emplace_back(i, j);
      }
    }
  }

  void place(const Eigen::VectorXd& q) {
    robot.linkPoses(q, poses);
    for (Part& p : parts) {
      p.object.setTransform(fcl::Transform3d((poses[p.link] * p.origin).matrix()));
      p.object.computeAABB();
    }
  }

  bool sceneCollision(MeshContact* contact) const {
    for (const Part& p : parts) {
      for (std::size_t o = 0; o < scene.size(); ++o) {
        if (!collide(p.object, scene[o])) continue;
        if (contact) {
          contact->link = robot.links()[p.link].name;
          contact->object = sceneNames[o];
        }
        return true;
      }
    }
    return false;
  }

  bool selfCollision(MeshContact* contact) const {
    for (const auto& [i, j] : selfPairs) {
      if (!collide(parts[i].object, parts[j].object)) continue;
      if (contact) {
        contact->link = robot.links()[parts[i].link].name;
        contact->object = robot.links()[parts[j].link].name;
      }
      return true;
    }
    return false;
  }

  double sceneDistance() const {
    double best = std::numeric_limits<double>::infinity();
    for (const Part& p : parts) {
      for (const auto& o : scene) {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        const double d = fcl::distance(&p.object, &o, request, result);
        best = std::min(best, std::max(d, 0.0));
        if (best == 0.0) return best;
      }
    }
    return best;
  }
};

MeshChecker::MeshChecker(const RobotModel& robot, const std::vector<LinkGeometry>& geometry,
                         const Scene& scene)
    : impl_(std::make_unique<Impl>(robot, geometry, scene)) {}

MeshChecker::~MeshChecker() = default;

bool MeshChecker::sceneCollision(const Eigen::VectorXd& q, MeshContact* contact) {
  impl_->place(q);
  return impl_->sceneCollision(contact);
}

bool MeshChecker::selfCollision(const Eigen::VectorXd& q, MeshContact* contact) {
  impl_->place(q);
  return impl_->selfCollision(contact);
}

double MeshChecker::sceneDistance(const Eigen::VectorXd& q) {
  impl_->place(q);
  return impl_->sceneDistance();
}

std::size_t MeshChecker::geometryCount() const { return impl_->parts.size(); }

const std::vector<std::string>& MeshChecker::warnings() const { return impl_->warnings; }

MeshPathCheck MeshChecker::checkPath(const std::vector<std::vector<double>>& path,
                                     const MeshCheckOptions& options) {
  if (!(std::isfinite(options.step) && options.step > 0.0)) {
    throw std::invalid_argument("mesh check: the step must be a positive number of radians");
  }
  const std::size_t dof = impl_->robot.dof();
  for (const auto& w : path) {
    if (w.size() != dof) {
      throw std::invalid_argument("mesh check: a waypoint has " + std::to_string(w.size()) +
                                  " values, the robot has " + std::to_string(dof) + " joints");
    }
  }
  MeshPathCheck out;
  out.step = options.step;
  const auto check = [&](const Eigen::VectorXd& q, std::size_t segment, double t, bool waypoint) {
    impl_->place(q);
    MeshContact contact;
    if (impl_->sceneCollision(&contact)) {
      ++out.collidingStates;
      if (!out.firstContact) {
        contact.state = out.states;
        contact.segment = segment;
        contact.t = t;
        out.firstContact = contact;
      }
    }
    MeshContact self;
    if (options.selfCollision && impl_->selfCollision(&self)) {
      ++out.selfCollidingStates;
      if (!out.firstSelfContact) {
        self.state = out.states;
        self.segment = segment;
        self.t = t;
        out.firstSelfContact = self;
      }
    }
    const bool measure = options.distance == MeshCheckOptions::Distance::All ||
                         (waypoint && options.distance == MeshCheckOptions::Distance::Waypoints);
    if (measure && !impl_->scene.empty() && !impl_->parts.empty()) {
      const double d = impl_->sceneDistance();
      out.minDistance = out.minDistance ? std::min(*out.minDistance, d) : d;
    }
    ++out.states;
  };
  const auto vec = [&](const std::vector<double>& w) {
    return Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  };
  if (path.size() == 1) check(vec(path[0]), 0, 0.0, true);
  for (std::size_t s = 0; s + 1 < path.size(); ++s) {
    const Eigen::VectorXd a = vec(path[s]), b = vec(path[s + 1]);
    const double length = (b - a).norm();
    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(length / options.step)));
    for (std::size_t k = s == 0 ? 0 : 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(steps);
      check(a + t * (b - a), s, t, k == 0 || k == steps);
    }
  }
  return out;
}

std::string meshGeometryUrdf(const std::string& robot) {
  if (robot == "panda" || robot == "two-pandas") {
    return sharedDataDirectory() + "/robots/panda/panda.urdf";
  }
  if (robot == "baxter") return sharedDataDirectory() + "/robots/baxter/baxter.urdf";
  return robot;
}

}  // namespace jitstar
