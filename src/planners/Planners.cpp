// The planner registry: JIT* variants and OMPL's baselines with PDT's default parameters
// (the values set below; docs/benchmarking.md describes the protocol).
#include "jitstar/Planners.h"

#include <ompl/config.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include "jitstar/JITstar.h"

// Planners of newer OMPL releases. The version test keeps Debian's 1.5.2 on the plain
// path; __has_include protects against a release that moved a header.
#if OMPL_VERSION_VALUE >= 1007000
#if __has_include(<ompl/geometric/planners/informedtrees/EITstar.h>)
#include <ompl/geometric/planners/informedtrees/EITstar.h>
#define JITSTAR_HAVE_EITSTAR 1
#endif
#endif
#if OMPL_VERSION_VALUE >= 2000000
#if __has_include(<ompl/geometric/planners/lazyinformedtrees/BLITstar.h>)
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#define JITSTAR_HAVE_BLITSTAR 1
#elif __has_include(<ompl/geometric/planners/informedtrees/BLITstar.h>)
#include <ompl/geometric/planners/informedtrees/BLITstar.h>
#define JITSTAR_HAVE_BLITSTAR 1
#endif
#if __has_include(<ompl/geometric/planners/rrt/AORRTC.h>)
#include <ompl/geometric/planners/rrt/AORRTC.h>
#define JITSTAR_HAVE_AORRTC 1
#endif
#endif

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace jitstar {
namespace {

/** The RRTs' maximum edge length in R^n. PDT uses 0.5 / 1.25 / 3.0 in R^4 / R^8 / R^16;
 *  other dimensions interpolate linearly in (log n, log length) between these points and
 *  extrapolate with the slope of the nearest segment (R^2: 0.2, R^32: 7.2 before the cap).
 *  The result is capped at the space's maximum extent, beyond which a range means nothing. */
double maxEdgeLength(const ob::SpaceInformationPtr& si) {
  const double n = static_cast<double>(si->getStateDimension());
  static const std::pair<double, double> kPoints[] = {{4.0, 0.5}, {8.0, 1.25}, {16.0, 3.0}};
  const auto segment = [&](const std::pair<double, double>& a, const std::pair<double, double>& b) {
    const double slope = std::log(b.second / a.second) / std::log(b.first / a.first);
    return a.second * std::pow(n / a.first, slope);
  };
  const double length =
      n <= kPoints[1].first ? segment(kPoints[0], kPoints[1]) : segment(kPoints[1], kPoints[2]);
  return std::min(length, si->getMaximumExtent());
}

/** What a JIT* variant of the registry turns off of the default planner. */
struct JitVariant {
  bool edge{true};       ///< JIT Edge
  bool sample{true};     ///< JIT Sample (and expansion sampling)
  bool shortcuts{true};  ///< solution shortcutting (beyond the paper)
  /** The paper's rules where the default goes beyond them: JIT Edge's forward walk
   *  before the first solution too, one initial sparse check per reverse-search edge, a
   *  reverse search restarted at every batch, batches of one size. */
  bool paperEdge{false};
  /** The motion-performance hooks from the first batch after the first solution (beyond
   *  the paper) rather than from the first batch. */
  bool motionPerformanceAfterSolution{true};
  /** The reverse search goes on across batches before the first solution (beyond EIT*). */
  bool resumeReverseSearch{true};
  /** Stalled batches start small and grow (beyond EIT*, whose batches all have one size). */
  bool stalledBatchSchedule{true};
  /** Partial shortcuts among the shortcut attempts (beyond the paper). */
  bool partialShortcuts{true};
  /** Patient expansion batches after expansion_patience stalled ones (beyond the paper). */
  bool patientExpansion{true};
  /** The default shortcut_attempts; else kFewShortcutAttempts (the default before it). */
  bool manyShortcutAttempts{true};
};

/** shortcut_attempts of JITstar-fewShortcuts. */
constexpr unsigned int kFewShortcutAttempts = 100;

ob::PlannerPtr makeJit(const ob::SpaceInformationPtr& si, const std::string& name,
                       std::uint32_t seed, JitVariant v = {}) {
  auto p = std::make_shared<JITstar>(si, name);
  p->setUseJitEdge(v.edge);
  p->setUseJitSample(v.sample);
  if (!v.shortcuts) p->setShortcutAttempts(0);
  if (!v.partialShortcuts) p->setShortcutPartialShare(0.0);
  if (v.shortcuts && !v.manyShortcutAttempts) p->setShortcutAttempts(kFewShortcutAttempts);
  p->setJitEdgeForwardBeforeSolution(v.paperEdge);
  p->setMotionPerformanceAfterSolution(v.motionPerformanceAfterSolution);
  // The paper's planner (and EIT*) check one point of each reverse-search edge first.
  if (v.paperEdge) p->setInitialSparseChecks(1);
  p->setResumeReverseSearch(v.resumeReverseSearch && !v.paperEdge);
  if (!v.stalledBatchSchedule || v.paperEdge) p->setBatchSizeBeforeSolution(0);
  if (!v.patientExpansion || v.paperEdge) p->setExpansionPatience(0);
  // Expansion sampling is sampling where the search is stuck, like JIT Sample: the
  // ablations without JIT Sample (JITstar-noJIT is our EIT*) go without it too.
  if (!v.sample) p->setExpansionFraction(0.0);
  if (seed != 0) p->setSeed(seed);
  return p;
}

/** The paper's JIT* with only some of its modules: no additions beyond the paper. */
JitVariant paperModules(bool edge, bool sample) { return {edge, sample, false, true, false}; }

void setBitParameters(og::BITstar& p) {
  p.setUseKNearest(true);
  p.setRewireFactor(1.001);
  p.setSamplesPerBatch(100);
  p.setPruning(true);
}

#ifdef JITSTAR_HAVE_AORRTC
/** OMPL 2.0.2's AORRTC builds its inner AOX RRT-Connect in setup(), but its destructor and
 *  clear() use it unconditionally: one destroyed or cleared before setup() crashes. The
 *  inner planner is made at construction (setup() replaces it as before). */
class SafeAorrtc : public og::AORRTC {
 public:
  explicit SafeAorrtc(const ob::SpaceInformationPtr& si) : og::AORRTC(si) {
    aox_planner = std::make_shared<og::AOXRRTConnect>(si);
  }
};

/** AORRTC without its path simplification, an ablation baseline: the same loop of
 *  cost-bounded AOX RRT-Connect searches (each restarted after a solution, or when the
 *  inner planner asks for it), every path kept as found. It measures how much of
 *  AORRTC's convergence comes from OMPL's PathSimplifier. */
class AorrtcWithoutSimplification : public SafeAorrtc {
 public:
  using SafeAorrtc::SafeAorrtc;
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    do {
      if (pdef_->hasExactSolution()) aox_planner->setPathCost(bestCost_.value());
      const ob::PlannerStatus status = aox_planner->solve(ptc);
      if (status == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE ||
          status == ob::PlannerStatus::INVALID_START || status == ob::PlannerStatus::INVALID_GOAL)
        return status;
      if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        ob::PathPtr path = aox_planner->getFoundPath();
        if (!path) path = pdef_->getSolutionPath();
        if (path && path->length() < bestCost_.value()) {
          bestPath_ = path;
          bestCost_ = ob::Cost(path->length());
          pdef_->addSolutionPath(bestPath_, false, 0.0, getName());
        }
        reset(true);
      } else if (aox_planner->internalResetCondition()) {
        reset(false);
      }
    } while (!ptc);
    return pdef_->hasExactSolution() ? ob::PlannerStatus::EXACT_SOLUTION
                                     : ob::PlannerStatus::TIMEOUT;
  }
};
#endif

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, std::uint32_t)>;

