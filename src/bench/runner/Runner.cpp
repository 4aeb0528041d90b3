// Runs a campaign: every timed run in a child process of its own (a crashing or
// overrunning baseline cannot take the campaign down, and OMPL's global seed is set
// afresh per run), at most `jobs` at a time, each pinned to its own core.
//
// runCampaign's steps, one concept each: the options' checks, this shard's runs, the
// runs a resume still has to do, the warm-up, the signal handlers (SignalGuard), the
// fork pool (ChildPool), what ended a run that wrote no record (failureOf), the
// progress line (Progress), and the reports.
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
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "bench/campaign/Storage.h"
#include "bench/runner/SignalGuard.h"
#include "jitstar/Bench.h"
#include "jitstar/Files.h"
#include "jitstar/Log.h"

namespace jitstar::bench {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;
extern "C" void onInterrupt(int) { gInterrupted = 1; }

using Clock = std::chrono::steady_clock;

/** A run's budget as the progress line counts it (no-time-limit runs count 10^4 s). */
double countedBudget(const NamedProblem& p) { return std::min(p.timeLimit, 1e4); }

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

/** The runner's own checks of its options (the CLI and the Python module check them
 *  first, with their spellings: checkJobs, parseShard). */
void checkRunnerOptions(const RunnerOptions& options) {
  if (options.jobs < 1) throw BenchError("--jobs must be at least 1");
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards) {
    throw BenchError("--shard must be K/N with 1 <= K <= N");
  }
  if (options.outDir.empty()) throw BenchError("no output folder given");
}

/** What a campaign folder records about its campaign: the config and the shard. */
nlohmann::ordered_json campaignIdentity(const BenchConfig& config, const RunnerOptions& options) {
  nlohmann::ordered_json identity;
  identity["config"] = toJson(config);
  identity["shard"] = {options.shard, options.shards};
  return identity;
}

/** This shard's runs: run i of the run list belongs to shard i mod N + 1. */
std::vector<RunKey> shardRuns(const BenchConfig& config, const RunnerOptions& options) {
  std::vector<RunKey> mine;
  const std::vector<RunKey> all = runList(config);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i % options.shards == options.shard - 1) mine.push_back(all[i]);
  }
  return mine;
}

/** The runs of `mine` that have no record among `finished` (what a resume still runs). */
std::vector<RunKey> pendingRuns(const std::vector<RunKey>& mine,
                                const std::vector<RunRecord>& finished) {
  std::vector<RunKey> pending;
  for (const auto& key : mine) {
    const bool done = std::any_of(finished.begin(), finished.end(), [&](const RunRecord& r) {
      return r.problem == key.problem && r.planner == key.planner && r.run == key.run;
    });
    if (!done) pending.push_back(key);
  }
  return pending;
}

/** A run's child process. */
struct Child {
  pid_t pid{0};
  RunKey key;
  std::size_t slot{0};
  Clock::time_point started;
  double deadline{0.0};  ///< seconds after which the run is killed (0: none)
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - started).count(); }
};

/** A run whose child ended, with its wait status. */
struct Ended {
  Child child;
  int status{0};
};

/** A child ended by SIGTERM or SIGINT was stopped from outside: a scheduler cancelling
 *  the job signals all of its processes, a terminal's Ctrl-C the whole process group. */
bool stoppedFromOutside(int status) {
  return WIFSIGNALED(status) && (WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT);
}

/** Why a child that wrote no record ended, as its failed record says. */
std::string failureOf(const Ended& e, double elapsed) {
  const int status = e.status;
  if (WIFSIGNALED(status)) {
    return (WTERMSIG(status) == SIGKILL && e.child.deadline > 0.0 && elapsed > e.child.deadline)
               ? "killed: overran its budget"
               : "crashed: signal " + std::to_string(WTERMSIG(status));
  }
  if (WIFEXITED(status)) return "failed: exit status " + std::to_string(WEXITSTATUS(status));
  return "crashed";
}

/** The fork pool: at most `jobs` runs at a time, each in a child of its own, pinned to a
 *  core of its own when there are enough. Children it still holds when it goes (a
 *  campaign interrupted, or a throw) are stopped and reaped. */
