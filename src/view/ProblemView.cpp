// The view of an abstract problem in R^2 or R^3: bounds, boxes, the path and the
// planner's final trees, as data for the 3-D page.
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "jitstar/Files.h"
#include "jitstar/JITstar.h"
#include "jitstar/View.h"
#include "view/Geometry.h"
#include "view/Page.h"

namespace jitstar {

namespace {

using view::rounded;

std::vector<double> values(const ompl::base::State* s, unsigned dimension) {
  const double* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  return {v, v + dimension};
}

void checkPoint(const std::vector<double>& p, std::size_t dimension, const std::string& what) {
  if (p.size() != dimension) {
    throw ViewError("problem view: " + what + " has " + std::to_string(p.size()) +
                    " coordinates, the problem " + std::to_string(dimension));
  }
  for (const double x : p) {
    if (!std::isfinite(x)) throw ViewError("problem view: " + what + " has a non-finite value");
  }
}

nlohmann::json flatEdges(const std::vector<PlannerTrees::Edge>& edges, std::size_t dimension,
                         const char* tree) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (const auto& p : edges[i]) {
      checkPoint(p, dimension, std::string(tree) + " tree edge " + std::to_string(i));
      for (const double x : p) out.push_back(rounded(x));
    }
  }
  return out;
}

}  // namespace

PlannerTrees plannerTrees(const ompl::base::PlannerData& data) {
  PlannerTrees trees;
  const unsigned dimension = data.getSpaceInformation()->getStateDimension();
  std::vector<unsigned> targets;
  for (unsigned from = 0; from < data.numVertices(); ++from) {
    targets.clear();
    data.getEdges(from, targets);
    const auto& a = data.getVertex(from);
    for (const unsigned to : targets) {
      const auto& b = data.getVertex(to);
      const PlannerTrees::Edge edge{values(a.getState(), dimension),
                                    values(b.getState(), dimension)};
      // An edge between two copies of one state draws nothing (and would give the copy
      // two parents in a tree of points).
      if (edge[0] == edge[1]) continue;
      const auto* tagged = dynamic_cast<const JITstar::TreeEdge*>(&data.getEdge(from, to));
      if (tagged) {
        if (tagged->inForwardTree()) trees.forward.push_back(edge);
        if (tagged->inReverseTree()) trees.reverse.push_back(edge);
      } else if (a.getTag() == 1 && b.getTag() == 1) {
        trees.forward.push_back(edge);  // RRTConnect's start tree: parent -> child
      } else if (a.getTag() == 2 && b.getTag() == 2) {
        // Its goal tree, whose edges it stores child -> parent.
        trees.reverse.push_back({edge[1], edge[0]});
      } else if (a.getTag() == 1 && b.getTag() == 2) {
        // The edge joining its trees repeats one of their edges (its end in one tree is a
        // copy of a state of the other): in neither tree.
        continue;
      } else {
        trees.other.push_back(edge);
      }
    }
  }
  return trees;
}

bool problemViewSupports(std::size_t dimension) { return dimension == 2 || dimension == 3; }

std::string problemViewHtml(const Problem& problem, const std::vector<std::vector<double>>& path,
                            const PlannerTrees& trees, const ProblemViewOptions& o) {
  const std::size_t n = problem.dimension();
  if (!problemViewSupports(n)) {
    throw ViewError("problem view: the view shows problems in R^2 and R^3, not R^" +
                    std::to_string(n));
  }
  if (o.maxFrames < 2) throw ViewError("problem view: maxFrames must be at least 2");
  for (std::size_t i = 0; i < path.size(); ++i) {
    checkPoint(path[i], n, "waypoint " + std::to_string(i));
  }
  checkThreeModule();
  nlohmann::json data;
  data["kind"] = "problem";
  data["type"] = problem.type;
  data["dimension"] = n;
  nlohmann::json bounds = nlohmann::json::array();
  for (const auto& [lo, hi] : problem.bounds) bounds.push_back({rounded(lo), rounded(hi)});
  data["bounds"] = std::move(bounds);
  nlohmann::json boxes = nlohmann::json::array();
  const auto roundAll = [](const std::vector<double>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const double x : v) out.push_back(rounded(x));
    return out;
  };
  for (const auto& b : problem.boxes) {
    boxes.push_back({{"center", roundAll(b.center)}, {"widths", roundAll(b.widths)}});
  }
  data["boxes"] = std::move(boxes);
  data["start"] = roundAll(problem.start);
  data["goal"] = roundAll(problem.goal);
  nlohmann::json pathJson = nlohmann::json::array();
  for (const auto& p : path) pathJson.push_back(roundAll(p));
  data["path"] = std::move(pathJson);
  nlohmann::json frames = nlohmann::json::array(), lengths = nlohmann::json::array();
  double length = 0.0;
  if (!path.empty()) {
    std::vector<Eigen::VectorXd> waypoints;
    for (const auto& p : path) {
      waypoints.push_back(
          Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size())));
    }
    const view::ArcLengthPath arc(waypoints);
    length = arc.length();
    for (const double s : view::sampleLengths(arc, o.maxFrames)) {
      const Eigen::VectorXd q = arc.at(s);
      frames.push_back(roundAll(std::vector<double>(q.data(), q.data() + q.size())));
      lengths.push_back(rounded(s));
    }
  }
  data["frames"] = std::move(frames);
  data["lengths"] = std::move(lengths);
  data["forward"] = flatEdges(trees.forward, n, "forward");
  data["reverse"] = flatEdges(trees.reverse, n, "reverse");
  data["other"] = flatEdges(trees.other, n, "other");

  std::ostringstream panel;
  panel << "<p>Problem <b>" << view::escapeHtml(problem.type) << "</b> in R^" << n << ", "
        << problem.boxes.size() << " boxes; ";
  if (path.empty()) {
    panel << "no path";
  } else {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", length);
    panel << "path of " << path.size() << " waypoints, length <b id=\"path-length\">" << buf
          << "</b>";
  }
  panel << "; final trees: " << trees.forward.size() << " forward, " << trees.reverse.size()
        << " reverse";
  if (!trees.other.empty()) panel << ", " << trees.other.size() << " untagged";
  panel << " edges.</p>\n<ul class=\"legend\" id=\"legend\"></ul>\n";
  return view::pageHtml(o.title, data, panel.str());
}

void writeProblemView(const Problem& problem, const std::vector<std::vector<double>>& path,
                      const PlannerTrees& trees, const std::string& htmlFile,
                      const ProblemViewOptions& options) {
  if (htmlFile.empty()) throw ViewError("problem view: no output file name");
  const std::string html = problemViewHtml(problem, path, trees, options);
  try {
    writeFileAtomically(htmlFile, html);
  } catch (const FileError& e) {
    throw ViewError(std::string("problem view: ") + e.what());
  }
}

}  // namespace jitstar
