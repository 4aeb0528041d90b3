// Runs a campaign: every timed run in a child process of its own (a crashing or
// overrunning baseline cannot take the campaign down, and OMPL's global seed is set
// afresh per run), at most `jobs` at a time, each pinned to its own core.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "bench/campaign/Storage.h"
#include "jitstar/Bench.h"
#include "jitstar/Files.h"
#include "jitstar/Log.h"

namespace jitstar::bench {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onInterrupt(int) { gInterrupted = 1; }

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid{0};
  RunKey key;
  std::size_t slot{0};
  Clock::time_point started;
  double deadline{0.0};  ///< seconds after which the run is killed (0: none)
};

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<long>(seconds + 0.5);
  std::ostringstream os;
  if (s >= 3600) os << s / 3600 << "h";
  if (s >= 60) os << (s % 3600) / 60 << "m";
  os << s % 60 << "s";
  return os.str();
}

/** The CPUs this process may use, for pinning one run per core. */
std::vector<int> availableCpus() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    for (int c = 0; c < CPU_SETSIZE; ++c) {
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
    }
  }
  return cpus;
}

RunRequest requestFor(const BenchConfig& c, const NamedProblem& p, const RunKey& key) {
  RunRequest r;
  r.planner = key.planner;
  r.seed = runSeed(c, key.run);  // never 0: configs start at seed 1
  r.timeLimit = p.timeLimit;
  r.maxIterations = c.maxIterations;
  r.logFrequency = c.logFrequency;
  r.stop = c.stop;
  if (const auto it = c.params.find(key.planner); it != c.params.end()) r.params = it->second;
  return r;
}

/** The child: one run, its record written atomically, then _exit without unwinding the
 *  parent's state. */
[[noreturn]] void runChild(const Storage& storage, const NamedProblem& problem, const RunKey& key,
                           const RunRequest& request, int cpu) {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_setaffinity(0, sizeof(set), &set);
  }
  int status = 0;
  try {
    // Reseeds OMPL's seed generator: every RNG created from here on follows the run's
    // seed. (OMPL complains that generation already started, in the parent's warm-up.)
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(request.seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const std::size_t instance = key.run % std::max<std::size_t>(problem.instances, 1);
    RunRecord record = runPlanner(problem.make(instance), request);
    record.problem = key.problem;
    record.run = key.run;
    record.instance = instance;
    record.path.clear();
    storage.writeRun(record);
  } catch (const std::exception& e) {
    logMessage(LogLevel::Error, key.problem + " / " + key.planner + " run " +
                                    std::to_string(key.run) + ": " + e.what());
    status = 3;
  }
  std::fflush(nullptr);
  _exit(status);
}

/** A record for a run whose child died or was killed. */
RunRecord failedRecord(const RunKey& key, const RunRequest& request, const std::string& status,
                       double elapsed) {
  RunRecord r;
  r.problem = key.problem;
  r.planner = key.planner;
  r.run = key.run;
  r.seed = request.seed;
  r.status = status;
  r.timeLimit = request.timeLimit;
  r.elapsed = elapsed;
  return r;
}

