// A campaign's signal handlers are scoped: SignalGuard restores the handlers it replaced
// on every way out, and a campaign that throws after installing its own leaves SIGINT's
// handler as it was (and no run's child behind).
#include "bench/runner/SignalGuard.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cerrno>
#include <stdexcept>

#include "bench/campaign/Storage.h"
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
  bench::BenchConfig config;
  config.problems = {"np4"};
  config.planners = {"RRTConnect"};
  config.runs = 2;
  config.time = 10.0;
  config.maxIterations = 50;
  config.warmupTime = 0.0;
  TempDir dir;
  bench::RunnerOptions options;
  options.outDir = dir.file("campaign");
  options.jobs = 2;
  options.resume = true;
  options.figures = false;
  // The campaign's folder, with a file where its runs' records go: a run's child cannot
  // write its record, and then neither can the campaign write the run's failed record,
  // so the campaign throws while its runs are under way (its handlers installed).
  nlohmann::ordered_json identity;
  identity["config"] = bench::toJson(config);
  identity["shard"] = {1, 1};
  bench::Storage(options.outDir).open(identity, false);
  writeFile(options.outDir + "/runs/np4", "in the way");
  EXPECT_THROW(bench::runCampaign(config, options), bench::BenchError);
  EXPECT_EQ(currentHandler(SIGINT), testHandler);
  // Both runs' children were reaped: none is left.
  errno = 0;
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

}  // namespace
}  // namespace jitstar::testing
