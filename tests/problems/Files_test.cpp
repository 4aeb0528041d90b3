// Input files are regular files of bounded size, outputs are written through an
// exclusive temporary file and never replace a symlink, FIFO, device or folder, and text
// from files reaches the terminal with its control characters escaped.
#include "jitstar/Files.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "jitstar/Problem.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

namespace fs = std::filesystem;
using testing::readFile;
using testing::TempDir;
using testing::writeFile;

/** The message of the FileError that f throws (fails the test if it throws none). */
template <typename F>
std::string fileError(F&& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no FileError";
  return "";
}

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(InputFile, ReadsARegularFile) {
  TempDir dir;
  writeFile(dir.file("a.json"), "{}\n");
  EXPECT_EQ(readInputFile(dir.file("a.json"), 100, "problem file"), "{}\n");
}

TEST(InputFile, RefusesDevicesFifosAndFoldersWithoutReading) {
  TempDir dir;
  // /dev/zero would be read without end; a FIFO without a writer would block forever.
  const std::string zero = fileError([] { readInputFile("/dev/zero", 1 << 20, "problem file"); });
  EXPECT_TRUE(contains(zero, "'/dev/zero' is a device")) << zero;
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(contains(fileError([&] { readInputFile(fifo, 100, "problem file"); }), "a FIFO"));
  EXPECT_TRUE(contains(fileError([&] { readInputFile(dir.path().string(), 100, "config file"); }),
                       "config file '" + dir.path().string() + "' is a folder"));
  EXPECT_TRUE(contains(fileError([&] { readInputFile(dir.file("none"), 100, "problem file"); }),
                       "cannot open problem file"));
}

TEST(InputFile, RefusesFilesAboveTheSizeLimit) {
  TempDir dir;
  writeFile(dir.file("big.json"), std::string(101, ' '));
  const std::string e =
      fileError([&] { readInputFile(dir.file("big.json"), 100, "problem file"); });
  EXPECT_TRUE(contains(e, "larger than the limit of 100 bytes")) << e;
  EXPECT_EQ(readInputFile(dir.file("big.json"), 101, "problem file").size(), 101u);
}

TEST(OutputFile, DoesNotFollowASymlinkPlantedBesideTheTarget) {
  TempDir dir;
  const std::string victim = dir.file("victim"), target = dir.file("res.json");
  writeFile(victim, "precious\n");
  // The old scheme wrote TARGET.tmp with O_TRUNC, following this link.
  fs::create_symlink(victim, target + ".tmp");
  writeFileAtomically(target, "result\n");
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_EQ(readFile(target), "result\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 3)
      << "a temporary file was left behind";
}

TEST(OutputFile, RefusesSymlinkFifoDeviceAndFolderTargets) {
  TempDir dir;
  const std::string victim = dir.file("victim"), link = dir.file("link.json");
  writeFile(victim, "precious\n");
  fs::create_symlink(victim, link);
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [path, kind] : {std::pair<std::string, std::string>{link, "a symbolic link"},
                                   {fifo, "a FIFO"},
                                   {"/dev/null", "a device"},
                                   {dir.path().string(), "a folder"}}) {
    SCOPED_TRACE(path);
    const std::string e = fileError([&, p = path] { writeFileAtomically(p, "x", "--out"); });
    EXPECT_TRUE(contains(e, "--out '" + path + "' is " + kind)) << e;
    EXPECT_TRUE(contains(fileError([&, p = path] { checkOutputFile(p, "--out"); }), kind));
  }
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(OutputFile, CheckNamesMissingFolderEmptyNameAndUnwritableFolder) {
  TempDir dir;
  EXPECT_TRUE(
      contains(fileError([] { checkOutputFile("", "--out"); }), "--out: the file name is empty"));
  const std::string e = fileError([&] { checkOutputFile(dir.file("no/such/x.json"), "--out"); });
  EXPECT_TRUE(contains(e, "does not exist")) << e;
  checkOutputFile(dir.file("fine.json"), "--out");
  EXPECT_FALSE(fs::exists(dir.file("fine.json")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 0)
      << "the probe file was left behind";
  if (::geteuid() != 0) {  // root writes anywhere
    fs::create_directory(dir.file("ro"));
    fs::permissions(dir.file("ro"), fs::perms::owner_read | fs::perms::owner_exec);
    const std::string ro = fileError([&] { checkOutputFile(dir.file("ro/x.json"), "--out"); });
    EXPECT_TRUE(contains(ro, "cannot create a file in its folder")) << ro;
    fs::permissions(dir.file("ro"), fs::perms::owner_all);
  }
}

TEST(OutputFile, SavedProblemHasOrdinaryPermissions) {
  TempDir dir;
  const mode_t mask = ::umask(022);
  saveProblem(makeNarrowPassage(2), dir.file("np.json"));
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("np.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(SameFile, MatchesLinksAndSpellingsButNotOtherFiles) {
  TempDir dir;
  writeFile(dir.file("a.json"), "a");
  writeFile(dir.file("b.json"), "b");
  fs::create_directory(dir.file("sub"));
  fs::create_symlink(dir.file("a.json"), dir.file("link.json"));
  EXPECT_TRUE(sameFile(dir.file("a.json"), dir.file("sub/../a.json")));
  EXPECT_TRUE(sameFile(dir.file("a.json"), dir.file("link.json")));
  EXPECT_FALSE(sameFile(dir.file("a.json"), dir.file("b.json")));
  EXPECT_TRUE(sameFile(dir.file("new.json"), dir.file("sub/../new.json")));  // neither exists
  EXPECT_FALSE(sameFile(dir.file("new.json"), dir.file("other.json")));
}

TEST(Printable, EscapesControlCharactersAndInvalidUtf8) {
  EXPECT_EQ(printable("box_1"), "box_1");
  EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 stays readable
  EXPECT_EQ(printable(std::string("a\x1b[2Jb\0c\n", 9)), "a\\x1b[2Jb\\x00c\\x0a");
  EXPECT_EQ(printable("\x7f"), "\\x7f");
  EXPECT_EQ(printable("\xc2\x9b"
                      "31m"),
            "\\xc2\\x9b31m");                      // C1 CSI
  EXPECT_EQ(printable("\xff\xc3"), "\\xff\\xc3");  // not UTF-8
}

}  // namespace
}  // namespace jitstar
