// Where jitstar finds its data and scripts: in the build tree, the source tree's folders
// (configured at build time); in an installed tree, PREFIX/share/jitstar beside the
// running executable's PREFIX/bin, so that an installed jitstar can be moved and never
// refers to the source tree. JITSTAR_DATA_DIR overrides the shared data directory.
#pragma once

#include <string>

namespace jitstar {

/** PREFIX/share/jitstar when `executable` is PREFIX/bin/NAME and that folder holds
 *  data/; empty otherwise (a build tree, a program outside an installed jitstar). */
std::string installedShareDirectory(const std::string& executable);
/** installedShareDirectory of the running executable (/proc/self/exe); failing that,
 *  PREFIX/share/jitstar when the shared object holding this code is under PREFIX/lib
 *  (the installed Python module, PREFIX/lib/python3/dist-packages/jitstar). */
std::string installedShareDirectory();

/** Robots of the presets (robots/panda, robots/baxter) and MotionBenchMaker problems
 *  (mbm/): the environment variable JITSTAR_DATA_DIR when set and not empty, else
 *  SHARE/data of an installed jitstar, else the build's ../shared/data. */
std::string sharedDataDirectory();

/** The repository's own data (data/tasks: the manipulation tasks; data/robots): SHARE/data
 *  of an installed jitstar, else the source tree's data/. */
std::string projectDataDirectory();

/** The benchmark reports' figure script: SHARE/plot_benchmark.py of an installed jitstar,
 *  else the source tree's scripts/plot_benchmark.py. */
std::string plotScriptPath();

}  // namespace jitstar