/** The warm-up; it ends early once `interrupted` (optional) is true. */
void warmUp(const BenchConfig& c, const std::vector<NamedProblem>& problems,
            const std::vector<RunKey>& pending, const std::function<bool()>& interrupted) {
  const auto stop = [&interrupted] { return interrupted && interrupted(); };
  if (c.warmupTime <= 0.0 || pending.empty()) return;
  std::set<std::string> planners;
  for (const auto& k : pending) planners.insert(k.planner);
  const auto problem = std::find_if(problems.begin(), problems.end(), [&](const NamedProblem& p) {
    return p.name == pending.front().problem;
  });
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const auto& planner : c.planners) {
    if (!planners.count(planner) || stop()) continue;
    RunRequest r = requestFor(c, *problem, {problem->name, planner, 0});
    r.timeLimit = std::min(r.timeLimit, c.warmupTime);
    r.interrupted = stop;
    // The warm-up runs in this process (the runs' children inherit what it warmed), where
    // no deadline can stop a planner that overruns its termination condition (OMPL
    // 2.0.2's BLIT* can hang): a child tries it first, under the runs' deadline, and the
    // planner is warmed up here only if that child came back.
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw BenchError("cannot start a warm-up: fork failed");
    if (pid == 0) {
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      try {
        runPlanner(problem->make(0), r);
      } catch (const std::exception&) {
      }
      std::fflush(nullptr);
      _exit(0);
    }
    const double deadline = 2.0 * r.timeLimit + 30.0;
    const auto started = Clock::now();
    bool returned = false;
    while (true) {
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        returned = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        break;
      }
      if (std::chrono::duration<double>(Clock::now() - started).count() > deadline || stop()) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (stop()) return;
    if (!returned) {
      logMessage(LogLevel::Note, "the warm-up of " + printable(planner) + " on " +
                                     printable(problem->name) + " did not come back within " +
                                     formatDuration(deadline) +
                                     " (or failed): it is not warmed up; its timed runs keep their "
                                     "deadline");
      continue;
    }
    runPlanner(problem->make(0), r);
  }
}

}  // namespace

