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

/** shortcut_attempts of JITstar-fewShortcuts (the default before 1000). */
constexpr unsigned int kFewShortcutAttempts = 100;

/** A JIT* of the registry: the default planner with the row's parameters set on top. */
ob::PlannerPtr makeJit(const ob::SpaceInformationPtr& si, const PlannerVariant& row,
                       std::uint32_t seed) {
  auto p = std::make_shared<JITstar>(si, row.name);
  for (const std::string& text : row.params) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || !p->params().setParam(text.substr(0, eq), text.substr(eq + 1)))
      throw std::logic_error("planner table: '" + row.name + "' sets '" + text +
                             "', which is not a parameter of JITstar");
  }
  if (seed != 0) p->setSeed(seed);
  return p;
}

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

/** One row of the registry and how its planner is made (no factory: the OMPL in use lacks
 *  it). */
struct Entry {
  PlannerVariant row;
  Factory make;
  bool jit{false};  ///< made by makeJit from the row
};

/** The paper's rules where the default goes beyond them: no solution shortcutting, JIT
 *  Edge's forward walk before the first solution too, the motion-performance module from
 *  the first batch, one initial sparse check per reverse-search edge (as EIT*), a reverse
 *  search restarted at every batch, batches of one size, no patient expansion batches. */
std::vector<std::string> paperRules(std::vector<std::string> more = {}) {
  std::vector<std::string> p = {"shortcut_attempts=0",
                                "jit_edge_forward_before_solution=1",
                                "motion_performance_after_solution=0",
                                "initial_sparse_checks=1",
                                "resume_reverse_search=0",
                                "batch_size_before_solution=0",
                                "expansion_patience=0"};
  p.insert(p.end(), more.begin(), more.end());
  return p;
}

/** Without JIT Sample, and without expansion sampling, which is sampling where the search
 *  is stuck like JIT Sample: the ablations without JIT Sample (JITstar-noJIT is our EIT*)
 *  go without both. */
const std::vector<std::string> kNoJitSample = {"use_jit_sample=0", "expansion_fraction=0"};

/** A JIT* variant: the default planner with params on top, the motion-performance module
 *  with x*_goal and the limited refinement on robots, a variant of JITstar in reports. */
PlannerVariant jitRow(std::string name, std::vector<std::string> params, std::string ablationOf,
                      std::string rule, std::string description) {
  PlannerVariant v;
  v.name = std::move(name);
  v.builtOn = "JITstar";
  v.params = std::move(params);
  v.traits = {"JITstar", true, false};
  v.motionPerformance = true;
  v.goalOptimisation = true;
  v.refinement = PathRefinementPolicy::WorseThanEnds;
  v.ablationOf = std::move(ablationOf);
  v.ablatedRule = std::move(rule);
  v.description = std::move(description);
  return v;
}

/** An OMPL planner with PDT's parameters, a family of its own in reports. */
PlannerVariant omplRow(std::string name, std::string builtOn, std::string description) {
  PlannerVariant v;
  v.name = std::move(name);
  v.builtOn = std::move(builtOn);
  v.traits = {v.name, true, false};
  v.description = std::move(description);
  return v;
}

