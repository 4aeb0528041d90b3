// jitstar: generate benchmark problems and run planners on them.
#include <fcntl.h>
#include <ompl/util/Console.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>

#include "Commands.h"
#include "Messages.h"
#include "OptionNames.h"
#include "jitstar/Bench.h"
#include "jitstar/Files.h"
#include "jitstar/Plan.h"
#include "jitstar/Problem.h"
#include "jitstar/Version.h"
#include "jitstar/View.h"

namespace {

/** Standard streams that were closed get a stand-in, so that no file the command opens
 *  later takes their descriptor: a closed standard output becomes /dev/full (writing to
 *  it fails and the command exits non-zero), a closed standard error /dev/null. Returns
 *  whether standard output was closed. */
bool reserveClosedStreams() {
  bool stdoutClosed = false;
  for (const int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO}) {
    if (::fcntl(fd, F_GETFD) != -1) continue;
    const char* standIn = fd == STDOUT_FILENO ? "/dev/full" : "/dev/null";
    const int opened = ::open(standIn, fd == STDIN_FILENO ? O_RDONLY : O_WRONLY);
    if (opened >= 0 && opened != fd) {
      ::dup2(opened, fd);
      ::close(opened);
    }
    if (fd == STDOUT_FILENO) stdoutClosed = true;
  }
  return stdoutClosed;
}

/** Exit status 1 when what the command printed did not reach standard output (a full
 *  disk, a closed stream): a truncated problem or summary must not look like success. */
int checkStandardOutput(int status, bool stdoutClosed) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed) return status;
  std::cerr << "error: cannot write to standard output"
            << (stdoutClosed ? " (it is closed)" : " (the device is full or closed)") << '\n';
  return status == 0 ? 1 : status;
}

int fail(const std::exception& e, int status) {
  // Messages quote names and values from input files: no control character reaches the
  // terminal raw.
  std::cerr << "error: " << jitstar::printable(e.what()) << '\n';
  return status;
}

int run(int argc, char** argv) {
  using namespace jitstar::cli;
  try {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    jitstar::cli::routeDiagnostics();
    CLI::App app{"JIT* motion planner: benchmark problems and planning runs"};
    app.require_subcommand(0, 1);
    app.set_version_flag("--version",
                         "jitstar " + jitstar::projectVersion() + " (commit " +
                             jitstar::gitCommit() + ", OMPL " + jitstar::omplVersion() + ")",
                         "Print the version, the commit and the OMPL version, and exit");
    const Command problem = addProblemCommand(app);
    const Command plan = addPlanCommand(app);
    const Command bench = addBenchCommand(app);
    const Command srdf = addSrdfCommand(app);
    const Command spherize = addSpherizeCommand(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::ParseError& e) {
      std::cerr << "error: " << jitstar::printable(e.what()) << " (see --help)\n";
      return 2;
    }
    if (problem.app->parsed()) return problem.run();
    if (plan.app->parsed()) return plan.run();
    if (bench.app->parsed()) return bench.run();
    if (srdf.app->parsed()) return srdf.run();
    if (spherize.app->parsed()) return spherize.run();
    std::cout << app.help();
    return 0;
  } catch (const UsageError& e) {
    return fail(e, 2);
  } catch (const jitstar::bench::BenchError& e) {
    return fail(e, 2);
  } catch (const jitstar::bench::PlanError& e) {
    return fail(std::invalid_argument(jitstar::cli::cliMessage(e)), 2);
  } catch (const jitstar::ProblemError& e) {
    return fail(e, 2);
  } catch (const jitstar::FileError& e) {
    return fail(e, 2);
  } catch (const std::invalid_argument& e) {
    return fail(e, 2);
  } catch (const jitstar::ViewError& e) {
    return fail(e, 2);
  } catch (const std::exception& e) {
    return fail(e, 1);
  } catch (...) {
    std::cerr << "error: unknown failure\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const bool stdoutClosed = reserveClosedStreams();
  return checkStandardOutput(run(argc, argv), stdoutClosed);
}
