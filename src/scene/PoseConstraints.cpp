// moveit_msgs/PositionConstraint and OrientationConstraint -> PoseTarget.
#include "scene/PoseConstraints.h"

#include <cmath>
#include <map>

#include "jitstar/Scene.h"
#include "scene/Yaml.h"

namespace jitstar::scene {

namespace {

/** shape_msgs/SolidPrimitive.SPHERE */
constexpr int kSpherePrimitive = 2;

std::string frameOf(const YAML::Node& c, const std::string& where) {
  const YAML::Node header = c["header"];
  if (!header || header.IsNull()) return "";
  if (!header.IsMap()) throw SceneError(where + ".header must be a map");
  const YAML::Node frame = header["frame_id"];
  if (!frame || frame.IsNull()) return "";
  return toString(frame, where + ".header.frame_id");
}

const YAML::Node& requireList(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsSequence()) throw SceneError(where + " must be a list");
  return n;
}

}  // namespace

std::vector<PoseTarget> parsePoseConstraints(const YAML::Node& constraints,
                                             const std::string& where) {
  std::map<std::string, PoseTarget> byLink;
  std::map<std::string, bool> hasPosition, hasOrientation;
  std::vector<std::string> order;
  const auto entry = [&](const std::string& link) -> PoseTarget& {
    if (!byLink.count(link)) {
      order.push_back(link);
      byLink[link].link = link;
    }
    return byLink[link];
  };
  const YAML::Node pcs = constraints["position_constraints"];
  if (pcs && !pcs.IsNull()) {
    requireList(pcs, where + ".position_constraints");
    for (std::size_t i = 0; i < pcs.size(); ++i) {
      const std::string w = where + ".position_constraints[" + std::to_string(i) + "]";
      const YAML::Node c = pcs[i];
      if (!c.IsMap()) throw SceneError(w + " must be a map");
      const std::string link = toName(c["link_name"], w + ".link_name");
      if (hasPosition[link])
        throw SceneError(w + ": a second position constraint on link '" + link + "'");
      hasPosition[link] = true;
      PoseTarget& t = entry(link);
      const std::string frame = frameOf(c, w);
      if (hasOrientation[link] && frame != t.frame)
        throw SceneError(w + ".header.frame_id '" + frame +
                         "' differs from the orientation constraint's '" + t.frame + "'");
      t.frame = frame;
      if (const YAML::Node off = c["target_point_offset"]; off && !off.IsNull()) {
        const auto o = toVector(off, {"x", "y", "z"}, w + ".target_point_offset");
        if (o[0] != 0.0 || o[1] != 0.0 || o[2] != 0.0)
          throw SceneError(w +
                           ".target_point_offset: a point other than the link's origin is "
                           "not supported (give the link's origin)");
      }
      const YAML::Node region = c["constraint_region"];
      if (!region || !region.IsMap()) throw SceneError(w + ".constraint_region must be a map");
      refuseNonEmpty(region["meshes"], w + ".constraint_region.meshes",
                     "mesh regions are not supported (use one SPHERE primitive)");
      const YAML::Node prims =
          requireList(region["primitives"], w + ".constraint_region.primitives");
      const YAML::Node poses =
          requireList(region["primitive_poses"], w + ".constraint_region.primitive_poses");
      if (prims.size() != 1 || poses.size() != 1)
        throw SceneError(w +
                         ".constraint_region: exactly one primitive and one primitive pose "
                         "are supported (got " +
                         std::to_string(prims.size()) + " and " + std::to_string(poses.size()) +
                         ")");
      const std::string pw = w + ".constraint_region.primitives[0]";
      if (!prims[0].IsMap()) throw SceneError(pw + " must be a map");
      const double type = toNumber(prims[0]["type"], pw + ".type");
      if (type != kSpherePrimitive)
        throw SceneError(pw + ".type: only SPHERE (2) regions are supported");
      const auto dims = toNumbers(prims[0]["dimensions"], pw + ".dimensions");
      if (dims.size() != 1)
        throw SceneError(pw + ".dimensions: a sphere has one dimension (its radius)");
      if (!(std::isfinite(dims[0]) && dims[0] > 0.0))
        throw SceneError(pw +
                         ".dimensions[0]: the position tolerance (sphere radius) must be "
                         "a positive finite number");
      t.positionTolerance = dims[0];
      const std::string ppw = w + ".constraint_region.primitive_poses[0]";
      if (!poses[0].IsMap()) throw SceneError(ppw + " must be a map");
      const auto p = toVector(poses[0]["position"], {"x", "y", "z"}, ppw + ".position");
      t.position = Eigen::Vector3d(p[0], p[1], p[2]);
    }
  }
  const YAML::Node ocs = constraints["orientation_constraints"];
  if (ocs && !ocs.IsNull()) {
    requireList(ocs, where + ".orientation_constraints");
    for (std::size_t i = 0; i < ocs.size(); ++i) {
      const std::string w = where + ".orientation_constraints[" + std::to_string(i) + "]";
      const YAML::Node c = ocs[i];
      if (!c.IsMap()) throw SceneError(w + " must be a map");
      const std::string link = toName(c["link_name"], w + ".link_name");
      if (hasOrientation[link])
        throw SceneError(w + ": a second orientation constraint on link '" + link + "'");
      hasOrientation[link] = true;
      PoseTarget& t = entry(link);
      const std::string frame = frameOf(c, w);
      if (hasPosition[link] && frame != t.frame)
        throw SceneError(w + ".header.frame_id '" + frame +
                         "' differs from the position constraint's '" + t.frame + "'");
      t.frame = frame;
      const auto q = toVector(c["orientation"], {"x", "y", "z", "w"}, w + ".orientation");
      t.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
      const double norm = t.orientation.norm();
      if (!(std::abs(norm - 1.0) <= 1e-3))
        throw SceneError(w + ".orientation: the quaternion has norm " + std::to_string(norm) +
                         ", not 1");
      t.orientation.normalize();
      const char* axes[] = {"absolute_x_axis_tolerance", "absolute_y_axis_tolerance",
                            "absolute_z_axis_tolerance"};
      for (int k = 0; k < 3; ++k) {
        const double tol = toNumber(c[axes[k]], w + "." + axes[k]);
        if (!(std::isfinite(tol) && tol > 0.0))
          throw SceneError(w + "." + axes[k] + " must be a positive finite number");
        t.orientationTolerance[k] = tol;
      }
      if (const YAML::Node par = c["parameterization"]; par && !par.IsNull()) {
        const double v = toNumber(par, w + ".parameterization");
        if (v != 0.0 && v != 1.0)
          throw SceneError(w +
                           ".parameterization must be 0 (XYZ Euler angles) or 1 (rotation "
                           "vector)");
        t.parameterization = v == 0.0 ? OrientationParameterization::XyzEulerAngles
                                      : OrientationParameterization::RotationVector;
      }
    }
  }
  std::vector<PoseTarget> out;
  for (const auto& link : order) {
    if (!hasPosition[link] || !hasOrientation[link])
      throw SceneError(where + ": link '" + link +
                       "' needs both a position and an orientation "
                       "constraint (a pose goal)");
    out.push_back(byLink[link]);
  }
  return out;
}

}  // namespace jitstar::scene