/** The default JIT* with one rule of JitVariant turned off, under its own name. */
std::pair<std::string, Factory> defaultJitWithout(const char* name, bool JitVariant::*rule) {
  return {name, [name, rule](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
            JitVariant v;
            v.*rule = false;
            return makeJit(si, name, seed, v);
          }};
}

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> kRegistry = {
      {"JITstar", [](const ob::SpaceInformationPtr& si,
                     std::uint32_t seed) { return makeJit(si, "JITstar", seed); }},
      // The paper's JIT*: no solution shortcutting, JIT Edge in both searches from the
      // start.
      {"JITstar-paper",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-paper", seed, paperModules(true, true));
       }},
      // The default JIT* without solution shortcutting (an ablation).
      {"JITstar-noShortcut",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-noShortcut", seed, {true, true, false, false});
       }},
      // The paper's ablations: our EIT* (no JIT module), JIT Edge only, JIT Sample only.
      {"JITstar-noJIT",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-noJIT", seed, paperModules(false, false));
       }},
      {"JITstar-edge",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-edge", seed, paperModules(true, false));
       }},
      {"JITstar-sample",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-sample", seed, paperModules(false, true));
       }},
      // JIT* without the motion-performance module: the same planner, which a robot
      // problem leaves unconfigured (on abstract problems identical to JITstar).
      {"JITstar-noMP", [](const ob::SpaceInformationPtr& si,
                          std::uint32_t seed) { return makeJit(si, "JITstar-noMP", seed); }},
      // The default JIT* with the motion-performance module from the first batch, as in the
      // paper (an ablation; on abstract problems identical to JITstar).
      defaultJitWithout("JITstar-mpFromStart", &JitVariant::motionPerformanceAfterSolution),
      // The default JIT* with EIT*'s reverse search restarted at every batch before the
      // first solution (an ablation of resume_reverse_search).
      defaultJitWithout("JITstar-reverseRestart", &JitVariant::resumeReverseSearch),
      // The default JIT* with every batch of batch_size samples (an ablation of
      // batch_size_before_solution).
      defaultJitWithout("JITstar-fixedBatch", &JitVariant::stalledBatchSchedule),
      // The default JIT* whose shortcut attempts are all full shortcuts and pulls (an
      // ablation of shortcut_partial).
      defaultJitWithout("JITstar-noPartial", &JitVariant::partialShortcuts),
      // The default JIT* whose expansion batches all take few draws per sample (an
      // ablation of expansion_patience).
      defaultJitWithout("JITstar-impatient", &JitVariant::patientExpansion),
      // The default JIT* with 100 shortcut attempts per solution, candidate and batch
      // rather than 1000 (an ablation of shortcut_attempts).
      defaultJitWithout("JITstar-fewShortcuts", &JitVariant::manyShortcutAttempts),
      // JIT* whose path refinement moves every interior state, as in the paper (an
      // ablation of the refinement's limit; on abstract problems identical to JITstar).
      {"JITstar-refineAll",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-refineAll", seed);
       }},
      // JIT* with the motion-performance module but without x*_goal on pose-goal
      // samples (an ablation; on abstract problems identical to JITstar).
      {"JITstar-noGoalOpt",
       [](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
         return makeJit(si, "JITstar-noGoalOpt", seed);
       }},
      {"RRTConnect",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::RRTConnect>(si);
         p->setRange(maxEdgeLength(si));
         return p;
       }},
      // RRT-Connect whose paths are reported as found (plannerTraits: not simplified).
      {"RRTConnect-raw",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::RRTConnect>(si);
         p->setName("RRTConnect-raw");
         p->setRange(maxEdgeLength(si));
         return p;
       }},
      {"RRTsharp",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::RRTsharp>(si);
         p->setRange(maxEdgeLength(si));
         p->setGoalBias(0.05);
         p->setSampleRejection(true);
         return p;
       }},
      {"InformedRRTstar",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::InformedRRTstar>(si);
         p->setRange(maxEdgeLength(si));
         p->setGoalBias(0.05);
         p->setRewireFactor(1.001);
         p->setKNearest(false);
         return p;
       }},
      {"BITstar",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         // OMPL reserves "BITstar" for the r-disc version; start with the k-nearest name.
         auto p = std::make_shared<og::BITstar>(si, "kBITstar");
         setBitParameters(*p);
         return p;
       }},
      {"ABITstar",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::ABITstar>(si, "kABITstar");
         setBitParameters(*p);
         p->setInitialInflationFactor(1e6);
         p->setInflationScalingParameter(10.0);
         p->setTruncationScalingParameter(5.0);
         return p;
       }},
      {"AITstar",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::AITstar>(si);
         p->setBatchSize(100);
         p->setRewireFactor(1.001);
         p->setUseKNearest(true);
         p->enablePruning(true);
         return p;
       }},
