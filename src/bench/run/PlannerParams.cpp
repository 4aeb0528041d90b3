// Planner parameters given by name and text (see include/jitstar/Run.h): each value is
// read strictly by the parameter's kind and valid values (plannerParamSpecs) and set as
// its canonical text, so that OMPL reads what was checked.
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "jitstar/Files.h"
#include "jitstar/ParamSpec.h"
#include "jitstar/Planners.h"
#include "jitstar/Run.h"

namespace ob = ompl::base;

namespace jitstar::bench {

void setPlannerParams(ob::Planner& planner, const std::string& name, const PlannerParams& params) {
  auto& set = planner.params();
  const auto valid = [&set] {
    std::vector<std::string> names;
    set.getParamNames(names);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return list.empty() ? std::string("it has none") : "valid parameters: " + list;
  };
  const std::vector<ParamSpec> specs = plannerParamSpecs(planner);
  // Every value is checked before any is set: a refused one leaves the planner as it was.
  PlannerParams canonical;
  for (const auto& [key, value] : params) {
    // A run's seed is its own setting (recorded with it); as a parameter it would change
    // the run while the record kept the other seed.
    if (key == "seed") {
      throw BenchError("planner " + name +
                       ": 'seed' is not a planner parameter here; give it as the run's seed "
                       "(--seed, a bench config's \"seed\", Python's seed=), which the record "
                       "keeps");
    }
    if (!set.hasParam(key)) {
      throw BenchError("planner " + name + " has no parameter '" + printable(key) + "' (" +
                       valid() + ")");
    }
    const std::string& wanted = key;  // a structured binding cannot be captured (C++17)
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&wanted](const ParamSpec& s) { return s.name == wanted; });
    if (spec == specs.end()) {
      throw BenchError("parameter '" + key + "' of planner " + name +
                       " is of a type that cannot be checked, so it cannot be set here");
    }
    try {
      canonical.emplace_back(key, canonicalParamValue(*spec, value));
    } catch (const std::invalid_argument& e) {
      throw BenchError("invalid value '" + printable(value) + "' for parameter '" + key +
                       "' of planner " + name + ": " + e.what() +
                       " (valid: " + describeParamRange(*spec) + ")");
    }
  }
  for (const auto& [key, value] : canonical) {
    bool accepted = false;
    std::string why;
    try {
      accepted = set.setParam(key, value);
    } catch (const std::exception& e) {
      why = std::string(": ") + e.what();
    }
    if (!accepted) {
      throw BenchError("invalid value '" + value + "' for parameter '" + key + "' of planner " +
                       name + why);
    }
  }
}

void checkPlannerParams(const std::string& planner, const PlannerParams& params) {
  if (params.empty()) return;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  ob::PlannerPtr p;
  try {
    p = makePlanner(planner, si);
  } catch (const std::invalid_argument& e) {
    throw BenchError(e.what());
  }
  setPlannerParams(*p, planner, params);
}

std::map<std::string, std::string> plannerParamValues(const ob::Planner& planner) {
  std::map<std::string, std::string> values;
  planner.params().getParams(values);
  return values;
}

}  // namespace jitstar::bench
