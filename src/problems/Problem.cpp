// Problem validation, the point validity test, and the PDT problem generators.
#include "jitstar/Problem.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "jitstar/Files.h"

namespace jitstar {
namespace {

constexpr std::size_t kPdtUniformBoxes = 35;
constexpr std::size_t kStraddlingBoxes = 15;
constexpr double kMinBoxWidth = 0.1;
constexpr double kMaxBoxWidth = 0.2;
constexpr double kStraddleOffset = 0.05;
constexpr int kMaxRedraws = 1000000;

/** The shortest text that reads back as v: exact, and 0.1 stays "0.1". */
std::string str(double v) {
  std::string text;
  for (int precision = 1; precision <= 17; ++precision) {
    std::ostringstream os;
    os.precision(precision);
    os << v;
    text = os.str();
    if (std::strtod(text.c_str(), nullptr) == v) break;
  }
  return text;
}

std::string indexed(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

/** Uniform in [0, 1) from the top 53 bits of one raw draw: the same on every platform
 *  (std::uniform_real_distribution is implementation-defined). */
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * unit(rng); }

/** Closed box: the boundary belongs to the obstacle. Shared by every validity test so
 *  that all of them agree bit for bit. */
bool boxContains(const Box& b, const double* x) {
  for (std::size_t d = 0; d < b.center.size(); ++d) {
    const double half = 0.5 * b.widths[d];
    if (x[d] < b.center[d] - half || x[d] > b.center[d] + half) return false;
  }
  return true;
}

bool containsStartOrGoal(const Box& b, const Problem& p) {
  return boxContains(b, p.start.data()) || boxContains(b, p.goal.data());
}

void checkDimension(std::size_t dimension) {
  if (dimension < 2 || dimension > kMaxProblemDimension) {
    throw ProblemError("dimension must be between 2 and " + std::to_string(kMaxProblemDimension) +
                       " (got " + std::to_string(dimension) + ")");
  }
}

std::vector<std::pair<double, double>> unitCube(std::size_t n) {
  return std::vector<std::pair<double, double>>(n, {-0.5, 0.5});
}

void checkVector(const std::vector<double>& v, const std::string& name, std::size_t n) {
  if (v.size() != n) {
    throw ProblemError(name + ": has " + std::to_string(v.size()) + " coordinates, expected " +
                       std::to_string(n) + " (the dimension of bounds)");
  }
  for (std::size_t d = 0; d < n; ++d) {
    if (!std::isfinite(v[d])) throw ProblemError(indexed(name, d) + ": must be a finite number");
  }
}

void checkPoint(const Problem& p, const std::vector<double>& x, const std::string& name) {
  checkVector(x, name, p.dimension());
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (x[d] < p.bounds[d].first || x[d] > p.bounds[d].second) {
      throw ProblemError(indexed(name, d) + " = " + str(x[d]) + " is outside bounds[" +
                         std::to_string(d) + "] = [" + str(p.bounds[d].first) + ", " +
                         str(p.bounds[d].second) + "]");
    }
  }
  for (std::size_t k = 0; k < p.boxes.size(); ++k) {
    if (boxContains(p.boxes[k], x.data())) {
      throw ProblemError(name + ": lies inside obstacle boxes[" + std::to_string(k) + "]");
    }
  }
}

}  // namespace

void Problem::validate() const {
  if (type != "np" && type != "rr" && type != "rr-pdt" && type != "custom") {
    throw ProblemError("type: unknown problem type '" + printable(type) +
                       "' (valid types: np, rr, rr-pdt, custom)");
  }
  const std::size_t n = dimension();
  if (n < 2 || n > kMaxProblemDimension) {
    throw ProblemError("bounds: the dimension must be between 2 and " +
                       std::to_string(kMaxProblemDimension) + " (got " + std::to_string(n) + ")");
  }
  for (std::size_t d = 0; d < n; ++d) {
    const auto& [lo, hi] = bounds[d];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      throw ProblemError(indexed("bounds", d) + ": bounds must be finite numbers");
    }
    if (!(lo < hi)) {
      throw ProblemError(indexed("bounds", d) + ": lower bound " + str(lo) +
                         " must be below upper bound " + str(hi));
    }
    // Beyond these the width overflows or is denormal, and OMPL's extent, sampling and
    // resolution degenerate (a timeout with no samples, or an OMPL error).
    if (std::abs(lo) > kMaxBoundMagnitude || std::abs(hi) > kMaxBoundMagnitude) {
      throw ProblemError(indexed("bounds", d) + ": [" + str(lo) + ", " + str(hi) +
                         "] exceeds the limit: every bound must be within +-" +
                         str(kMaxBoundMagnitude));
    }
    if (!(hi - lo >= kMinBoundWidth)) {
      throw ProblemError(indexed("bounds", d) + ": the width " + str(hi - lo) +
                         " is below the limit " + str(kMinBoundWidth));
    }
  }
  // OMPL refuses fractions below machine epsilon or near 1; below 1e-7 one edge check
  // across the space takes more than 10^7 state checks (PDT uses 5e-6).
  if (!std::isfinite(resolution) || !(resolution >= 1e-7) || resolution > 0.5) {
    throw ProblemError(
        "resolution: must be in [1e-7, 0.5], a fraction of the space's extent (got " +
        str(resolution) + ")");
  }
  if (optimalCost && (!std::isfinite(*optimalCost) || *optimalCost < 0.0)) {
    throw ProblemError("optimal_cost: must be a finite non-negative number (got " +
                       str(*optimalCost) + ")");
  }
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const std::string name = indexed("boxes", k);
    checkVector(boxes[k].center, name + ".center", n);
    checkVector(boxes[k].widths, name + ".widths", n);
    for (std::size_t d = 0; d < n; ++d) {
      if (!(boxes[k].widths[d] > 0.0)) {
        throw ProblemError(name + ".widths[" + std::to_string(d) + "]: must be positive (got " +
                           str(boxes[k].widths[d]) + ")");
      }
    }
  }
  checkPoint(*this, start, "start");
  checkPoint(*this, goal, "goal");
}

