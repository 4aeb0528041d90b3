// The options that stop a run before its budget, for `jitstar plan` and `jitstar bench`.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace jitstar::cli {

struct StopOptions {
  std::string stop;
  double costThreshold{0.0};
  double convergeFraction{0.0};
  double convergeWindow{0.0};
  CLI::Option* stopOption{nullptr};
  CLI::Option* thresholdOption{nullptr};
  CLI::Option* fractionOption{nullptr};
  CLI::Option* windowOption{nullptr};

  std::optional<std::string> stopGiven() const {
    return stopOption->count() ? std::optional<std::string>(stop) : std::nullopt;
  }
  std::optional<double> thresholdGiven() const { return given(thresholdOption, costThreshold); }
  std::optional<double> fractionGiven() const { return given(fractionOption, convergeFraction); }
  std::optional<double> windowGiven() const { return given(windowOption, convergeWindow); }

 private:
  static std::optional<double> given(const CLI::Option* option, double value) {
    return option->count() ? std::optional<double>(value) : std::nullopt;
  }
};

inline void addStopOptions(CLI::App& app, StopOptions& o) {
  o.stopOption = app.add_option(
      "--stop", o.stop,
      "When to stop before the budget: 'budget' (never: anytime planners improve until the "
      "time limit, the default), 'first' (at the first solution) or 'converged' (when the "
      "best cost improved by less than --converge-fraction over the last --converge-window "
      "of the budget)");
  o.thresholdOption = app.add_option(
      "--cost-threshold", o.costThreshold,
      "Also stop at the first solution at most this long (OMPL's objective threshold)");
  o.fractionOption = app.add_option(
      "--converge-fraction", o.convergeFraction,
      "--stop converged: relative improvement below which the cost has converged (0.01)");
  o.windowOption = app.add_option(
      "--converge-window", o.convergeWindow,
      "--stop converged: the share of the budget the improvement is measured over (0.1)");
}

}  // namespace jitstar::cli
