// FCL's view of a sphere robot in a scene, for the cross-checks of the sphere checker:
// the same spheres, placed by RobotModel::linkPoses (not the checker's own kinematics),
// and the scene primitives as fcl::Box/Cylinder/Sphere.
#pragma once

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <memory>
#include <vector>

#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar::testing {

/** Touching (distance exactly 0) counts as collision for us; a disagreement with FCL is
 *  excused only when the exact closest distance is within this band of zero. */
constexpr double kBoundaryBand = 1e-9;

struct FclWorld {
  std::vector<fcl::CollisionObjectd> scene;
  std::vector<std::size_t> sphereLink;
  std::vector<fcl::CollisionObjectd> spheres;

  FclWorld(const RobotModel& robot, const Scene& s) {
    for (const ScenePrimitive& p : s.primitives) {
      std::shared_ptr<fcl::CollisionGeometryd> g;
      const auto& d = p.dimensions;
      switch (p.type) {
        case ScenePrimitive::Type::Box:
          g = std::make_shared<fcl::Boxd>(d[0], d[1], d[2]);
          break;
        case ScenePrimitive::Type::Cylinder:
          g = std::make_shared<fcl::Cylinderd>(d[1], d[0]);
          break;
        case ScenePrimitive::Type::Sphere:
          g = std::make_shared<fcl::Sphered>(d[0]);
          break;
      }
      scene.emplace_back(g, fcl::Transform3d(p.pose.matrix()));
      scene.back().computeAABB();
    }
    for (std::size_t l = 0; l < robot.links().size(); ++l) {
      for (const LinkSphere& sp : robot.links()[l].spheres) {
        sphereLink.push_back(l);
        spheres.emplace_back(std::make_shared<fcl::Sphered>(sp.radius));
      }
    }
  }

  void place(const RobotModel& robot, const Eigen::VectorXd& q) {
    const auto poses = robot.linkPoses(q);
    std::size_t k = 0;
    for (std::size_t l = 0; l < robot.links().size(); ++l) {
      for (const LinkSphere& sp : robot.links()[l].spheres) {
        spheres[k].setTranslation(poses[l] * sp.center);
        spheres[k].computeAABB();
        ++k;
      }
    }
  }

  static bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
    if (!a.getAABB().overlap(b.getAABB())) return false;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&a, &b, request, result);
    return result.isCollision();
  }

  bool sceneCollision() const {
    for (const auto& s : spheres) {
      for (const auto& o : scene) {
        if (collide(s, o)) return true;
      }
    }
    return false;
  }

  bool selfCollision(const RobotModel& robot) const {
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      for (std::size_t j = i + 1; j < spheres.size(); ++j) {
        if (robot.collisionDisabled(sphereLink[i], sphereLink[j])) continue;
        if (collide(spheres[i], spheres[j])) return true;
      }
    }
    return false;
  }

  /** Smallest exact distance between a robot sphere and a primitive (or another sphere),
   *  computed with fcl::distance; negative values are clamped to 0 by FCL. */
  double closestScene() const {
    double best = INFINITY;
    for (const auto& s : spheres) {
      for (const auto& o : scene) {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        best = std::min(best, fcl::distance(&s, &o, request, result));
      }
    }
    return best;
  }
};

}  // namespace jitstar::testing