std::vector<Entry> makeTable() {
  std::vector<Entry> t;
  const auto add = [&t](PlannerVariant row, Factory make) -> PlannerVariant& {
    t.push_back({std::move(row), std::move(make)});
    return t.back().row;
  };
  const auto addJit = [&t](PlannerVariant row) -> PlannerVariant& {
    t.push_back({std::move(row), {}, true});
    return t.back().row;
  };
  // JIT* and its variants.
  {
    PlannerVariant& r = addJit(jitRow("JITstar", {}, "", "",
                                      "JIT* with JIT Edge, JIT Sample, expansion sampling and the "
                                      "additions beyond the paper (the default planner)"));
    r.traits.base = "JITstar";
    r.robotPresetOrder = 1;
  }
  {
    PlannerVariant& r = addJit(
        jitRow("JITstar-paper", paperRules(), "", "",
               "the paper's JIT*: no shortcutting, JIT Edge in both searches from the start, "
               "the module from the first batch and its refinement of every interior state"));
    r.paperFaithful = true;
    r.refinement = PathRefinementPolicy::AllInterior;
  }
  addJit(jitRow("JITstar-noShortcut", {"shortcut_attempts=0"}, "JITstar",
                "solution shortcutting (shortcut_attempts)",
                "JITstar without solution shortcutting"));
  {
    std::vector<std::string> p = paperRules({"use_jit_edge=0"});
    p.insert(p.end(), kNoJitSample.begin(), kNoJitSample.end());
    PlannerVariant& r =
        addJit(jitRow("JITstar-noJIT", p, "JITstar-paper", "JIT Edge and JIT Sample",
                      "the paper's JIT* with JIT Edge, JIT Sample and expansion sampling off (our "
                      "EIT*, a baseline of its own)"));
    r.traits.base = "JITstar-noJIT";
    r.motionPerformance = false;
    r.goalOptimisation = false;
    r.refinement = PathRefinementPolicy::None;
    r.paperFaithful = true;
    r.robotPresetOrder = 4;
  }
  addJit(jitRow("JITstar-edge", paperRules(kNoJitSample), "JITstar-paper", "JIT Sample",
                "the paper's JIT* with only JIT Edge"))
      .paperFaithful = true;
  addJit(jitRow("JITstar-sample", paperRules({"use_jit_edge=0"}), "JITstar-paper", "JIT Edge",
                "the paper's JIT* with only JIT Sample (and expansion sampling)"))
      .paperFaithful = true;
  {
    PlannerVariant& r =
        addJit(jitRow("JITstar-noMP", {}, "JITstar", "the motion-performance module",
                      "JITstar without the motion-performance module on robots"));
    r.motionPerformance = false;
    r.goalOptimisation = false;
    r.refinement = PathRefinementPolicy::None;
    r.sameOnAbstractAs = "JITstar";
    r.robotPresetOrder = 2;
  }
  addJit(jitRow("JITstar-mpFromStart", {"motion_performance_after_solution=0"}, "JITstar",
                "the module's hooks from the first batch after the first solution "
                "(motion_performance_after_solution)",
                "JITstar with the motion-performance module from the first batch, as in the paper"))
      .sameOnAbstractAs = "JITstar";
  addJit(jitRow("JITstar-reverseRestart", {"resume_reverse_search=0"}, "JITstar",
                "resume_reverse_search",
                "JITstar with EIT*'s reverse search restarted at every batch before the first "
                "solution"))
      .onlyWhenNamed = true;
  addJit(jitRow("JITstar-fixedBatch", {"batch_size_before_solution=0"}, "JITstar",
                "batch_size_before_solution", "JITstar with every batch of batch_size samples"))
      .onlyWhenNamed = true;
  addJit(jitRow("JITstar-noPartial", {"shortcut_partial=0"}, "JITstar", "shortcut_partial",
                "JITstar whose shortcut attempts are all full shortcuts and pulls"))
      .onlyWhenNamed = true;
  addJit(jitRow("JITstar-impatient", {"expansion_patience=0"}, "JITstar", "expansion_patience",
                "JITstar whose expansion batches all take few draws per sample"))
      .onlyWhenNamed = true;
  addJit(jitRow("JITstar-fewShortcuts",
                {"shortcut_attempts=" + std::to_string(kFewShortcutAttempts)}, "JITstar",
                "shortcut_attempts",
                "JITstar with 100 shortcut attempts per solution, candidate and batch (the default "
                "before 1000)"))
      .onlyWhenNamed = true;
  {
    PlannerVariant& r =
        addJit(jitRow("JITstar-refineAll", {}, "JITstar",
                      "the refinement's limit to states worse conditioned than the "
                      "path's ends",
                      "JITstar whose path refinement moves every interior state, as "
                      "in the paper"));
    r.refinement = PathRefinementPolicy::AllInterior;
    r.sameOnAbstractAs = "JITstar";
    r.onlyWhenNamed = true;
  }
  {
    PlannerVariant& r =
        addJit(jitRow("JITstar-noGoalOpt", {}, "JITstar", "x*_goal on pose-goal samples",
                      "JITstar with the motion-performance module but without x*_goal on pose-goal "
                      "samples"));
    r.goalOptimisation = false;
    r.sameOnAbstractAs = "JITstar";
    r.robotPresetOrder = 3;
    r.poseGoalPresetsOnly = true;
  }
  // OMPL's planners with PDT's parameters.
  {
    PlannerVariant& r =
        add(omplRow("RRTConnect", "RRTConnect",
                    "RRT-Connect, range the maximum edge length, its path simplified"),
            [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
              auto p = std::make_shared<og::RRTConnect>(si);
              p->setRange(maxEdgeLength(si));
              return p;
            });
    r.traits = {"RRTConnect", false, true};
    r.robotPresetOrder = 8;
  }
  {
    PlannerVariant& r = add(omplRow("RRTConnect-raw", "RRTConnect",
                                    "RRTConnect with its path reported as found (not simplified)"),
                            [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
                              auto p = std::make_shared<og::RRTConnect>(si);
                              p->setName("RRTConnect-raw");
                              p->setRange(maxEdgeLength(si));
                              return p;
                            });
    r.traits = {"RRTConnect", false, false};
    r.ablationOf = "RRTConnect";
    r.ablatedRule = "path simplification";
    r.onlyWhenNamed = true;
  }
  add(omplRow("RRTsharp", "RRTsharp", "RRT#: range, goal bias 0.05, sample rejection"),
      [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
        auto p = std::make_shared<og::RRTsharp>(si);
        p->setRange(maxEdgeLength(si));
        p->setGoalBias(0.05);
        p->setSampleRejection(true);
        return p;
      });
  add(omplRow("InformedRRTstar", "InformedRRTstar",
              "Informed RRT*: range, goal bias 0.05, rewire factor 1.001, r-disc"),
      [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
        auto p = std::make_shared<og::InformedRRTstar>(si);
        p->setRange(maxEdgeLength(si));
        p->setGoalBias(0.05);
        p->setRewireFactor(1.001);
        p->setKNearest(false);
        return p;
      });
  add(omplRow("BITstar", "BITstar",
              "BIT*: k-nearest, rewire factor 1.001, 100 samples per batch, pruning"),
      [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
        // OMPL reserves "BITstar" for the r-disc version; start with the k-nearest name.
        auto p = std::make_shared<og::BITstar>(si, "kBITstar");
        setBitParameters(*p);
        return p;
      })
      .robotPresetOrder = 7;
  add(omplRow("ABITstar", "ABITstar",
              "ABIT*: as BIT*, initial inflation 1e6, inflation parameter 10, truncation 5"),
      [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
        auto p = std::make_shared<og::ABITstar>(si, "kABITstar");
        setBitParameters(*p);
        p->setInitialInflationFactor(1e6);
        p->setInflationScalingParameter(10.0);
        p->setTruncationScalingParameter(5.0);
        return p;
      })
      .robotPresetOrder = 5;
  add(omplRow("AITstar", "AITstar", "AIT*: batch 100, rewire factor 1.001, k-nearest, pruning"),
      [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
        auto p = std::make_shared<og::AITstar>(si);
        p->setBatchSize(100);
        p->setRewireFactor(1.001);
        p->setUseKNearest(true);
        p->enablePruning(true);
        return p;
      })
      .robotPresetOrder = 6;
  {
    Factory make;
#ifdef JITSTAR_HAVE_EITSTAR
    make = [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
      auto p = std::make_shared<og::EITstar>(si);
      p->setBatchSize(100);
      p->setRadiusFactor(1.001);
      p->setUseKNearest(true);
      p->enablePruning(true);
      p->setInitialNumberOfSparseCollisionChecks(1);
      return p;
    };
#endif
    PlannerVariant& r =
        add(omplRow("EITstar", "EITstar",
                    "EIT*: batch 100, radius factor 1.001, k-nearest, pruning, 1 initial sparse "
                    "check"),
            std::move(make));
    r.needs = "OMPL >= 1.7";
    r.robotPresetOrder = 9;
  }
  {
    Factory make;
#ifdef JITSTAR_HAVE_BLITSTAR
    make = [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
      auto p = std::make_shared<og::BLITstar>(si);
      p->setBatchSize(100);
      p->setRewireFactor(1.001);
      p->setUseKNearest(true);
      p->enablePruning(true);
      return p;
    };
#endif
    add(omplRow("BLITstar", "BLITstar",
                "BLIT*: batch 100, rewire factor 1.001, k-nearest, pruning"),
        std::move(make))
        .needs = "OMPL >= 2.0";
  }
  {
    Factory make;
    Factory makeRaw;
#ifdef JITSTAR_HAVE_AORRTC
    make = [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
      auto p = std::make_shared<SafeAorrtc>(si);
      p->setRange(maxEdgeLength(si));
      return p;
    };
    makeRaw = [](const ob::SpaceInformationPtr& si, std::uint32_t) -> ob::PlannerPtr {
      auto p = std::make_shared<AorrtcWithoutSimplification>(si);
      p->setName("AORRTC-noSimplify");
      p->setRange(maxEdgeLength(si));
      return p;
    };
#endif
    add(omplRow("AORRTC", "AORRTC", "AORRTC: range the maximum edge length"), std::move(make))
        .needs = "OMPL >= 2.0";
    PlannerVariant& r = add(omplRow("AORRTC-noSimplify", "AORRTC",
                                    "AORRTC without its path simplification (every path kept as "
                                    "found)"),
                            std::move(makeRaw));
    r.traits = {"AORRTC", true, false};
    r.ablationOf = "AORRTC";
    r.ablatedRule = "path simplification";
    r.onlyWhenNamed = true;
    r.needs = "OMPL >= 2.0";
  }
  for (Entry& e : t) {
    if (!e.jit) continue;
    const PlannerVariant row = e.row;
    e.make = [row](const ob::SpaceInformationPtr& si, std::uint32_t seed) {
      return makeJit(si, row, seed);
    };
  }
  for (Entry& e : t) e.row.available = static_cast<bool>(e.make);
  return t;
}

