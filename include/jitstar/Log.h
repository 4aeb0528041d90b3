// Where the library's own diagnostics go (a campaign's notes, a skipped run file, a
// partial merge): one sink for all of them. The default writes each as one line on
// standard error; the CLI installs its own, a caller embedding the library may install
// one that collects or forwards them. OMPL's and urdfdom's messages keep their own
// handlers (ompl::msg, console_bridge).
#pragma once

#include <functional>
#include <string>

namespace jitstar {

/** How a diagnostic is meant: a plain status line, a note, a warning or an error. */
enum class LogLevel { Info, Note, Warning, Error };

/** "info", "note", "warning" or "error". */
const char* logLevelName(LogLevel level);

/** Receives every diagnostic. Called from the thread (or the forked campaign run) that
 *  reports it; calls are serialised. */
using LogSink = std::function<void(LogLevel level, const std::string& message)>;

/** The default sink: one line on standard error, "note: MESSAGE" (likewise "warning: "
 *  and "error: "; an Info line is the message alone). */
void logToStderr(LogLevel level, const std::string& message);

/** Installs sink (an empty one: the default) and returns the one it replaces. */
LogSink setLogSink(LogSink sink);

/** Sends a diagnostic to the sink. */
void logMessage(LogLevel level, const std::string& message);

}  // namespace jitstar
