// Robot problems for benchmark campaigns: families of MoveIt scene/request pairs (the
// MotionBenchMaker sets, or any folder of them) planned for a robot model.
#pragma once

#include <optional>
#include <string>

#include "jitstar/Bench.h"

namespace jitstar::bench {

/** Resolves `mbm:panda/<family>`, `mbm:baxter/<family>` (the MotionBenchMaker problems
 *  in RobotModel::dataDirectory()/mbm) or `ROBOT:FOLDER` with ROBOT one of panda,
 *  baxter, two-pandas and FOLDER holding sceneNNNN.yaml + requestNNNN.yaml pairs, or one
 *  scene.yaml with request*.yaml stages. Empty when spec names no robot problem; throws
 *  BenchError for a robot spec that is wrong. */
std::optional<NamedProblem> robotProblem(const std::string& spec, const BenchConfig& config);

/** The default budget of robot problems without --time: 2 s for one arm, 5 s for two. */
double defaultRobotBudget(std::size_t arms);

}  // namespace jitstar::bench
