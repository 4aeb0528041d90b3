// Output files of `jitstar plan` and `jitstar problem`: created through an exclusive
// temporary file, never replacing a symlink, FIFO, device, folder or an input, checked
// before any planning; standard output that cannot be written fails the command; and
// names from inputs reach the terminal with control characters escaped.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Problem.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::readFile;
using testing::runCli;
using testing::shellQuote;
using testing::TempDir;
using testing::writeFile;

/** A quick, repeatable plan: RRT-Connect on NP in R^2 for 300 iterations. */
const std::string kPlan = "plan --dim 2 --planner RRTConnect --max-iterations 300 ";

/** Bad input, found before planning: exit 2, one error line, no summary printed. */
void expectRefusedBeforePlanning(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "'" << needle << "' not in: " << r.err;
  EXPECT_EQ(r.out, "") << "planned before refusing the output";
}

TEST(CliOutputs, SymlinkPlantedBesideTheTargetIsNotFollowed) {
  TempDir dir;
  const std::string victim = dir.file("victim"), out = dir.file("res.json");
  writeFile(victim, "precious\n");
  fs::create_symlink(victim, out + ".tmp");  // the old fixed temporary name
  const CliResult r = runCli(kPlan + "--out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_TRUE(nlohmann::json::parse(readFile(out)).contains("path"));
}

TEST(CliOutputs, SymlinkFifoDeviceAndFolderTargetsAreRefusedBeforePlanning) {
  TempDir dir;
  const std::string victim = dir.file("victim"), link = dir.file("link.json");
  writeFile(victim, "precious\n");
  fs::create_symlink(victim, link);
  const std::string fifo = dir.file("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectRefusedBeforePlanning(runCli(kPlan + "--out " + shellQuote(link)), "is a symbolic link");
  expectRefusedBeforePlanning(runCli(kPlan + "--out " + shellQuote(fifo)), "is a FIFO");
  // As root, the device node was replaced by a regular file.
  expectRefusedBeforePlanning(runCli(kPlan + "--out /dev/full"), "'/dev/full' is a device");
  expectRefusedBeforePlanning(runCli(kPlan + "--out " + shellQuote(dir.path().string())),
                              "is a folder");
  expectRefusedBeforePlanning(runCli(kPlan + "--out " + shellQuote(dir.file("no/x.json"))),
                              "does not exist");
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(CliOutputs, EmptyOutIsAnError) {
  expectRefusedBeforePlanning(runCli(kPlan + "--out ''"), "--out: the file name is empty");
  const CliResult problem = runCli("problem --type np --dim 2 --out ''");
  EXPECT_EQ(problem.status, 2) << problem.err;
  EXPECT_NE(problem.err.find("--out: the file name is empty"), std::string::npos) << problem.err;
  EXPECT_EQ(problem.out, "");
}

TEST(CliOutputs, OutputEqualToTheProblemFileIsRefused) {
  TempDir dir;
  const std::string problem = dir.file("same.json");
  saveProblem(makeNarrowPassage(2), problem);
  const std::string before = readFile(problem);
  for (const std::string& out : {problem, dir.file("./same.json"), dir.file("x/../same.json")}) {
    SCOPED_TRACE(out);
    expectRefusedBeforePlanning(runCli("plan --planner RRTConnect --max-iterations 300 --problem " +
                                       shellQuote(problem) + " --out " + shellQuote(out)),
                                "is the --problem file");
  }
  EXPECT_EQ(readFile(problem), before);
}

TEST(CliOutputs, FullOrClosedStandardOutputFails) {
  // The problem's JSON was lost and the exit status was 0.
  const CliResult full = runCli("problem --type np --dim 2", ">/dev/full");
  EXPECT_EQ(full.status, 1) << full.err;
  EXPECT_NE(full.err.find("cannot write to standard output"), std::string::npos) << full.err;
  const CliResult closed = runCli("problem --type np --dim 2", ">&-");
  EXPECT_EQ(closed.status, 1) << closed.err;
  EXPECT_NE(closed.err.find("standard output (it is closed)"), std::string::npos) << closed.err;
  const CliResult plan = runCli(kPlan, ">/dev/full");
  EXPECT_EQ(plan.status, 1) << plan.err;
  // Nothing on standard output: a closed stream does not matter.
  TempDir dir;
  const CliResult quiet =
      runCli("problem --type np --dim 2 --out " + shellQuote(dir.file("np.json")), ">&-");
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_NO_THROW(loadProblem(dir.file("np.json")));
}

TEST(CliOutputs, ControlCharactersFromInputsAreEscaped) {
  TempDir dir;
  // A problem type with a terminal escape sequence and a file name with one.
  nlohmann::json j = toJson(makeNarrowPassage(2));
  j["type"] = "np\x1b]0;pwned\x07";
  const std::string file = dir.file("p.json");
  writeFile(file, j.dump());
  const CliResult r = runCli("plan --problem " + shellQuote(file));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("np\\x1b]0;pwned\\x07"), std::string::npos) << r.err;
  const std::string odd = dir.file("a\x1b[2Jb.json");
  const CliResult missing = runCli("plan --problem " + shellQuote(odd));
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find("a\\x1b[2Jb.json"), std::string::npos) << missing.err;
  for (const CliResult* c : {&r, &missing}) {
    EXPECT_EQ(c->err.find('\x1b'), std::string::npos) << "raw ESC reached the terminal";
  }
}

}  // namespace
}  // namespace jitstar
