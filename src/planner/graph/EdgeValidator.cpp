#include "graph/EdgeValidator.h"

#include <algorithm>
#include <cmath>

#include "jitstar/BatchValidity.h"

namespace jitstar::planner {

EdgeValidator::EdgeValidator(ompl::base::SpaceInformationPtr si, Graph& graph)
    : si_(std::move(si)), graph_(graph), scratch_(si_->allocState()) {}

EdgeValidator::~EdgeValidator() {
  si_->freeState(scratch_);
  for (ompl::base::State* s : group_) si_->freeState(s);
}

void EdgeValidator::clear() {
  records_.clear();
  counters_ = Counters{};
}

bool EdgeValidator::isValid(const ompl::base::State* s) {
  ++counters_.stateChecks;
  return si_->isValid(s);
}

double EdgeValidator::clearance(const ompl::base::State* s) {
  ++counters_.stateChecks;
  return si_->getStateValidityChecker()->clearance(s);
}

unsigned int EdgeValidator::segments(const ompl::base::State* a, const ompl::base::State* b) const {
  return std::max(1u, si_->getStateSpace()->validSegmentCount(a, b));
}

double EdgeValidator::segmentEffort(const ompl::base::State* a, const ompl::base::State* b) const {
  return static_cast<double>(segments(a, b) - 1);
}

bool EdgeValidator::checkPoint(const ompl::base::State* a, const ompl::base::State* b, double t) {
  si_->getStateSpace()->interpolate(a, b, t, scratch_);
  return isValid(scratch_);
}

bool EdgeValidator::checkPoints(const ompl::base::State* a, const ompl::base::State* b) {
  // The checker may be replaced between solves: look it up again only when it changed (a
  // cross-cast per edge check would cost the box problems' cheap checks a few percent).
  const ompl::base::StateValidityCheckerPtr& checker = si_->getStateValidityChecker();
  if (checker != checkerSeen_) {
    checkerSeen_ = checker;
    batch_ = dynamic_cast<const BatchValidityChecker*>(checker.get());
  }
  const BatchValidityChecker* batch = batch_;
  const std::size_t width = batch != nullptr ? batch->batchWidth() : 1;
  if (width <= 1) {
    for (const double t : ts_)
      if (!checkPoint(a, b, t)) return false;
    return true;
  }
  while (group_.size() < width) group_.push_back(si_->allocState());
  for (std::size_t i = 0; i < ts_.size(); i += width) {
    const std::size_t n = std::min(width, ts_.size() - i);
    for (std::size_t j = 0; j < n; ++j)
      si_->getStateSpace()->interpolate(a, b, ts_[i + j], group_[j]);
    counters_.stateChecks += n;
    if (!batch->allValid(group_.data(), n)) return false;
  }
  return true;
}

bool EdgeValidator::sparseValid(VertexId a, VertexId b, std::uint32_t level) {
  Record& r = records_[undirectedKey(a, b)];
  if (r.invalid) return false;
  if (r.valid || r.level >= level) return true;
  const auto* sa = graph_[std::min(a, b)].state;
  const auto* sb = graph_[std::max(a, b)].state;
  const std::uint64_t n = segments(sa, sb);
  const std::uint64_t m = static_cast<std::uint64_t>(level) + 1;
  if (m >= n) return fullValid(a, b);
  ++counters_.edgeChecks;
  const std::uint64_t previous = r.level + 1;
  ts_.clear();
  for (std::uint64_t i = 1; i < m; ++i) {
    if (r.level > 0 && (i * previous) % m == 0) continue;  // checked at the lower level
    ts_.push_back(static_cast<double>(i) / static_cast<double>(m));
  }
  if (!checkPoints(sa, sb)) {
    r.invalid = true;
    return false;
  }
  r.level = level;
  return true;
}

bool EdgeValidator::fullValid(VertexId a, VertexId b) {
  Record& r = records_[undirectedKey(a, b)];
  if (r.invalid) return false;
  if (r.valid) return true;
  ++counters_.edgeChecks;
  const auto* sa = graph_[std::min(a, b)].state;
  const auto* sb = graph_[std::max(a, b)].state;
  // Exactly the points of OMPL's discretisation (ceil(length / resolution) segments), so
  // that a path this planner returns passes any checker of the same resolution; a point
  // that coincides with one of the sparse check's points was checked already.
  const std::uint64_t m = r.level + 1;
  const std::uint64_t n = segments(sa, sb);
  std::uint64_t top = 1;
  while (top < n) top <<= 1;
  // Every index in (0, n) has one lowest set bit: visiting strides from coarse to fine
  // visits each interior point once, in bisection order.
  ts_.clear();
  for (std::uint64_t stride = top; stride >= 1; stride >>= 1) {
    for (std::uint64_t i = stride; i < n; i += 2 * stride) {
      if (r.level > 0 && (i * m) % n == 0) continue;
      ts_.push_back(static_cast<double>(i) / static_cast<double>(n));
    }
  }
  if (!checkPoints(sa, sb)) {
    r.invalid = true;
    return false;
  }
  r.valid = true;
  return true;
}

bool EdgeValidator::motionValid(const ompl::base::State* a, const ompl::base::State* b) {
  ++counters_.edgeChecks;
  const std::uint64_t n = segments(a, b);
  std::uint64_t top = 1;
  while (top < n) top <<= 1;
  ts_.clear();
  for (std::uint64_t stride = top; stride >= 1; stride >>= 1)
    for (std::uint64_t i = stride; i < n; i += 2 * stride)
      ts_.push_back(static_cast<double>(i) / static_cast<double>(n));
  return checkPoints(a, b);
}

bool EdgeValidator::sparseMotionValid(const ompl::base::State* a, const ompl::base::State* b,
                                      std::uint32_t level) {
  const std::uint64_t n = segments(a, b);
  const std::uint64_t m = static_cast<std::uint64_t>(level) + 1;
  if (m >= n) return motionValid(a, b);
  ++counters_.edgeChecks;
  ts_.clear();
  for (std::uint64_t i = 1; i < m; ++i)
    ts_.push_back(static_cast<double>(i) / static_cast<double>(m));
  return checkPoints(a, b);
}

void EdgeValidator::markSparse(VertexId a, VertexId b, std::uint32_t level) {
  Record& r = records_[undirectedKey(a, b)];
  if (!r.invalid && !r.valid) r.level = std::max(r.level, level);
}

double EdgeValidator::effort(VertexId a, VertexId b) const {
  auto it = records_.find(undirectedKey(a, b));
  const double total = segmentEffort(graph_[a].state, graph_[b].state);
  if (it == records_.end()) return total;
  if (it->second.invalid) return kInf;
  if (it->second.valid) return 0.0;
  return std::max(0.0, total - it->second.level);
}

bool EdgeValidator::knownInvalid(VertexId a, VertexId b) const {
  auto it = records_.find(undirectedKey(a, b));
  return it != records_.end() && it->second.invalid;
}

bool EdgeValidator::knownValid(VertexId a, VertexId b) const {
  auto it = records_.find(undirectedKey(a, b));
  return it != records_.end() && it->second.valid;
}

void EdgeValidator::markValid(VertexId a, VertexId b) {
  Record& r = records_[undirectedKey(a, b)];
  r.valid = true;
  r.invalid = false;
}

}  // namespace jitstar::planner
