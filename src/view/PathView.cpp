// The robot path view: the scene's primitives, the robot's collision spheres at each
// waypoint and along the path, and the end-effector traces, as data for the 3-D page.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "jitstar/Files.h"
#include "jitstar/View.h"
#include "view/Geometry.h"
#include "view/Page.h"

namespace jitstar {

namespace {

using view::rounded;

/** Link colours: Tableau's 20, in pairs of a strong and a light tone. */
constexpr const char* kLinkColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                                        "#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5",
                                        "#c49c94", "#f7b6d2", "#c7c7c7", "#dbdb8d", "#9edae5"};

std::string num(double v, int precision) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

nlohmann::json point(const Eigen::Vector3d& p) {
  return nlohmann::json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
}

void checkInput(const RobotModel& robot, const std::vector<Eigen::VectorXd>& path,
                const PathViewOptions& o) {
  if (path.empty()) throw ViewError("path view: the path has no states");
  if (robot.numArms() == 0) throw ViewError("path view: the robot has no arms");
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (static_cast<std::size_t>(path[i].size()) != robot.dof()) {
      throw ViewError("path view: state " + std::to_string(i) + " has " +
                      std::to_string(path[i].size()) + " values, the robot has " +
                      std::to_string(robot.dof()) + " joints");
    }
    if (!path[i].allFinite()) {
      throw ViewError("path view: state " + std::to_string(i) + " has a non-finite value");
    }
  }
  if (!(std::isfinite(o.traceStep) && o.traceStep > 0.0)) {
    throw ViewError("path view: traceStep must be a positive number of radians");
  }
  if (o.maxFrames < 2) throw ViewError("path view: maxFrames must be at least 2");
}

}  // namespace

