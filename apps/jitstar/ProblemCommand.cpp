// jitstar problem: generate a benchmark problem and write it as JSON.
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "Commands.h"
#include "OptionNames.h"
#include "jitstar/Files.h"
#include "jitstar/Plan.h"
#include "jitstar/Problem.h"

namespace jitstar::cli {

namespace {
struct ProblemOptions {
  std::string type;
  std::int64_t dimension{0};
  std::string seed{"1"};
  std::string out;
};
}  // namespace

Command addProblemCommand(CLI::App& parent) {
  auto opts = std::make_shared<ProblemOptions>();
  CLI::App* app = parent.add_subcommand("problem", "Generate a benchmark problem as JSON");
  app->add_option("--type", opts->type, "Problem type: np, rr or rr-pdt")->required();
  app->add_option("--dim", opts->dimension, "Dimension n of the space R^n (>= 2)")->required();
  app->add_option("--seed", opts->seed, "Seed of the random rectangles (default 1)");
  app->add_option("--out", opts->out, "Output file (default: print to stdout)");

  Command cmd;
  cmd.app = app;
  cmd.run = [opts, app]() {
    requireNonEmpty(*app, "--out", opts->out);
    if (!opts->out.empty()) checkOutputFile(opts->out, "--out");
    Problem p;
    try {
      p = bench::generateProblem(opts->type, opts->dimension, opts->seed);
    } catch (const bench::PlanError& e) {
      throw UsageError(cliMessage(e));
    }
    const std::string text = formatJson(toOrderedJson(p));
    if (opts->out.empty()) {
      std::cout << text;
    } else {
      writeFileAtomically(opts->out, text);
    }
    return 0;
  };
  return cmd;
}

}  // namespace jitstar::cli
