// The path view: one HTML file with an inline SVG of three orthographic projections and
// an inline script for the slider.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "jitstar/Files.h"
#include "jitstar/View.h"
#include "view/Geometry.h"
#include "view/Script.h"

namespace jitstar {

namespace {

using view::Projection;

constexpr double kPanelPixels = 380.0;  ///< the largest world extent spans this many pixels
constexpr double kPad = 14.0;
constexpr double kTitle = 22.0;
constexpr double kGap = 16.0;
constexpr double kLegend = 46.0;
constexpr const char* kStartColour = "#2ca02c";
constexpr const char* kGoalColour = "#d62728";
constexpr const char* kPoseColour = "#7f7f7f";
constexpr const char* kCurrentColour = "#9467bd";
constexpr const char* kTraceColours[] = {"#1f77b4", "#ff7f0e", "#17becf", "#bcbd22"};

std::string num(double v, int precision = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", precision, v);
  return buf;
}

std::string escape(const std::string& s) {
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
      default:
        out += c;
    }
  }
  return out;
}

const char* traceColour(std::size_t arm) { return kTraceColours[arm % 4]; }

/** Link polyline points of every arm at q (coincident consecutive points merged). */
std::vector<std::vector<Eigen::Vector3d>> armPoints(const RobotModel& robot,
                                                    const Eigen::VectorXd& q) {
  std::vector<std::vector<Eigen::Vector3d>> arms;
  for (std::size_t a = 0; a < robot.numArms(); ++a) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : robot.armJointOrigins(a, q)) {
      if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
    }
    arms.push_back(std::move(pts));
  }
  return arms;
}

struct Panel {
  std::string id, title, uLabel, vLabel;
  Projection proj;
  double x0{0}, y0{0};  ///< pixel position of (minU, maxV)
  double minU{0}, maxV{0}, width{0}, height{0};
};

class SvgWriter {
 public:
  SvgWriter(std::ostringstream& os, double scale) : os_(os), scale_(scale) {}

  std::string xy(const Panel& p, const Eigen::Vector3d& w) const {
    const Eigen::Vector2d q = p.proj(w);
    return num(p.x0 + (q.x() - p.minU) * scale_) + "," + num(p.y0 + (p.maxV - q.y()) * scale_);
  }
  std::string xy2(const Panel& p, const Eigen::Vector2d& q) const {
    return num(p.x0 + (q.x() - p.minU) * scale_) + "," + num(p.y0 + (p.maxV - q.y()) * scale_);
  }
  void polyline(const Panel& p, const std::vector<Eigen::Vector3d>& pts, const std::string& attrs) {
    os_ << "<polyline fill=\"none\" " << attrs << " points=\"";
    for (std::size_t i = 0; i < pts.size(); ++i) os_ << (i ? " " : "") << xy(p, pts[i]);
    os_ << "\"/>\n";
  }
  void outline(const Panel& p, const view::Outline& o) {
    const char* style = "fill=\"#c7c7c7\" fill-opacity=\"0.25\" stroke=\"#555\" stroke-width=\"1\"";
    if (o.circle) {
      const std::string c = xy2(p, o.center);
      const auto comma = c.find(',');
      os_ << "<circle class=\"primitive\" " << style << " cx=\"" << c.substr(0, comma) << "\" cy=\""
          << c.substr(comma + 1) << "\" r=\"" << num(o.radius * scale_) << "\"/>\n";
      return;
    }
    os_ << "<polygon class=\"primitive\" " << style << " points=\"";
    for (std::size_t i = 0; i < o.polygon.size(); ++i)
      os_ << (i ? " " : "") << xy2(p, o.polygon[i]);
    os_ << "\"/>\n";
  }
  double scale() const { return scale_; }

 private:
  std::ostringstream& os_;
  double scale_;
};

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
  if (o.poses < 2) throw ViewError("path view: poses must be at least 2 (start and goal)");
  if (!(std::isfinite(o.traceStep) && o.traceStep > 0.0)) {
    throw ViewError("path view: traceStep must be a positive number of radians");
  }
  if (o.maxFrames < 2) throw ViewError("path view: maxFrames must be at least 2");
}

}  // namespace

