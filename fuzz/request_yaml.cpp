// Fuzzes the MoveIt MotionPlanRequest reader (requestFromYaml, as loadRequest uses it):
// any text either throws SceneError or gives named, finite start and goal joint values.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using jitstar::fuzz::require;
  jitstar::MotionRequest request;
  try {
    request = jitstar::requestFromYaml(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const jitstar::SceneError&) {
    return 0;
  }
  for (const auto* joints : {&request.start, &request.goal}) {
    for (const auto& [name, value] : *joints) require(!name.empty() && std::isfinite(value));
  }
  return 0;
}
