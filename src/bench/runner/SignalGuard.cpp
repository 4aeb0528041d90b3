// Scoped signal handlers (bench/runner/SignalGuard.h).
#include "bench/runner/SignalGuard.h"

#include <cerrno>
#include <cstring>
#include <string>

#include "jitstar/Run.h"

namespace jitstar::bench {

SignalGuard::SignalGuard(std::initializer_list<int> signals, void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  for (const int signal : signals) {
    struct sigaction old {};
    if (sigaction(signal, &action, &old) != 0) {
      const int error = errno;
      restore();
      throw BenchError("cannot install the handler of signal " + std::to_string(signal) + ": " +
                       std::strerror(error));
    }
    previous_.emplace_back(signal, old);
  }
}

SignalGuard::~SignalGuard() { restore(); }

void SignalGuard::restore() {
  // In reverse order: a signal given twice gets its first previous handler back.
  for (auto it = previous_.rbegin(); it != previous_.rend(); ++it) {
    sigaction(it->first, &it->second, nullptr);
  }
  previous_.clear();
}

}  // namespace jitstar::bench