#ifdef JITSTAR_HAVE_EITSTAR
      {"EITstar",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::EITstar>(si);
         p->setBatchSize(100);
         p->setRadiusFactor(1.001);
         p->setUseKNearest(true);
         p->enablePruning(true);
         p->setInitialNumberOfSparseCollisionChecks(1);
         return p;
       }},
#endif
#ifdef JITSTAR_HAVE_BLITSTAR
      {"BLITstar",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<og::BLITstar>(si);
         p->setBatchSize(100);
         p->setRewireFactor(1.001);
         p->setUseKNearest(true);
         p->enablePruning(true);
         return p;
       }},
#endif
#ifdef JITSTAR_HAVE_AORRTC
      {"AORRTC",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<SafeAorrtc>(si);
         p->setRange(maxEdgeLength(si));
         return p;
       }},
      {"AORRTC-noSimplify",
       [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
         auto p = std::make_shared<AorrtcWithoutSimplification>(si);
         p->setName("AORRTC-noSimplify");
         p->setRange(maxEdgeLength(si));
         return p;
       }},
#endif
  };
  return kRegistry;
}

/** The traits of the registry's planners that are not optimising planners of their own
 *  base (every other planner of the registry is one). */
const std::vector<std::pair<std::string, PlannerTraits>>& declaredTraits() {
  static const std::vector<std::pair<std::string, PlannerTraits>> kTraits = [] {
    std::vector<std::pair<std::string, PlannerTraits>> t;
    // JIT*'s ablations and options (JITstar-noJIT, our EIT*, is a baseline of its own).
    for (const char* variant :
         {"JITstar-paper", "JITstar-noShortcut", "JITstar-edge", "JITstar-sample", "JITstar-noMP",
          "JITstar-mpFromStart", "JITstar-reverseRestart", "JITstar-fixedBatch",
          "JITstar-noPartial", "JITstar-impatient", "JITstar-fewShortcuts", "JITstar-refineAll",
          "JITstar-noGoalOpt"}) {
      t.push_back({variant, {"JITstar", true, false}});
    }
    t.push_back({"RRTConnect", {"RRTConnect", false, true}});
    t.push_back({"RRTConnect-raw", {"RRTConnect", false, false}});
    t.push_back({"AORRTC-noSimplify", {"AORRTC", true, false}});
    return t;
  }();
  return kTraits;
}

}  // namespace

PlannerTraits plannerTraits(const std::string& name) {
  for (const auto& [entry, traits] : declaredTraits()) {
    if (entry == name) return traits;
  }
  PlannerTraits own;
  own.base = name;
  return own;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) {
  for (const auto& [entryName, factory] : registry()) {
    if (entryName == name) return factory(si, seed);
  }
  std::string valid;
  for (const auto& entry : registry()) valid += (valid.empty() ? "" : ", ") + entry.first;
  throw std::invalid_argument("unknown planner '" + name + "' (valid planners: " + valid + ")");
}

}  // namespace jitstar
