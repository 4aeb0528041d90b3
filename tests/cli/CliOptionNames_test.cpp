// The CLI says a plan's errors with its flags (apps/jitstar/OptionNames.cpp translates the
// library's field names): the messages are those the CLI has always printed.
#include <gtest/gtest.h>

#include <string>

#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::runCli;

/** The last line of standard error of a refused command (exit 2). */
std::string refusal(const std::string& args) {
  const auto r = runCli(args);
  EXPECT_EQ(r.status, 2) << args << ": " << r.err;
  std::string err = r.err;
  while (!err.empty() && err.back() == '\n') err.pop_back();
  return err.substr(err.rfind('\n') == std::string::npos ? 0 : err.rfind('\n') + 1);
}

TEST(CliOptionNames, PlanErrorsNameTheClisFlags) {
  EXPECT_EQ(refusal("plan --robot panda"), "error: --robot needs --scene");
  EXPECT_EQ(refusal("plan --robot panda --scene s.yaml"), "error: --robot needs --request");
  EXPECT_EQ(refusal("plan --type np --dim 1"), "error: --dim must be at least 2 (got 1)");
  EXPECT_EQ(refusal("problem --type np --dim 1"), "error: --dim must be at least 2 (got 1)");
  EXPECT_EQ(refusal("plan --type np --dim 2 --seed 12x"),
            "error: --seed must be an integer between 0 and 4294967295 (got '12x')");
  EXPECT_EQ(refusal("plan --type np --dim 2 --max-iterations 0")
                .rfind("error: --max-iterations must be between 1 and ", 0),
            0u);
  EXPECT_EQ(refusal("plan --type np --dim 2 --stop fast").rfind("error: --stop must be ", 0), 0u);
  EXPECT_EQ(refusal("plan --type np --dim 2 --converge-window 0.5"),
            "error: --converge-fraction and --converge-window go with --stop converged");
  EXPECT_EQ(refusal("plan --type np --dim 2 --param x"),
            "error: --param expects NAME=VALUE (got 'x')");
  EXPECT_EQ(refusal("plan --robot panda --srdf x.srdf --scene s --request r"),
            "error: --srdf goes with a URDF file, not the preset 'panda'");
}

}  // namespace
}  // namespace jitstar
