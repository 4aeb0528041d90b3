// jitstar: generate benchmark problems and run planners on them.
#include <ompl/util/Console.h>

#include <exception>
#include <iostream>
#include <stdexcept>

#include "Commands.h"
#include "jitstar/Bench.h"
#include "jitstar/Problem.h"

int main(int argc, char** argv) {
  using namespace jitstar::cli;
  try {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    CLI::App app{"JIT* motion planner: benchmark problems and planning runs"};
    app.require_subcommand(0, 1);
    const Command problem = addProblemCommand(app);
    const Command plan = addPlanCommand(app);
    const Command bench = addBenchCommand(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      std::cerr << "error: " << e.what() << " (see --help)\n";
      return 2;
    }
    if (problem.app->parsed()) return problem.run();
    if (plan.app->parsed()) return plan.run();
    if (bench.app->parsed()) return bench.run();
    std::cout << app.help();
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const jitstar::bench::BenchError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const jitstar::ProblemError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << "error: unknown failure\n";
    return 1;
  }
}