class ChildPool {
 public:
  explicit ChildPool(std::size_t jobs)
      : jobs_(jobs), slotBusy_(jobs, false), cpus_(availableCpus()) {
    pin_ = jobs > 1 && cpus_.size() >= jobs;
    if (jobs > 1 && !pin_) {
      logMessage(LogLevel::Note,
                 "--jobs " + std::to_string(jobs) + " is more than the " +
                     std::to_string(cpus_.size()) +
                     " cores this process may use: runs are not pinned to cores, and "
                     "concurrent runs share them (their timings interfere)");
    }
  }
  ~ChildPool() { stopAll(); }
  ChildPool(const ChildPool&) = delete;
  ChildPool& operator=(const ChildPool&) = delete;

  bool full() const { return running_.size() >= jobs_; }
  bool empty() const { return running_.empty(); }

  /** Starts a run in a child on a free slot. */
  void start(const Storage& storage, const NamedProblem& problem, const RunKey& key,
             const RunRequest& request) {
    const auto slot = static_cast<std::size_t>(
        std::find(slotBusy_.begin(), slotBusy_.end(), false) - slotBusy_.begin());
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw BenchError("cannot start a run: fork failed");
    if (pid == 0) runChild(storage, problem, key, request, pin_ ? cpus_[slot] : -1);
    slotBusy_[slot] = true;
    Child child{pid, key, slot, Clock::now(), 0.0};
    if (problem.timeLimit < 1e5) child.deadline = 2.0 * problem.timeLimit + 30.0;
    running_.push_back(child);
  }

  /** A child of the pool that has ended, if one has (never waits). */
  std::optional<Ended> reap() {
    while (true) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid <= 0) return std::nullopt;
      const auto it = std::find_if(running_.begin(), running_.end(),
                                   [pid](const Child& c) { return c.pid == pid; });
      if (it == running_.end()) continue;
      Ended ended{*it, status};
      slotBusy_[it->slot] = false;
      running_.erase(it);
      return ended;
    }
  }

  /** Kills the children that overran their deadline (reaped as crashed ones). */
  void killOverruns() {
    for (const auto& c : running_) {
      if (c.deadline > 0.0 && c.elapsed() > c.deadline) kill(c.pid, SIGKILL);
    }
  }

  /** Stops every child still running (SIGTERM) and reaps them. */
  void stopAll() {
    for (const auto& c : running_) kill(c.pid, SIGTERM);
    for (const auto& c : running_) waitpid(c.pid, nullptr, 0);
    running_.clear();
    std::fill(slotBusy_.begin(), slotBusy_.end(), false);
  }

 private:
  std::size_t jobs_;
  std::vector<bool> slotBusy_;
  std::vector<int> cpus_;
  bool pin_{false};
  std::vector<Child> running_;
};

/** The progress line on standard error (a terminal only): runs done, elapsed time, an
 *  estimate of the rest and the run that ended last. */
class Progress {
 public:
  Progress(bool show, std::size_t total, std::size_t done, double budgetLeft, std::size_t jobs)
      : show_(show), total_(total), done_(done), budgetLeft_(budgetLeft), jobs_(jobs) {}

  /** A run ended: counted, and the line redrawn. */
  void ended(double budget, const std::string& label) {
    budgetDone_ += budget;
    budgetLeft_ -= budget;
    ++done_;
    label_ = label;
    print(true);
  }
  /** Redraws at most four times a second. */
  void tick() { print(false); }
  /** Ends the line. */
  void finish() const {
    if (show_) std::fprintf(stderr, "\n");
  }
  std::size_t done() const { return done_; }
  std::size_t total() const { return total_; }

 private:
  void print(bool force) {
    if (!show_) return;
    // Redraw when a run finished, otherwise at most four times a second.
    if (!force && Clock::now() - lastPrint_ < std::chrono::milliseconds(250)) return;
    lastPrint_ = Clock::now();
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0_).count();
    // Remaining budget, scaled by how long finished runs took per second of budget.
    const double rate = budgetDone_ > 0.0 ? elapsed / budgetDone_ : 1.0 / jobs_;
    std::fprintf(stderr, "\r\033[K%zu/%zu runs (%.0f%%), elapsed %s, ETA %s  %s", done_, total_,
                 total_ ? 100.0 * done_ / total_ : 100.0, formatDuration(elapsed).c_str(),
                 formatDuration(rate * budgetLeft_).c_str(), label_.c_str());
  }

  bool show_;
  std::size_t total_;
  std::size_t done_;
  double budgetLeft_;
  std::size_t jobs_;
  double budgetDone_{0.0};
  std::string label_;
  Clock::time_point t0_{Clock::now()};
  Clock::time_point lastPrint_{Clock::now() - std::chrono::seconds(1)};
};

