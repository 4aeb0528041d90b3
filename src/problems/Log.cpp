// The library's diagnostics sink (jitstar/Log.h).
#include "jitstar/Log.h"

#include <iostream>
#include <memory>
#include <mutex>
#include <utility>

namespace jitstar {
namespace {

std::mutex gSinkMutex;  ///< guards gSink
std::mutex gCallMutex;  ///< serialises the calls of the sink
std::shared_ptr<const LogSink> gSink;

}  // namespace

const char* logLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::Info:
      return "info";
    case LogLevel::Note:
      return "note";
    case LogLevel::Warning:
      return "warning";
    case LogLevel::Error:
      return "error";
  }
  return "error";
}

void logToStderr(LogLevel level, const std::string& message) {
  if (level == LogLevel::Info) {
    std::cerr << message << '\n';
  } else {
    std::cerr << logLevelName(level) << ": " << message << '\n';
  }
}

LogSink setLogSink(LogSink sink) {
  auto installed = sink ? std::make_shared<const LogSink>(std::move(sink)) : nullptr;
  const std::lock_guard<std::mutex> lock(gSinkMutex);
  std::swap(gSink, installed);
  return installed ? *installed : LogSink();
}

void logMessage(LogLevel level, const std::string& message) {
  std::shared_ptr<const LogSink> sink;
  {
    const std::lock_guard<std::mutex> lock(gSinkMutex);
    sink = gSink;
  }
  const std::lock_guard<std::mutex> lock(gCallMutex);
  if (sink) {
    (*sink)(level, message);
  } else {
    logToStderr(level, message);
  }
}

}  // namespace jitstar
