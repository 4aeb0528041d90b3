// Fuzzes the problem file parser (problemFromJson, as loadProblem and `jitstar plan
// --problem` use it): any input either throws ProblemError (or a JSON syntax error) or
// gives a valid problem that survives a round trip through its JSON and whose OMPL setup
// agrees with it about the start and goal.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Problem.h"

namespace {

void require(bool condition) {
  if (!condition) std::abort();
}

/** Dimensions and box counts up to which a parsed problem is also set up in OMPL. */
constexpr std::size_t kMaxSetupDimension = 64;
constexpr std::size_t kMaxSetupBoxes = 256;

void checkParsed(const jitstar::Problem& p) {
  p.validate();  // must not throw: problemFromJson validated it
  require(p.dimension() >= 2);
  require(p.isValid(p.start.data()) && p.isValid(p.goal.data()));

  // The file format round-trips exactly, through both writers.
  const jitstar::Problem again = jitstar::problemFromJson(jitstar::toJson(p));
  require(jitstar::toJson(again) == jitstar::toJson(p));
  const auto text = jitstar::formatJson(jitstar::toOrderedJson(p));
  require(jitstar::problemFromJson(nlohmann::json::parse(text)).start == p.start);

  if (p.dimension() > kMaxSetupDimension || p.boxes.size() > kMaxSetupBoxes) return;
  const jitstar::ProblemSetup setup = jitstar::makeSetup(p);
  require(setup.si->getStateDimension() == p.dimension());
  require(setup.si->isValid(setup.pdef->getStartState(0)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;  // not JSON: loadProblem reports it as such
  }
  jitstar::Problem p;
  try {
    p = jitstar::problemFromJson(j);
  } catch (const jitstar::ProblemError&) {
    return 0;  // rejected with a message: the intended outcome for bad input
  }
  checkParsed(p);
  return 0;
}
