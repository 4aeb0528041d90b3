// A campaign's signal handlers, scoped (runner/Runner.cpp): installed for SIGINT and
// SIGTERM while the runs are under way, the previous handlers restored on every way out.
#pragma once

#include <signal.h>

#include <initializer_list>
#include <utility>
#include <vector>

namespace jitstar::bench {

/** Installs `handler` for each of `signals` for its lifetime; its destructor puts back the
 *  handlers it replaced, so that a campaign that throws leaves a caller's (a shell's, the
 *  Python interpreter's) handlers as they were. Throws BenchError if a handler cannot be
 *  installed (the ones installed already are restored first). */
class SignalGuard {
 public:
  SignalGuard(std::initializer_list<int> signals, void (*handler)(int));
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  void restore();
  std::vector<std::pair<int, struct sigaction>> previous_;
};

}  // namespace jitstar::bench
