// OMPL's state validity checker and motion validator on top of the CollisionChecker.
#include "jitstar/OmplCheckers.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "collision/FloatLanes.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/Scene.h"

namespace ob = ompl::base;

namespace jitstar {

namespace {

const double* values(const ob::State* s) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

double distance(const double* a, const double* b, std::size_t n) {
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}

void interpolate(const double* a, const double* b, std::size_t n, double t, double* out) {
  for (std::size_t i = 0; i < n; ++i) out[i] = a[i] + t * (b[i] - a[i]);
}

/** Within the joint limits (and not NaN), as CollisionChecker::isValid tests them. */
bool withinLimits(const RobotModel& robot, const double* q) {
  const auto& lo = robot.lowerLimits();
  const auto& hi = robot.upperLimits();
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (!(q[i] >= lo[i] && q[i] <= hi[i])) return false;
  }
  return true;
}

/** The points 1..length of a block, coarse to fine: its end, then the midpoints of ever
 *  smaller intervals (breadth first), each point once. */
void coarseToFine(std::size_t length, std::vector<std::size_t>& out) {
  out.clear();
  if (length == 0) return;
  out.push_back(length);
  std::vector<std::pair<std::size_t, std::size_t>> intervals;
  if (length > 1) intervals.emplace_back(0, length);
  for (std::size_t next = 0; next < intervals.size(); ++next) {
    const auto [lo, hi] = intervals[next];
    const std::size_t mid = (lo + hi) / 2;
    out.push_back(mid);
    if (mid - lo > 1) intervals.emplace_back(lo, mid);
    if (hi - mid > 1) intervals.emplace_back(mid, hi);
  }
}

}  // namespace

const char* motionCheckName(MotionCheckMode mode) {
  return mode == MotionCheckMode::Certified ? "certified" : "resolution";
}

MotionCheckMode parseMotionCheck(const std::string& name) {
  if (name == "certified") return MotionCheckMode::Certified;
  if (name == "resolution") return MotionCheckMode::Resolution;
  throw std::invalid_argument("motion check must be 'certified' or 'resolution' (got '" + name +
                              "')");
}

bool robotMotionValid(const CollisionChecker& checker, const MotionCheck& check, const double* a,
                      const double* b) {
  if (check.mode == MotionCheckMode::Certified) {
    return checker.motionCertified(a, b, check.certificate);
  }
  const std::size_t n = checker.robot().dof();
  if (!withinLimits(checker.robot(), b)) return false;
  const std::size_t steps = segmentSteps(distance(a, b, n), check.resolution);
  thread_local std::vector<double> q;
  q.resize(n);
  for (std::size_t s = 1; s <= steps; ++s) {
    interpolate(a, b, n, static_cast<double>(s) / static_cast<double>(steps), q.data());
    if (checker.inCollision(s == steps ? b : q.data())) return false;
  }
  return true;
}

MotionCheckOrder defaultMotionCheckOrder() {
  return collision::avx2LanesActive() ? MotionCheckOrder::Rake : MotionCheckOrder::Scalar;
}

std::size_t segmentSteps(double distance, double resolution) {
  const double steps = std::ceil(distance / resolution);
  return steps >= 1.0 ? static_cast<std::size_t>(steps) : 1;
}

RobotValidityChecker::RobotValidityChecker(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker)
    : ob::StateValidityChecker(si),
      checker_(std::move(checker)),
      batchWidth_(
          defaultMotionCheckOrder() == MotionCheckOrder::Rake ? CollisionChecker::laneWidth() : 1) {
}

bool RobotValidityChecker::isValid(const ob::State* state) const {
  return checker_->isValid(values(state));
}

bool RobotValidityChecker::allValid(const ob::State* const* states, std::size_t count) const {
  const RobotModel& robot = checker_->robot();
  const std::size_t n = robot.dof();
  thread_local std::vector<double> q;  // the checker may be shared by threads
  q.resize(count * n);
  for (std::size_t i = 0; i < count; ++i) {
    const double* v = values(states[i]);
    if (!withinLimits(robot, v)) return false;
    std::copy(v, v + n, q.begin() + static_cast<std::ptrdiff_t>(i * n));
  }
  return !checker_->anyInCollision(q.data(), count);
}

RobotMotionValidator::RobotMotionValidator(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker,
                                           double resolution, MotionCheckOrder order)
    : RobotMotionValidator(si, std::move(checker),
                           MotionCheck{MotionCheckMode::Resolution, resolution, {}}, order) {}

RobotMotionValidator::RobotMotionValidator(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker,
                                           const MotionCheck& check, MotionCheckOrder order)
    : ob::MotionValidator(si), checker_(std::move(checker)), check_(check), order_(order) {
  if (!(std::isfinite(check.resolution) && check.resolution > 0.0)) {
    throw SceneError("motion resolution must be a positive number of radians");
  }
  if (!(std::isfinite(check.certificate.minStep) && check.certificate.minStep > 0.0) ||
      check.certificate.maxEvaluations < 3) {
    throw SceneError(
        "motion certificate: the minimum step must be a positive number of radians and at "
        "least 3 evaluations allowed");
  }
}