std::string pathViewHtml(const RobotModel& robot, const Scene& scene,
                         const std::vector<Eigen::VectorXd>& path, const PathViewOptions& o) {
  checkInput(robot, path, o);
  const view::ArcLengthPath arc(path);
  const double length = arc.length();
  const auto uniform = static_cast<std::size_t>(
      std::clamp(std::ceil(length / o.traceStep) + 1.0, 2.0, static_cast<double>(o.maxFrames)));
  const std::vector<double> frameLengths = view::sampleLengths(arc, uniform);
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> frames;
  for (const double s : frameLengths) frames.push_back(armPoints(robot, arc.at(s)));
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> poses;
  for (std::size_t k = 0; k < o.poses; ++k) {
    poses.push_back(armPoints(
        robot, arc.at(length * static_cast<double>(k) / static_cast<double>(o.poses - 1))));
  }

  // World extent of everything drawn.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  const auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& prim : scene.primitives) {
    for (const auto& p : view::extentPoints(prim)) grow(p);
  }
  for (const auto& f : frames) {
    for (const auto& arm : f) {
      for (const auto& p : arm) grow(p);
    }
  }
  lo -= Eigen::Vector3d::Constant(0.05);
  hi += Eigen::Vector3d::Constant(0.05);
  const Eigen::Vector3d extent = hi - lo;
  const double scale = kPanelPixels / extent.maxCoeff();

  std::vector<Panel> panels = {{"top", "top (x-y)", "x", "y", {0, 1}},
                               {"front", "front (x-z)", "x", "z", {0, 2}},
                               {"side", "side (y-z)", "y", "z", {1, 2}}};
  double x = kGap, svgHeight = 0.0;
  for (auto& p : panels) {
    p.minU = lo[p.proj.u];
    p.maxV = hi[p.proj.v];
    p.width = extent[p.proj.u] * scale + 2 * kPad;
    p.height = extent[p.proj.v] * scale + 2 * kPad;
    p.x0 = x + kPad;
    p.y0 = kTitle + kPad;
    x += p.width + kGap;
    svgHeight = std::max(svgHeight, kTitle + p.height);
  }
  const double svgWidth = std::max(x, 640.0);
  svgHeight += kLegend;

  std::ostringstream os;
  SvgWriter svg(os, scale);
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
     << escape(o.title) << "</title>\n<style>\nbody{font-family:sans-serif;margin:12px;color:#222}"
     << "\ntable{border-collapse:collapse;font-size:12px}\ntd,th{border:1px solid #ccc;"
     << "padding:2px 6px;text-align:right}\ntd:first-child{text-align:left}\n</style>\n</head>\n"
     << "<body>\n<h2>" << escape(o.title) << "</h2>\n";
  os << "<svg id=\"view\" width=\"" << num(svgWidth, 0) << "\" height=\"" << num(svgHeight, 0)
     << "\" viewBox=\"0 0 " << num(svgWidth, 0) << " " << num(svgHeight, 0)
     << "\" font-size=\"12\" style=\"background:#fff\">\n";
  for (const auto& p : panels) {
    os << "<g class=\"panel\" id=\"panel-" << p.id << "\">\n";
    os << "<rect x=\"" << num(p.x0 - kPad) << "\" y=\"" << num(p.y0 - kPad) << "\" width=\""
       << num(p.width) << "\" height=\"" << num(p.height)
       << "\" fill=\"#fafafa\" stroke=\"#999\"/>\n";
    os << "<text x=\"" << num(p.x0 - kPad) << "\" y=\"" << num(kTitle - 6) << "\">" << p.title
       << " &#8212; " << p.uLabel << " right, " << p.vLabel << " up, metres</text>\n";
    for (const auto& prim : scene.primitives) svg.outline(p, view::projectPrimitive(prim, p.proj));
    // The slider pose first, as a wide faint band under the start and goal poses.
    if (o.slider) {
      for (std::size_t a = 0; a < robot.numArms(); ++a) {
        svg.polyline(p, frames.front()[a],
                     "id=\"cur-" + p.id + "-" + std::to_string(a) + "\" stroke=\"" +
                         kCurrentColour +
                         "\" stroke-width=\"6\" stroke-opacity=\"0.35\" stroke-linecap=\"round\"");
        const std::string t = svg.xy(p, frames.front()[a].back());
        os << "<circle id=\"tip-" << p.id << "-" << a << "\" r=\"4\" fill=\"" << kCurrentColour
           << "\" cx=\"" << t.substr(0, t.find(',')) << "\" cy=\"" << t.substr(t.find(',') + 1)
           << "\"/>\n";
      }
    }
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const bool start = k == 0, goal = k + 1 == poses.size();
      const char* colour = start ? kStartColour : goal ? kGoalColour : kPoseColour;
      os << "<g class=\"pose\" data-pose=\"" << k << "\" stroke=\"" << colour
         << "\" stroke-width=\"" << (start || goal ? "2.5" : "1.5") << "\" stroke-opacity=\""
         << (start || goal ? "1" : "0.35") << "\">\n";
      for (const auto& arm : poses[k]) svg.polyline(p, arm, "stroke-linejoin=\"round\"");
      os << "</g>\n";
    }
    for (std::size_t a = 0; a < robot.numArms(); ++a) {
      std::vector<Eigen::Vector3d> trace;
      for (const auto& f : frames) trace.push_back(f[a].back());
      svg.polyline(p, trace,
                   std::string("class=\"trace\" stroke=\"") + traceColour(a) +
                       "\" stroke-width=\"1.5\" stroke-dasharray=\"4 2\"");
    }
    os << "</g>\n";
  }
  // Legend.
  struct Item {
    std::string colour, label;
    bool dashed;
  };
  std::vector<Item> items = {{kStartColour, "start pose", false},
                             {kGoalColour, "goal pose", false},
                             {kPoseColour, "intermediate poses (faint)", false}};
  for (std::size_t a = 0; a < robot.numArms(); ++a) {
    items.push_back(
        {traceColour(a),
         "end-effector trace, arm " + std::to_string(a) + " (" + robot.arm(a).tipLink + ")", true});
  }
  if (o.slider) items.push_back({kCurrentColour, "slider pose", false});
  items.push_back({"#555", "scene primitives (outlines)", false});
  double lx = kGap, ly = svgHeight - kLegend + 18;
  os << "<g class=\"legend\">\n";
  for (const auto& it : items) {
    const double w = 34 + 6.5 * static_cast<double>(it.label.size());
    if (lx + w > svgWidth) {
      lx = kGap;
      ly += 18;
    }
    os << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << num(lx + 24)
       << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << it.colour << "\" stroke-width=\"3\""
       << (it.dashed ? " stroke-dasharray=\"4 2\"" : "") << "/>\n<text x=\"" << num(lx + 30)
       << "\" y=\"" << num(ly) << "\">" << escape(it.label) << "</text>\n";
    lx += w;
  }
  os << "</g>\n</svg>\n";

  if (o.slider) {
    os << "<p><input type=\"range\" id=\"frame\" min=\"0\" max=\"" << frames.size() - 1
       << "\" value=\"0\" step=\"1\" style=\"width:600px\"> <span id=\"frame-label\"></span></p>\n";
  }
  os << "<p>Robot <b>" << escape(robot.name()) << "</b>, " << robot.dof() << " joints, "
     << robot.numArms() << (robot.numArms() == 1 ? " arm" : " arms") << "; path of " << path.size()
     << " waypoints, joint-space length <b id=\"path-length\">" << num(length, 4) << "</b> rad; "
     << o.poses << " poses drawn; " << scene.primitives.size() << " scene primitives.</p>\n";
  os << "<table>\n<tr><th>joint</th><th>start</th><th>goal</th><th>min on path</th>"
     << "<th>max on path</th></tr>\n";
  for (std::size_t j = 0; j < robot.dof(); ++j) {
    double mn = path.front()[j], mx = mn;
    for (const auto& q : path) {
      mn = std::min(mn, q[j]);
      mx = std::max(mx, q[j]);
    }
    os << "<tr><td>" << escape(robot.jointNames()[j]) << "</td><td>" << num(path.front()[j], 4)
       << "</td><td>" << num(path.back()[j], 4) << "</td><td>" << num(mn, 4) << "</td><td>"
       << num(mx, 4) << "</td></tr>\n";
  }
  os << "</table>\n";

  if (o.slider) {
    os << "<script type=\"application/json\" id=\"path-data\">{\"panels\":[";
    for (std::size_t i = 0; i < panels.size(); ++i) {
      const auto& p = panels[i];
      os << (i ? "," : "") << "{\"id\":\"" << p.id << "\",\"u\":" << p.proj.u
         << ",\"v\":" << p.proj.v << ",\"x0\":" << num(p.x0, 3) << ",\"y0\":" << num(p.y0, 3)
         << ",\"minU\":" << num(p.minU, 5) << ",\"maxV\":" << num(p.maxV, 5)
         << ",\"scale\":" << num(scale, 5) << "}";
    }
    os << "],\"lengths\":[";
    for (std::size_t k = 0; k < frameLengths.size(); ++k) {
      os << (k ? "," : "") << num(frameLengths[k], 5);
    }
    os << "],\"frames\":[";
    for (std::size_t k = 0; k < frames.size(); ++k) {
      os << (k ? "," : "") << "[";
      for (std::size_t a = 0; a < frames[k].size(); ++a) {
        os << (a ? "," : "") << "[";
        for (std::size_t i = 0; i < frames[k][a].size(); ++i) {
          const auto& p = frames[k][a][i];
          os << (i ? "," : "") << "[" << num(p.x(), 4) << "," << num(p.y(), 4) << ","
             << num(p.z(), 4) << "]";
        }
        os << "]";
      }
      os << "]";
    }
    os << "]}</script>\n<script>" << view::kSliderScript << "</script>\n";
  }
  os << "</body>\n</html>\n";
  return os.str();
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
