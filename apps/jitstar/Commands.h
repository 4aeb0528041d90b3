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

namespace jitstar::cli {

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

/** Parses a seed: decimal digits only, at most max. */
inline std::uint64_t parseSeed(const std::string& text, std::uint64_t max) {
  const auto bad = [&] {
    return UsageError("--seed must be an integer between 0 and " + std::to_string(max) + " (got '" +
                      text + "')");
  };
  if (text.empty() || text.size() > 20) throw bad();
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') throw bad();
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (max - digit) / 10) throw bad();
    value = value * 10 + digit;
  }
  return value;
}

/** A number for messages: the shortest text that reads back as the same double, so that
 *  a value just over a limit never prints as the limit itself. */
inline std::string formatNumber(double v) {
  int digits = 17;
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) {
      digits = precision;
      break;
    }
  }
  // Whole numbers below 10^15 in full (100, not 1e+02).
  if (std::abs(v) >= 1.0 && std::abs(v) < 1e15) {
    const int whole = static_cast<int>(std::floor(std::log10(std::abs(v)))) + 1;
    digits = std::max(digits, whole);
  }
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

/** Refuses an empty value of an option that was given (`--out ""`). */
inline void requireNonEmpty(const CLI::App& app, const char* option, const std::string& value) {
  if (app.count(option) > 0 && value.empty()) {
    throw UsageError(std::string(option) + ": the file name is empty");
  }
}

}  // namespace jitstar::cli