int runCampaign(const BenchConfig& config, const RunnerOptions& options) {
  const std::vector<NamedProblem> problems = resolveProblems(config);
  if (options.jobs < 1) throw BenchError("--jobs must be at least 1");
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards) {
    throw BenchError("--shard must be K/N with 1 <= K <= N");
  }
  if (options.outDir.empty()) throw BenchError("no output folder given");

  nlohmann::ordered_json identity;
  identity["config"] = toJson(config);
  identity["shard"] = {options.shard, options.shards};
  const Storage storage(options.outDir);
  storage.open(identity, options.resume);

  // This shard's runs, minus those already finished.
  std::vector<RunKey> mine;
  const std::vector<RunKey> all = runList(config);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i % options.shards == options.shard - 1) mine.push_back(all[i]);
  }
  std::vector<RunRecord> finished = storage.readRuns();
  std::vector<RunKey> pending;
  for (const auto& key : mine) {
    const bool done = std::any_of(finished.begin(), finished.end(), [&](const RunRecord& r) {
      return r.problem == key.problem && r.planner == key.planner && r.run == key.run;
    });
    if (!done) pending.push_back(key);
  }
  std::map<std::string, const NamedProblem*> byName;
  for (const auto& p : problems) byName[p.name] = &p;

  double budgetLeft = 0.0;
  for (const auto& k : pending) budgetLeft += std::min(byName.at(k.problem)->timeLimit, 1e4);
  const std::size_t total = mine.size();
  std::size_t done = total - pending.size();

  warmUp(config, problems, pending, options.interrupted);

  gInterrupted = options.interrupted && options.interrupted() ? 1 : 0;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  struct sigaction oldInt {
  }, oldTerm{};
  sigaction(SIGINT, &action, &oldInt);
  sigaction(SIGTERM, &action, &oldTerm);

  const std::vector<int> cpus = availableCpus();
  const bool pin = options.jobs > 1 && cpus.size() >= options.jobs;
  if (options.jobs > 1 && !pin) {
    logMessage(LogLevel::Note, "--jobs " + std::to_string(options.jobs) + " is more than the " +
                                   std::to_string(cpus.size()) +
                                   " cores this process may use: runs are not pinned to cores, "
                                   "and concurrent runs share them (their timings interfere)");
  }
  const bool showProgress = options.progress && isatty(STDERR_FILENO);
  std::vector<Child> running;
  std::vector<bool> slotBusy(options.jobs, false);
  const auto t0 = Clock::now();
  double budgetDone = 0.0;
  std::size_t next = 0;
  std::string lastLabel;

  auto lastPrint = Clock::now() - std::chrono::seconds(1);
  const auto printProgress = [&](bool force) {
    if (!showProgress) return;
    // Redraw when a run finished, otherwise at most four times a second.
    if (!force && Clock::now() - lastPrint < std::chrono::milliseconds(250)) return;
    lastPrint = Clock::now();
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    // Remaining budget, scaled by how long finished runs took per second of budget.
    const double rate = budgetDone > 0.0 ? elapsed / budgetDone : 1.0 / options.jobs;
    std::fprintf(stderr, "\r\033[K%zu/%zu runs (%.0f%%), elapsed %s, ETA %s  %s", done, total,
                 total ? 100.0 * done / total : 100.0, formatDuration(elapsed).c_str(),
                 formatDuration(rate * budgetLeft).c_str(), lastLabel.c_str());
  };

  while ((next < pending.size() || !running.empty()) && !gInterrupted) {
    while (next < pending.size() && running.size() < options.jobs && !gInterrupted) {
      const RunKey& key = pending[next++];
      const NamedProblem& problem = *byName.at(key.problem);
      const RunRequest request = requestFor(config, problem, key);
      const auto slot = static_cast<std::size_t>(
          std::find(slotBusy.begin(), slotBusy.end(), false) - slotBusy.begin());
      std::fflush(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw BenchError("cannot start a run: fork failed");
      if (pid == 0) runChild(storage, problem, key, request, pin ? cpus[slot] : -1);
      slotBusy[slot] = true;
      Child child{pid, key, slot, Clock::now(), 0.0};
      if (problem.timeLimit < 1e5) child.deadline = 2.0 * problem.timeLimit + 30.0;
      running.push_back(child);
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const auto it = std::find_if(running.begin(), running.end(),
                                   [pid](const Child& c) { return c.pid == pid; });
      if (it == running.end()) continue;
      const double elapsed = std::chrono::duration<double>(Clock::now() - it->started).count();
      const NamedProblem& problem = *byName.at(it->key.problem);
      const RunRequest request = requestFor(config, problem, it->key);
      const bool wrote = std::filesystem::exists(storage.runFile(it->key));
      // A run stopped by SIGTERM or SIGINT was stopped from outside: a scheduler cancelling
      // the job signals all of its processes, a terminal's Ctrl-C the whole process group.
      // That interrupts the campaign (resume reruns the run); it is no crash of the run.
      if (!wrote && WIFSIGNALED(status) &&
          (WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT)) {
        gInterrupted = 1;
      }
      if (!wrote) {
        std::string why = "crashed";
        if (WIFSIGNALED(status)) {
          why = (WTERMSIG(status) == SIGKILL && it->deadline > 0.0 && elapsed > it->deadline)
                    ? "killed: overran its budget"
                    : "crashed: signal " + std::to_string(WTERMSIG(status));
        } else if (WIFEXITED(status)) {
          why = "failed: exit status " + std::to_string(WEXITSTATUS(status));
        }
        if (!(WIFSIGNALED(status) && gInterrupted)) {
          storage.writeRun(failedRecord(it->key, request, why, elapsed));
        }
      }
      budgetDone += std::min(problem.timeLimit, 1e4);
      budgetLeft -= std::min(problem.timeLimit, 1e4);
      ++done;
      // Problem names come from file names: no control character reaches the terminal.
      lastLabel =
          printable(it->key.problem + " " + it->key.planner + " #" + std::to_string(it->key.run));
      slotBusy[it->slot] = false;
      running.erase(it);
      printProgress(true);
      continue;
    }
    for (auto& c : running) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - c.started).count();
      if (c.deadline > 0.0 && elapsed > c.deadline) kill(c.pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    printProgress(false);
  }

  const bool interrupted = gInterrupted != 0;
  for (const auto& c : running) kill(c.pid, SIGTERM);
  for (const auto& c : running) waitpid(c.pid, nullptr, 0);
  sigaction(SIGINT, &oldInt, nullptr);
  sigaction(SIGTERM, &oldTerm, nullptr);
  if (showProgress) std::fprintf(stderr, "\n");

  writeReports(options.outDir, config, storage.readRuns(), options.figures);
  if (interrupted) {
    logMessage(LogLevel::Info, "interrupted: " + std::to_string(done) + " of " +
                                   std::to_string(total) +
                                   " runs are stored; rerun with --resume to continue");
    return 130;
  }
  return 0;
}

}  // namespace jitstar::bench
