// Where the libraries' own messages go: jitstar's diagnostics (jitstar/Log.h), OMPL's
// (ompl::msg) and urdfdom's (console_bridge).
#pragma once

namespace jitstar::cli {

/** Routes OMPL's and urdfdom's messages to the verbose output: with `verbose` each is one
 *  line on standard error ("ompl: ..." or "urdf: ..."), without it none is printed. They
 *  span several lines and would come before the command's own one-line error, which
 *  says what is wrong with the input. Called again, the later call decides. */
void routeLibraryMessages(bool verbose);

/** Routes jitstar's own diagnostics (a campaign's notes and warnings, jitstar/Log.h) to
 *  standard error, whether verbose or not, each one line as the CLI's own: "note: ...",
 *  "warning: ...", "error: ...". Called once, before any command runs. */
void routeDiagnostics();

}  // namespace jitstar::cli
