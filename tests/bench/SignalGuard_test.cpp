// A campaign's signal handlers are scoped: SignalGuard restores the handlers it replaced
// on every way out, and a campaign that throws after installing its own leaves SIGINT's
// handler as it was (and no run's child behind).
#include "bench/runner/SignalGuard.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <stdexcept>

#include "jitstar/Bench.h"
#include "support/CliRunner.h"

namespace jitstar::testing {
namespace {

extern "C" void testHandler(int) {}
extern "C" void otherHandler(int) {}

/** The handler SIGINT has now. */
void (*currentHandler(int signal))(int) {
  struct sigaction now {};
  sigaction(signal, nullptr, &now);
  return now.sa_handler;
}

/** Installs a handler for its lifetime (the test's own, so that "as it was" is not just
 *  the default). */
class TestHandler {
 public:
  explicit TestHandler(int signal) : signal_(signal) {
    struct sigaction action {};
    action.sa_handler = testHandler;
    sigemptyset(&action.sa_mask);
    sigaction(signal_, &action, &old_);
  }
  ~TestHandler() { sigaction(signal_, &old_, nullptr); }
  TestHandler(const TestHandler&) = delete;
  TestHandler& operator=(const TestHandler&) = delete;

 private:
  int signal_;
  struct sigaction old_ {};
};

TEST(SignalGuard, RestoresThePreviousHandlersWhenItGoes) {
  const TestHandler handlers(SIGINT);
  const TestHandler termHandlers(SIGTERM);
  {
    const bench::SignalGuard guard({SIGINT, SIGTERM}, otherHandler);
    EXPECT_EQ(currentHandler(SIGINT), otherHandler);
    EXPECT_EQ(currentHandler(SIGTERM), otherHandler);
  }
  EXPECT_EQ(currentHandler(SIGINT), testHandler);
  EXPECT_EQ(currentHandler(SIGTERM), testHandler);
}

TEST(SignalGuard, RestoresThePreviousHandlersOnAThrow) {
  const TestHandler handlers(SIGINT);
  try {
    const bench::SignalGuard guard({SIGINT}, otherHandler);
    throw std::runtime_error("out");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(currentHandler(SIGINT), testHandler);
}

TEST(SignalGuard, AThrowingCampaignLeavesSigintsHandlerAsItWas) {
  const TestHandler handlers(SIGINT);
  // Run 1 of first seed 2^32 - 1 needs a seed beyond 32 bits: the campaign throws when it
  // comes to that run, after run 0 ran with the campaign's handlers installed.
  bench::BenchConfig config;
  config.problems = {"np4"};
  config.planners = {"RRTConnect"};
  config.runs = 2;
  config.seed = 4294967295u;
  config.time = 10.0;
  config.maxIterations = 50;
  config.warmupTime = 0.0;
  TempDir dir;
  bench::RunnerOptions options;
  options.outDir = dir.file("campaign");
  options.figures = false;
  EXPECT_THROW(bench::runCampaign(config, options), bench::BenchError);
  EXPECT_EQ(currentHandler(SIGINT), testHandler);
  // Run 0's child was reaped: none is left.
  errno = 0;
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

}  // namespace
}  // namespace jitstar::testing
