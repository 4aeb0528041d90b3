// Fuzzes the MoveIt PlanningScene reader (sceneFromYaml, as loadScene and `jitstar plan
// --robot` use it): any text either throws SceneError or gives primitives with positive
// finite dimensions of the right count and finite rigid poses.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzInput.h"
#include "jitstar/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using jitstar::fuzz::require;
  jitstar::Scene scene;
  try {
    scene = jitstar::sceneFromYaml(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const jitstar::SceneError&) {
    return 0;
  }
  for (const auto& p : scene.primitives) {
    const std::size_t expected = p.type == jitstar::ScenePrimitive::Type::Box        ? 3
                                 : p.type == jitstar::ScenePrimitive::Type::Cylinder ? 2
                                                                                     : 1;
    require(p.dimensions.size() == expected);
    for (double d : p.dimensions) require(std::isfinite(d) && d > 0.0);
    require(p.pose.matrix().allFinite());
    require(std::abs(p.pose.linear().determinant() - 1.0) < 1e-6);
  }
  return 0;
}
