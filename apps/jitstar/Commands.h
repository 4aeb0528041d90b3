// The CLI's subcommands and the helpers they share.
#pragma once

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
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

/** A number for messages: shortest form, no trailing zeros. */
inline std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/** Writes FILE.tmp, then renames it to FILE, so readers never see a partial file. */
inline void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw UsageError("cannot write '" + tmp + "': " + std::strerror(errno));
    out << text;
    out.flush();
    if (!out) throw UsageError("cannot write '" + tmp + "': " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::remove(tmp.c_str());
    throw UsageError("cannot rename '" + tmp + "' to '" + path + "': " + err);
  }
}

}  // namespace jitstar::cli
