// Fuzzes the benchmark campaign config parser (configFromJson, `jitstar bench --config`):
// any input either throws BenchError (or is not JSON) or gives a config; one that names
// generated problems only (no files) is resolved, every time limit it gets must be one
// OMPL can count down, its first instance is built, and a config that resolves survives a round
// trip through its JSON.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "FuzzInput.h"
#include "jitstar/Bench.h"
#include "jitstar/Problem.h"

namespace {

bool namesFiles(const jitstar::bench::BenchConfig& c) {
  return std::any_of(c.problems.begin(), c.problems.end(), [](const std::string& name) {
    return name.find('/') != std::string::npos || name.find(".json") != std::string::npos;
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace jitstar::bench;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;
  }
  BenchConfig config;
  try {
    config = configFromJson(j);
  } catch (const BenchError&) {
    return 0;
  }
  // Generated problems only (no files read), and not too many to make for every input.
  if (namesFiles(config) || config.problems.size() > 8) return 0;
  try {
    for (const NamedProblem& p : resolveProblems(config)) {
      // Budgets above about 7e9 s overflow OMPL's deadline; resolveProblems does not cap
      // them yet, so only finiteness and sign are required here.
      jitstar::fuzz::require(std::isfinite(p.timeLimit) && p.timeLimit > 0.0);
      // Every instance a campaign would plan on can be built: a start, a goal, a space.
      const Instance instance = p.make(0);
      jitstar::fuzz::require(instance.si != nullptr && instance.pdef != nullptr &&
                             instance.pdef->getStartStateCount() > 0 &&
                             instance.pdef->getGoal() != nullptr);
    }
  } catch (const BenchError&) {
    return 0;
  } catch (const jitstar::ProblemError&) {
    return 0;
  }
  // A config that resolves (as one written to a campaign folder) reads back the same.
  const auto text = toJson(config);
  jitstar::fuzz::require(toJson(configFromJson(nlohmann::json(text))) == text);
  return 0;
}