/** What a campaign's run loop works with. */
struct Campaign {
  const BenchConfig& config;
  const RunnerOptions& options;
  const Storage& storage;
  std::map<std::string, const NamedProblem*> byName;
};

/** A run's child ended: a run that wrote no record gets a failed one (unless the campaign
 *  was stopped from outside: resume reruns it), and the progress line counts it. */
void recordEnd(const Campaign& c, const Ended& e, Progress& progress) {
  const double elapsed = e.child.elapsed();
  const NamedProblem& problem = *c.byName.at(e.child.key.problem);
  const bool wrote = std::filesystem::exists(c.storage.runFile(e.child.key));
  // A run stopped from outside interrupts the campaign; it is no crash of the run.
  if (!wrote && stoppedFromOutside(e.status)) gInterrupted = 1;
  if (!wrote && !(WIFSIGNALED(e.status) && gInterrupted)) {
    const RunRequest request = requestFor(c.config, problem, e.child.key);
    c.storage.writeRun(failedRecord(e.child.key, request, failureOf(e, elapsed), elapsed));
  }
  // Problem names come from file names: no control character reaches the terminal.
  progress.ended(countedBudget(problem), printable(e.child.key.problem + " " + e.child.key.planner +
                                                   " #" + std::to_string(e.child.key.run)));
}

/** Runs the pending runs in the pool until all are done or the campaign is interrupted
 *  (SIGINT, SIGTERM, a run stopped from outside, or options.interrupted before the first
 *  run); returns whether it was. The caller's signal handlers are back on return and on
 *  a throw, and no child outlives it. */
bool runPending(const Campaign& c, const std::vector<RunKey>& pending, Progress& progress) {
  gInterrupted = c.options.interrupted && c.options.interrupted() ? 1 : 0;
  const SignalGuard signals({SIGINT, SIGTERM}, onInterrupt);
  ChildPool pool(c.options.jobs);
  std::size_t next = 0;
  while ((next < pending.size() || !pool.empty()) && !gInterrupted) {
    while (next < pending.size() && !pool.full() && !gInterrupted) {
      const RunKey& key = pending[next++];
      const NamedProblem& problem = *c.byName.at(key.problem);
      pool.start(c.storage, problem, key, requestFor(c.config, problem, key));
    }
    if (const std::optional<Ended> ended = pool.reap()) {
      recordEnd(c, *ended, progress);
      continue;
    }
    pool.killOverruns();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    progress.tick();
  }
  const bool interrupted = gInterrupted != 0;
  pool.stopAll();
  return interrupted;
}

}  // namespace

int runCampaign(const BenchConfig& config, const RunnerOptions& options) {
  const std::vector<NamedProblem> problems = resolveProblems(config);
  checkRunnerOptions(options);
  const Storage storage(options.outDir);
  storage.open(campaignIdentity(config, options), options.resume);

  const std::vector<RunKey> mine = shardRuns(config, options);
  const std::vector<RunKey> pending = pendingRuns(mine, storage.readRuns());
  Campaign campaign{config, options, storage, {}};
  for (const auto& p : problems) campaign.byName[p.name] = &p;

  double budgetLeft = 0.0;
  for (const auto& k : pending) budgetLeft += countedBudget(*campaign.byName.at(k.problem));

  warmUp(config, problems, pending, options.interrupted);
  Progress progress(options.progress && isatty(STDERR_FILENO), mine.size(),
                    mine.size() - pending.size(), budgetLeft, options.jobs);
  const bool interrupted = runPending(campaign, pending, progress);
  progress.finish();

  writeReports(options.outDir, config, storage.readRuns(), options.figures);
  if (interrupted) {
    logMessage(LogLevel::Info, "interrupted: " + std::to_string(progress.done()) + " of " +
                                   std::to_string(progress.total()) +
                                   " runs are stored; rerun with --resume to continue");
    return 130;
  }
  return 0;
}

}  // namespace jitstar::bench