bool Problem::isValid(const double* x) const {
  for (std::size_t d = 0; d < bounds.size(); ++d) {
    if (!(x[d] >= bounds[d].first && x[d] <= bounds[d].second)) return false;  // also NaN
  }
  for (const Box& b : boxes) {
    if (boxContains(b, x)) return false;
  }
  return true;
}

Problem makeNarrowPassage(std::size_t dimension) {
  checkDimension(dimension);
  const std::size_t n = dimension;
  Problem p;
  p.type = "np";
  p.bounds = unitCube(n);
  p.start.assign(n, 0.0);
  p.goal.assign(n, 0.0);
  p.start[0] = -0.2;
  p.goal[0] = 0.2;
  // The wall x in [-0.1, 0.1] blocks y in [-0.5, 0.05] and [0.15, 0.5] and spans every
  // other dimension fully.
  auto wall = [n](double yLo, double yHi) {
    Box b;
    b.center.assign(n, 0.0);
    b.widths.assign(n, 1.0);
    b.center[0] = 0.0;
    b.widths[0] = 0.2;
    b.center[1] = 0.5 * (yLo + yHi);
    b.widths[1] = yHi - yLo;
    return b;
  };
  p.boxes.push_back(wall(-0.5, 0.05));
  p.boxes.push_back(wall(0.15, 0.5));
  p.resolution = 5e-6;
  p.optimalCost = 0.2 + 2.0 * std::sqrt(0.1 * 0.1 + 0.05 * 0.05);
  p.validate();
  return p;
}

Problem makeRandomRectangles(std::size_t dimension, std::uint64_t seed, bool pdtOnly) {
  checkDimension(dimension);
  const std::size_t n = dimension;
  Problem p;
  p.type = pdtOnly ? "rr-pdt" : "rr";
  p.seed = seed;
  p.bounds = unitCube(n);
  p.start.assign(n, -0.1);
  p.goal.assign(n, 0.4);
  p.resolution = 5e-6;

  // Draw order (part of the problem definition, keep it stable): per box, the n centre
  // coordinates, then the n widths; a box containing start or goal is redrawn whole.
  std::mt19937_64 rng(seed);
  auto drawUntilFree = [&](auto drawCenter) {
    for (int attempt = 0; attempt < kMaxRedraws; ++attempt) {
      Box b;
      b.center = drawCenter();
      b.widths.resize(n);
      for (double& w : b.widths) w = uniform(rng, kMinBoxWidth, kMaxBoxWidth);
      if (!containsStartOrGoal(b, p)) return b;
    }
    throw ProblemError("random rectangles: could not place a box clear of start and goal");
  };

  for (std::size_t k = 0; k < kPdtUniformBoxes; ++k) {
    p.boxes.push_back(drawUntilFree([&] {
      std::vector<double> c(n);
      for (std::size_t d = 0; d < n; ++d)
        c[d] = uniform(rng, p.bounds[d].first, p.bounds[d].second);
      return c;
    }));
  }
  if (!pdtOnly) {
    // Boxes straddling the start-goal segment: s, then the n offsets, then the widths.
    for (std::size_t k = 0; k < kStraddlingBoxes; ++k) {
      p.boxes.push_back(drawUntilFree([&] {
        const double s = unit(rng);
        std::vector<double> c(n);
        for (std::size_t d = 0; d < n; ++d) {
          c[d] = p.start[d] + s * (p.goal[d] - p.start[d]) +
                 uniform(rng, -kStraddleOffset, kStraddleOffset);
        }
        return c;
      }));
    }
  }
  p.validate();
  return p;
}

Problem makeProblem(const std::string& type, std::size_t dimension, std::uint64_t seed) {
  if (type == "np") return makeNarrowPassage(dimension);
  if (type == "rr") return makeRandomRectangles(dimension, seed, false);
  if (type == "rr-pdt") return makeRandomRectangles(dimension, seed, true);
  throw ProblemError("unknown problem type '" + type + "' (valid types: np, rr, rr-pdt)");
}

}  // namespace jitstar
