// Test helpers: run the jitstar CLI as a subprocess and capture its output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace jitstar::testing {

struct CliResult {
  int status{-1};  ///< exit status, or -1 if the process did not exit normally (a crash)
  std::string out;
  std::string err;
};

/** A fresh directory under the system's temporary directory, removed on destruction. */
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("jitstar_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
}

/** Quotes one argument for /bin/sh. */
inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/** Runs `jitstar <args>` (args already shell-quoted where needed). stdoutRedirect, if
 *  given, replaces the capture of standard output (e.g. ">/dev/full" or ">&-"; out is then
 *  empty). */
inline CliResult runCli(const std::string& args, const std::string& stdoutRedirect = "") {
  TempDir dir;
  const std::string out = dir.file("stdout"), err = dir.file("stderr");
  const std::string toOut = stdoutRedirect.empty() ? " >" + shellQuote(out) : " " + stdoutRedirect;
  const std::string cmd =
      shellQuote(JITSTAR_CLI_PATH) + " " + args + toOut + " 2>" + shellQuote(err) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  if (raw != -1 && WIFEXITED(raw)) {
    r.status = WEXITSTATUS(raw);
    // The shell reports a child killed by a signal as 128 + signal.
    if (r.status > 128) r.status = -1;
  }
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

}  // namespace jitstar::testing
