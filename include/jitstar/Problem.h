// Abstract benchmark problems (PDT's narrow passage and random rectangles) in R^n,
// their JSON files, and the OMPL setup that plans on them.
#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jitstar {

/** Thrown for any malformed or inconsistent problem; what() names the problem. */
class ProblemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** The largest dimension of a problem, generated or read from a file: beyond it setup
 *  alone (OMPL's state space, the boxes) outruns any planning budget. */
constexpr std::size_t kMaxProblemDimension = 1000;
/** Problem files are read only up to this size (64 MiB; R^1000 with 50 boxes is 2 MB). */
constexpr std::size_t kMaxProblemFileBytes = std::size_t{64} << 20;
/** Bounds: every coordinate within +-kMaxBoundMagnitude and every width hi - lo at least
 *  kMinBoundWidth, so that widths, extents and OMPL's sampling stay finite, normal
 *  numbers. */
constexpr double kMaxBoundMagnitude = 1e9;
constexpr double kMinBoundWidth = 1e-9;

/** An axis-aligned box obstacle. */
struct Box {
  std::vector<double> center;
  std::vector<double> widths;  ///< full side lengths
};

/** A problem in R^n: bounds, start, goal, box obstacles, collision resolution. */
struct Problem {
  std::string type{"custom"};         ///< "np", "rr", "rr-pdt" or "custom" (nothing else)
  std::optional<std::uint64_t> seed;  ///< the generator's seed, for generated problems
  std::vector<std::pair<double, double>> bounds;
  std::vector<double> start;
  std::vector<double> goal;
  std::vector<Box> boxes;
  double resolution{5e-6};            ///< OMPL's state validity checking resolution (fraction)
  std::optional<double> optimalCost;  ///< known optimum, if any (NP: 0.423607)

  std::size_t dimension() const { return bounds.size(); }
  /** Throws ProblemError naming the first thing that is wrong (type, dimensions, NaN,
   *  bounds beyond the limits above, non-positive widths, resolution outside
   *  [1e-7, 0.5], start/goal out of bounds or inside an obstacle). */
  void validate() const;
  /** True when the point is inside the bounds and outside every box. */
  bool isValid(const double* x) const;
};

/** PDT's narrow passage in R^n (n >= 2). */
Problem makeNarrowPassage(std::size_t dimension);
/** Random rectangles in R^n from a seed: PDT's 35 uniform boxes, plus (unless pdtOnly)
 *  15 boxes straddling the start-goal segment. */
Problem makeRandomRectangles(std::size_t dimension, std::uint64_t seed, bool pdtOnly = false);
/** Generates by type name: "np", "rr", "rr-pdt". Throws ProblemError for others. */
Problem makeProblem(const std::string& type, std::size_t dimension, std::uint64_t seed);

nlohmann::json toJson(const Problem& p);
/** Parses and validates; throws ProblemError with the field at fault. */
Problem problemFromJson(const nlohmann::json& j);
/** Reads a regular file of at most kMaxProblemFileBytes; throws ProblemError. */
Problem loadProblem(const std::string& path);
/** Writes the problem file atomically (jitstar/Files.h: writeFileAtomically). */
void saveProblem(const Problem& p, const std::string& path);
/** toJson with the fields in the documented order (type, seed, bounds, start, goal,
 *  boxes, resolution, optimal_cost). */
nlohmann::ordered_json toOrderedJson(const Problem& p);
/** JSON text for files: objects one field per line, arrays of arrays or objects one
 *  element per line, and everything below that compact (a box, a waypoint per line). */
std::string formatJson(const nlohmann::ordered_json& j);

/** OMPL objects for planning on a problem: a RealVectorStateSpace with its bounds, a
 *  box validity checker, the resolution, start and goal, path-length objective. */
struct ProblemSetup {
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
};
ProblemSetup makeSetup(const Problem& p);

/** Independent re-validation of a path (no OMPL motion validator involved). */
struct PathCheck {
  bool valid{false};
  std::string reason;  ///< empty when valid
  double length{0.0};
};
/** Checks that the path starts at the start and ends at the goal (within tol), every
 *  waypoint is in bounds, every segment misses every (closed) box exactly (segment
 *  against box, no discretisation: a coarse resolution cannot hide a crossing), and the
 *  length is not below the problem's known optimum (which no valid path can beat). */
PathCheck validatePath(const Problem& p, const std::vector<std::vector<double>>& path,
                       double tol = 1e-9);

}  // namespace jitstar
