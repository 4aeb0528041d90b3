#include "Messages.h"

#include <ompl/util/Console.h>

#include <iostream>
#include <mutex>
#include <string>

#include "jitstar/Files.h"
#include "jitstar/Log.h"

#ifdef JITSTAR_HAVE_CONSOLE_BRIDGE
#include <console_bridge/console.h>
#endif

namespace jitstar::cli {
namespace {

bool gVerbose = false;
std::mutex gMutex;

/** One line on standard error (verbose only): the message's lines joined, control
 *  characters made printable. */
void emit(const char* source, const char* level, const std::string& text) {
  const std::lock_guard<std::mutex> lock(gMutex);
  if (!gVerbose) return;
  std::string line;
  for (const char c : text) {
    if (c == '\n' || c == '\r' || c == '\t') {
      if (!line.empty() && line.back() != ' ') line += ' ';
    } else {
      line += c;
    }
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::cerr << source << ": " << level << ": " << printable(line) << '\n';
}

const char* levelName(int level) {
  switch (level) {
    case 0:
      return "debug";
    case 1:
      return "info";
    case 2:
      return "warning";
    default:
      return "error";
  }
}

class OmplMessages : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    const int l = level == ompl::msg::LOG_DEBUG  ? 0
                  : level == ompl::msg::LOG_INFO ? 1
                  : level == ompl::msg::LOG_WARN ? 2
                                                 : 3;
    emit("ompl", levelName(l), text);
  }
};

#ifdef JITSTAR_HAVE_CONSOLE_BRIDGE
class UrdfMessages : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    const int l = level == console_bridge::CONSOLE_BRIDGE_LOG_DEBUG  ? 0
                  : level == console_bridge::CONSOLE_BRIDGE_LOG_INFO ? 1
                  : level == console_bridge::CONSOLE_BRIDGE_LOG_WARN ? 2
                                                                     : 3;
    emit("urdf", levelName(l), text);
  }
};
#endif

}  // namespace

void routeLibraryMessages(bool verbose) {
  {
    const std::lock_guard<std::mutex> lock(gMutex);
    gVerbose = verbose;
  }
  static OmplMessages ompl;
  ompl::msg::useOutputHandler(&ompl);
#ifdef JITSTAR_HAVE_CONSOLE_BRIDGE
  static UrdfMessages urdf;
  console_bridge::useOutputHandler(&urdf);
#endif
}

void routeDiagnostics() {
  setLogSink([](LogLevel level, const std::string& message) {
    const std::lock_guard<std::mutex> lock(gMutex);
    if (level == LogLevel::Info) {
      std::cerr << message << '\n';
    } else {
      std::cerr << logLevelName(level) << ": " << message << '\n';
    }
  });
}

}  // namespace jitstar::cli
