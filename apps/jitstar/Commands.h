// The CLI's subcommands and the helpers they share.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "jitstar/Plan.h"

namespace jitstar::cli {

using bench::formatNumber;

/** Bad input from the command line (exit status 2). */
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** A registered subcommand: its CLI11 app and what runs it once parsed. */
struct Command {
  CLI::App* app{nullptr};
  std::function<int()> run;
};

Command addProblemCommand(CLI::App& parent);
Command addPlanCommand(CLI::App& parent);
Command addBenchCommand(CLI::App& parent);
Command addSrdfCommand(CLI::App& parent);
Command addSpherizeCommand(CLI::App& parent);

/** Refuses an empty value of an option that was given (`--out ""`). */
inline void requireNonEmpty(const CLI::App& app, const char* option, const std::string& value) {
  if (app.count(option) > 0 && value.empty()) {
    throw UsageError(std::string(option) + ": the file name is empty");
  }
}

}  // namespace jitstar::cli
