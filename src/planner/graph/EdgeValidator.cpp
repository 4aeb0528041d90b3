#include "graph/EdgeValidator.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "jitstar/BatchValidity.h"
#include "jitstar/MotionCertification.h"

namespace jitstar::planner::graph {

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

const BatchValidityChecker* EdgeValidator::batchChecker() {
  // The checker may be replaced between solves: look it up again only when it changed (a
  // cross-cast per edge check would cost the box problems' cheap checks a few percent).
  const ompl::base::StateValidityCheckerPtr& checker = si_->getStateValidityChecker();
  if (checker != checkerSeen_) {
    checkerSeen_ = checker;
    batch_ = dynamic_cast<const BatchValidityChecker*>(checker.get());
  }
  return batch_;
}

bool EdgeValidator::certified() {
  const ompl::base::MotionValidatorPtr& mv = si_->getMotionValidator();
  if (mv != motionSeen_) {
    motionSeen_ = mv;
    certifier_ = dynamic_cast<const CertifyingMotionValidator*>(mv.get());
  }
  return certifier_ != nullptr && certifier_->certifiesMotions();
}

bool EdgeValidator::certifiedMotion(const ompl::base::State* a, const ompl::base::State* b) {
  ++counters_.edgeChecks;
  return si_->checkMotion(a, b);
}

template <typename Generate>
bool EdgeValidator::checkGenerated(const ompl::base::State* a, const ompl::base::State* b,
                                   Generate&& generate) {
  const BatchValidityChecker* batch = batchChecker();
  const std::size_t width = batch != nullptr ? batch->batchWidth() : 1;
  if (width <= 1) return generate([&](double t) { return checkPoint(a, b, t); });
  while (group_.size() < width) group_.push_back(si_->allocState());
  std::size_t filled = 0;
  const auto flush = [&] {
    counters_.stateChecks += filled;
    const bool valid = batch->allValid(group_.data(), filled);
    filled = 0;
    return valid;
  };
  const bool complete = generate([&](double t) {
    si_->getStateSpace()->interpolate(a, b, t, group_[filled++]);
    return filled < width || flush();
  });
  if (!complete) return false;
  return filled == 0 || flush();
}

bool EdgeValidator::checkPoints(const ompl::base::State* a, const ompl::base::State* b) {
  return checkGenerated(a, b, [this](auto&& emit) {
    for (const double t : ts_)
      if (!emit(t)) return false;
    return true;
  });
}

namespace {
/** The interior points i / n, 0 < i < n, in bisection order (every index has one lowest
 *  set bit: strides from coarse to fine visit each once), except the multiples of skip
 *  (0: none). */
template <typename Emit>
bool bisectionPoints(std::uint64_t n, std::uint64_t skip, Emit&& emit) {
  std::uint64_t top = 1;
  while (top < n) top <<= 1;
  for (std::uint64_t stride = top; stride >= 1; stride >>= 1) {
    const std::uint64_t step = 2 * stride;
    // i mod skip, kept by addition: no division per point.
    std::uint64_t rest = skip > 0 ? stride % skip : 1;
    const std::uint64_t stepRest = skip > 0 ? step % skip : 0;
    for (std::uint64_t i = stride; i < n; i += step) {
      if (skip == 0 || rest != 0) {
        if (!emit(static_cast<double>(i) / static_cast<double>(n))) return false;
      }
      if (skip > 0) {
        rest += stepRest;
        if (rest >= skip) rest -= skip;
      }
    }
  }
  return true;
}
}  // namespace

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
  const auto* sa = graph_[std::min(a, b)].state;
  const auto* sb = graph_[std::max(a, b)].state;
  if (certified()) {
    (certifiedMotion(sa, sb) ? r.valid : r.invalid) = true;
    return r.valid;
  }
  ++counters_.edgeChecks;
  // Exactly the points of OMPL's discretisation (ceil(length / resolution) segments), so
  // that a path this planner returns passes any checker of the same resolution; a point
  // that coincides with one of the sparse check's points was checked already.
  const std::uint64_t m = r.level + 1;
  const std::uint64_t n = segments(sa, sb);
  // A point i / n coincides with a sparse one (a multiple of 1 / m) iff n | i m, i.e. iff
  // i is a multiple of n / gcd(n, m).
  const std::uint64_t skip = r.level > 0 ? n / std::gcd(n, m) : 0;
  if (!checkGenerated(sa, sb, [n, skip](auto&& emit) { return bisectionPoints(n, skip, emit); })) {
    r.invalid = true;
    return false;
  }
  r.valid = true;
  return true;
}

bool EdgeValidator::motionValid(const ompl::base::State* a, const ompl::base::State* b) {
  if (certified()) return certifiedMotion(a, b);
  ++counters_.edgeChecks;
  const std::uint64_t n = segments(a, b);
  return checkGenerated(a, b, [n](auto&& emit) { return bisectionPoints(n, 0, emit); });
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

}  // namespace jitstar::planner::graph
