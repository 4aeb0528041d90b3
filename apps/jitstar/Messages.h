// Where the libraries' own messages go: OMPL's (ompl::msg) and urdfdom's (console_bridge).
#pragma once

namespace jitstar::cli {

/** Routes OMPL's and urdfdom's messages to the verbose output: with `verbose` each is one
 *  line on standard error ("ompl: ..." or "urdf: ..."), without it none is printed. They
 *  span several lines and would come before the command's own one-line error, which
 *  says what is wrong with the input. Called again, the later call decides. */
void routeLibraryMessages(bool verbose);

}  // namespace jitstar::cli