std::string pathViewHtml(const RobotModel& robot, const Scene& scene,
                         const std::vector<Eigen::VectorXd>& path, const PathViewOptions& o) {
  checkInput(robot, path, o);
  checkThreeModule();
  const view::ArcLengthPath arc(path);
  const double length = arc.length();
  const auto uniform = static_cast<std::size_t>(
      std::clamp(std::ceil(length / o.traceStep) + 1.0, 2.0, static_cast<double>(o.maxFrames)));
  const std::vector<double> frameLengths = view::sampleLengths(arc, uniform);

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  const auto grow = [&](const Eigen::Vector3d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  };

  nlohmann::json data;
  data["kind"] = "robot";
  data["robot"] = robot.name();
  nlohmann::json primitives = nlohmann::json::array();
  for (const auto& prim : scene.primitives) {
    nlohmann::json p;
    p["type"] = prim.type == ScenePrimitive::Type::Box        ? "box"
                : prim.type == ScenePrimitive::Type::Cylinder ? "cylinder"
                                                              : "sphere";
    p["dimensions"] = prim.dimensions;
    p["object"] = prim.object;
    p["position"] = point(prim.pose.translation());
    const Eigen::Quaterniond q(prim.pose.rotation());
    p["quaternion"] = {rounded(q.x()), rounded(q.y()), rounded(q.z()), rounded(q.w())};
    primitives.push_back(std::move(p));
    for (const auto& e : view::extentPoints(prim)) grow(e, 0.0);
  }
  data["primitives"] = std::move(primitives);

  // Links with collision spheres, each with its colour; the spheres in link order.
  struct Sphere {
    std::size_t link;
    Eigen::Vector3d center;
  };
  std::vector<Sphere> spheres;
  nlohmann::json links = nlohmann::json::array(), sphereJson = nlohmann::json::array();
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const auto& link = robot.links()[l];
    if (link.spheres.empty()) continue;
    const std::size_t index = links.size();
    links.push_back({{"name", link.name}, {"colour", kLinkColours[index % 20]}});
    for (const auto& s : link.spheres) {
      spheres.push_back({l, s.center});
      sphereJson.push_back({index, rounded(s.radius)});
    }
  }
  data["links"] = std::move(links);
  data["spheres"] = sphereJson;

  std::vector<Eigen::Isometry3d> poses;
  nlohmann::json frames = nlohmann::json::array();
  std::vector<nlohmann::json> traces(robot.numArms(), nlohmann::json::array());
  for (const double s : frameLengths) {
    const Eigen::VectorXd q = arc.at(s);
    robot.linkPoses(q, poses);
    nlohmann::json frame = nlohmann::json::array();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const Eigen::Vector3d c = poses[spheres[i].link] * spheres[i].center;
      grow(c, sphereJson[i][1].get<double>());
      for (int k = 0; k < 3; ++k) frame.push_back(rounded(c[k]));
    }
    frames.push_back(std::move(frame));
    for (std::size_t a = 0; a < robot.numArms(); ++a) {
      const Eigen::Vector3d tip = robot.endEffectorPose(a, q).translation();
      grow(tip, 0.0);
      for (int k = 0; k < 3; ++k) traces[a].push_back(rounded(tip[k]));
    }
  }
  data["frames"] = std::move(frames);
  nlohmann::json lengths = nlohmann::json::array();
  for (const double s : frameLengths) lengths.push_back(rounded(s));
  data["lengths"] = lengths;
  // The frame of each waypoint (sampleLengths keeps the waypoints' arc lengths).
  nlohmann::json waypoints = nlohmann::json::array();
  for (const double s : arc.waypointLengths()) {
    const auto it = std::lower_bound(frameLengths.begin(), frameLengths.end(), s - 1e-12);
    waypoints.push_back(std::min<std::size_t>(it - frameLengths.begin(), frameLengths.size() - 1));
  }
  data["waypoints"] = std::move(waypoints);
  data["traces"] = traces;
  nlohmann::json arms = nlohmann::json::array();
  for (std::size_t a = 0; a < robot.numArms(); ++a) arms.push_back(robot.arm(a).tipLink);
  data["arms"] = std::move(arms);
  if (!lo.allFinite()) lo = hi = Eigen::Vector3d::Zero();
  data["extent"] = {{"min", point(lo)}, {"max", point(hi)}};

  std::ostringstream panel;
  panel << "<p><label><input type=\"checkbox\" id=\"show-waypoints\" checked> collision spheres "
        << "at every waypoint (faint)</label></p>\n";
  panel << "<p>Robot <b>" << view::escapeHtml(robot.name()) << "</b>, " << robot.dof()
        << " joints, " << robot.numArms() << (robot.numArms() == 1 ? " arm" : " arms") << ", "
        << spheres.size() << " collision spheres; path of " << path.size()
        << " waypoints, joint-space length <b id=\"path-length\">" << num(length, 4) << "</b> rad; "
        << scene.primitives.size() << " scene primitives.</p>\n";
  panel << "<p>Links (colour of their spheres):</p>\n<ul class=\"legend\" id=\"legend\"></ul>\n";
  panel << "<table>\n<tr><th>joint</th><th>start</th><th>goal</th><th>min</th><th>max</th></tr>\n";
  for (std::size_t j = 0; j < robot.dof(); ++j) {
    double mn = path.front()[j], mx = mn;
    for (const auto& q : path) {
      mn = std::min(mn, q[j]);
      mx = std::max(mx, q[j]);
    }
    panel << "<tr><td>" << view::escapeHtml(robot.jointNames()[j]) << "</td><td>"
          << num(path.front()[j], 4) << "</td><td>" << num(path.back()[j], 4) << "</td><td>"
          << num(mn, 4) << "</td><td>" << num(mx, 4) << "</td></tr>\n";
  }
  panel << "</table>\n";
  return view::pageHtml(o.title, data, panel.str());
}

void writePathView(const RobotModel& robot, const Scene& scene,
                   const std::vector<Eigen::VectorXd>& path, const std::string& htmlFile,
                   const PathViewOptions& options) {
  if (htmlFile.empty()) throw ViewError("path view: no output file name");
  const std::string html = pathViewHtml(robot, scene, path, options);
  try {
    writeFileAtomically(htmlFile, html);
  } catch (const FileError& e) {
    throw ViewError(std::string("path view: ") + e.what());
  }
}

void writePathView(const RobotModel& robot, const Scene& scene,
                   const std::vector<std::vector<double>>& path, const std::string& htmlFile,
                   const PathViewOptions& options) {
  std::vector<Eigen::VectorXd> states;
  for (const auto& row : path) {
    states.emplace_back(
        Eigen::Map<const Eigen::VectorXd>(row.data(), static_cast<Eigen::Index>(row.size())));
  }
  writePathView(robot, scene, states, htmlFile, options);
}

}  // namespace jitstar