void RobotMotionValidator::count(bool valid) const {
  // OMPL's counters are plain unsigned ints that its getters read; planners may call one
  // validator from several threads, so increment them atomically (GCC/Clang builtin).
  __atomic_fetch_add(valid ? &valid_ : &invalid_, 1u, __ATOMIC_RELAXED);
}

bool RobotMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const std::size_t n = checker_->robot().dof();
  const double* a = values(s1);
  const double* b = values(s2);
  const std::size_t steps = segmentSteps(distance(a, b, n), check_.resolution);
  const bool certified = check_.mode == MotionCheckMode::Certified;
  // Certified: the states at the resolution first, when asked, as a fast rejection.
  bool valid = true;
  if (!certified || check_.prefilter) {
    valid = order_ == MotionCheckOrder::Rake ? checkRake(a, b, steps) : checkScalar(a, b, steps);
  }
  if (valid && certified) valid = checker_->motionCertified(a, b, check_.certificate);
  count(valid);
  return valid;
}

bool RobotMotionValidator::checkScalar(const double* a, const double* b, std::size_t steps) const {
  if (!checker_->isValid(b)) return false;
  const std::size_t n = checker_->robot().dof();
  thread_local std::vector<double> q;
  q.resize(n);
  // Interior points coarse to fine: midpoints of ever smaller intervals (breadth first).
  thread_local std::queue<std::pair<std::size_t, std::size_t>> intervals;
  intervals = {};
  if (steps > 1) intervals.emplace(0, steps);
  while (!intervals.empty()) {
    const auto [lo, hi] = intervals.front();
    intervals.pop();
    const std::size_t mid = (lo + hi) / 2;
    interpolate(a, b, n, static_cast<double>(mid) / static_cast<double>(steps), q.data());
    if (checker_->inCollision(q.data())) return false;
    if (mid - lo > 1) intervals.emplace(lo, mid);
    if (hi - mid > 1) intervals.emplace(mid, hi);
  }
  return true;
}

bool RobotMotionValidator::checkRake(const double* a, const double* b, std::size_t steps) const {
  const std::size_t n = checker_->robot().dof();
  if (!withinLimits(checker_->robot(), b)) return false;
  const std::size_t lanes = CollisionChecker::laneWidth();
  // Lane j owns the points (j * steps / lanes, (j + 1) * steps / lanes] (blocks of two
  // lengths at most; empty when steps < lanes). Each round checks one point per lane:
  // first every block's end, then the blocks coarse to fine.
  const std::size_t shortBlock = steps / lanes, longBlock = (steps + lanes - 1) / lanes;
  thread_local std::vector<std::size_t> shortOrder, longOrder;
  coarseToFine(shortBlock, shortOrder);
  coarseToFine(longBlock, longOrder);
  thread_local std::vector<double> states;
  states.resize(longBlock * lanes * n);
  double* out = states.data();
  for (std::size_t round = 0; round < longBlock; ++round) {
    for (std::size_t j = 0; j < lanes; ++j) {
      const std::size_t begin = j * steps / lanes, length = (j + 1) * steps / lanes - begin;
      const auto& order = length == shortBlock ? shortOrder : longOrder;
      // Rounds beyond a short block repeat its last point; empty blocks check q2.
      const std::size_t point = length == 0 ? steps : begin + order[std::min(round, length - 1)];
      if (point == steps) {
        std::copy(b, b + n, out);
      } else {
        interpolate(a, b, n, static_cast<double>(point) / static_cast<double>(steps), out);
      }
      out += n;
    }
  }
  return !checker_->anyInCollision(states.data(), longBlock * lanes);
}

bool RobotMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
  const std::size_t n = checker_->robot().dof();
  const double* a = values(s1);
  const double* b = values(s2);
  const std::size_t steps = segmentSteps(distance(a, b, n), check_.resolution);
  const bool certified = check_.mode == MotionCheckMode::Certified;
  thread_local std::vector<double> q, from;
  q.resize(n);
  from.assign(a, a + n);
  for (std::size_t i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(steps);
    interpolate(a, b, n, t, q.data());
    const double* to = i == steps ? b : q.data();
    const bool ok = certified    ? checker_->motionCertified(from.data(), to, check_.certificate)
                    : i == steps ? checker_->isValid(b)
                                 : !checker_->inCollision(q.data());
    std::copy(q.begin(), q.end(), from.begin());
    if (!ok) {
      const double last = static_cast<double>(i - 1) / static_cast<double>(steps);
      if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, last, lastValid.first);
      lastValid.second = last;
      count(false);
      return false;
    }
  }
  count(true);
  return true;
}

}  // namespace jitstar
