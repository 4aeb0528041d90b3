// OMPL's state validity checker and motion validator on top of the CollisionChecker.
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <queue>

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

}  // namespace

std::size_t segmentSteps(double distance, double resolution) {
  const double steps = std::ceil(distance / resolution);
  return steps >= 1.0 ? static_cast<std::size_t>(steps) : 1;
}

RobotValidityChecker::RobotValidityChecker(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker)
    : ob::StateValidityChecker(si), checker_(std::move(checker)) {}

bool RobotValidityChecker::isValid(const ob::State* state) const {
  return checker_->isValid(values(state));
}

RobotMotionValidator::RobotMotionValidator(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const CollisionChecker> checker,
                                           double resolution)
    : ob::MotionValidator(si), checker_(std::move(checker)), resolution_(resolution) {
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    throw SceneError("motion resolution must be a positive number of radians");
  }
}

bool RobotMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const std::size_t n = checker_->robot().dof();
  const double* a = values(s1);
  const double* b = values(s2);
  if (!checker_->isValid(b)) {
    ++invalid_;
    return false;
  }
  const std::size_t steps = segmentSteps(distance(a, b, n), resolution_);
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
    if (checker_->inCollision(q.data())) {
      ++invalid_;
      return false;
    }
    if (mid - lo > 1) intervals.emplace(lo, mid);
    if (hi - mid > 1) intervals.emplace(mid, hi);
  }
  ++valid_;
  return true;
}

bool RobotMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& lastValid) const {
  const std::size_t n = checker_->robot().dof();
  const double* a = values(s1);
  const double* b = values(s2);
  const std::size_t steps = segmentSteps(distance(a, b, n), resolution_);
  thread_local std::vector<double> q;
  q.resize(n);
  for (std::size_t i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(steps);
    interpolate(a, b, n, t, q.data());
    const bool ok = i == steps ? checker_->isValid(b) : !checker_->inCollision(q.data());
    if (!ok) {
      const double last = static_cast<double>(i - 1) / static_cast<double>(steps);
      if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, last, lastValid.first);
      lastValid.second = last;
      ++invalid_;
      return false;
    }
  }
  ++valid_;
  return true;
}

}  // namespace jitstar