const std::vector<Entry>& table() {
  static const std::vector<Entry> kTable = makeTable();
  return kTable;
}

}  // namespace

const std::vector<PlannerVariant>& plannerVariants() {
  static const std::vector<PlannerVariant> kRows = [] {
    std::vector<PlannerVariant> rows;
    for (const Entry& e : table()) rows.push_back(e.row);
    return rows;
  }();
  return kRows;
}

const PlannerVariant* findPlannerVariant(const std::string& name) {
  for (const PlannerVariant& v : plannerVariants()) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

const PlannerVariant& plannerVariant(const std::string& name) {
  if (const PlannerVariant* v = findPlannerVariant(name)) return *v;
  throw std::invalid_argument("unknown planner '" + name + "'");
}

PlannerTraits plannerTraits(const std::string& name) {
  if (const PlannerVariant* v = findPlannerVariant(name)) return v->traits;
  PlannerTraits own;
  own.base = name;
  return own;
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const Entry& e : table()) {
    if (e.row.available) names.push_back(e.row.name);
  }
  return names;
}

ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si, std::uint32_t seed) {
  for (const Entry& e : table()) {
    if (e.row.name == name && e.make) return e.make(si, seed);
  }
  std::string valid;
  for (const auto& n : plannerNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + name + "' (valid planners: " + valid + ")");
}

}  // namespace jitstar
