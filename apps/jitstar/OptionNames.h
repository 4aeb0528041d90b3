// The CLI's spelling of the library's option names: the library's errors name the option
// at fault by its field name (PlanError: "scene", "max_iterations", "dimension"), the CLI
// says them as its flags ("--scene", "--max-iterations", "--dim").
#pragma once

#include <string>

#include "jitstar/Plan.h"

namespace jitstar::cli {

/** The flag of a field name: "--dim" for "dimension", "--param" for "params",
 *  "--no-motion-performance" for "motion_performance", else "--" and the name with '-'
 *  for '_' ("max_iterations": "--max-iterations"). */
std::string optionFlag(const std::string& field);

/** A plan's error as the CLI says it, its options named by their flags. */
std::string cliMessage(const bench::PlanError& error);

}  // namespace jitstar::cli
