// urdfdom's and OMPL's own messages go to the verbose output: without --verbose the
// CLI's one-line error is all that a bad input prints.
#include <gtest/gtest.h>

#include <string>

#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::runCli;
using testing::shellQuote;
using testing::TempDir;
using testing::writeFile;

/** A URDF that urdfdom refuses with two multi-line messages of its own. */
constexpr const char* kUnlimitedJoint =
    "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>"
    "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
    "</joint></robot>";

std::size_t lines(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += c == '\n';
  return n;
}

TEST(CliMessages, AUrdfThatDoesNotParseGivesOneErrorLine) {
  TempDir dir;
  const std::string urdf = dir.file("bad.urdf");
  writeFile(urdf, kUnlimitedJoint);
  const std::string args = "plan --robot " + shellQuote(urdf) + " --scene " +
                           shellQuote(dir.file("scene.yaml")) + " --request " +
                           shellQuote(dir.file("request.yaml"));
  const auto quiet = runCli(args);
  EXPECT_EQ(quiet.status, 2) << quiet.err;
  EXPECT_EQ(quiet.err.rfind("error: URDF", 0), 0u) << quiet.err;
  EXPECT_EQ(lines(quiet.err), 1u) << quiet.err;

  // With --verbose urdfdom's messages are there, one line each, before the error.
  const auto verbose = runCli(args + " --verbose");
  EXPECT_EQ(verbose.status, 2) << verbose.err;
  EXPECT_NE(verbose.err.find("urdf: error: Joint [j] is of type REVOLUTE"), std::string::npos)
      << verbose.err;
  EXPECT_EQ(verbose.err.find("\n         at line"), std::string::npos) << verbose.err;
  EXPECT_NE(verbose.err.find("\nerror: URDF"), std::string::npos) << verbose.err;
}

}  // namespace
}  // namespace jitstar
