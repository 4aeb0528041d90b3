// Where an installed jitstar finds its data: beside its executable, never in the source
// tree; the build tree keeps the source tree's folders.
#include "jitstar/DataFiles.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace fs = std::filesystem;

namespace jitstar {
namespace {

/** A temporary folder, removed at the end of the test. */
struct TempDir {
  fs::path path;
  TempDir() {
    char pattern[] = "/tmp/jitstar-datafiles.XXXXXX";
    path = mkdtemp(pattern);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/** Sets an environment variable for one scope, then restores it. */
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(DataFiles, InstalledShareIsBesideTheExecutablesBinFolder) {
  TempDir t;
  fs::create_directories(t.path / "bin");
  fs::create_directories(t.path / "share/jitstar/data");
  EXPECT_EQ(installedShareDirectory((t.path / "bin/jitstar").string()),
            (t.path / "share/jitstar").string());
}

TEST(DataFiles, NoInstalledShareWithoutItsDataOrOutsideBin) {
  TempDir t;
  fs::create_directories(t.path / "bin");
  fs::create_directories(t.path / "share/jitstar");  // no data/
  EXPECT_EQ(installedShareDirectory((t.path / "bin/jitstar").string()), "");
  fs::create_directories(t.path / "share/jitstar/data");
  fs::create_directories(t.path / "tools");
  EXPECT_EQ(installedShareDirectory((t.path / "tools/jitstar").string()), "");
}

TEST(DataFiles, TheBuildTreeUsesTheSourceTreesFolders) {
  // The test binary is no installed jitstar.
  EXPECT_EQ(installedShareDirectory(), "");
  EXPECT_EQ(projectDataDirectory(), std::string(JITSTAR_REPO_DATA_DIR));
  EXPECT_TRUE(fs::exists(projectDataDirectory() + "/tasks/gpit/scene.yaml"));
  EXPECT_TRUE(fs::exists(plotScriptPath())) << plotScriptPath();
  const ScopedEnv unset("JITSTAR_DATA_DIR", nullptr);
  EXPECT_EQ(sharedDataDirectory(), std::string(JITSTAR_SHARED_DATA_DIR));
}

TEST(DataFiles, TheEnvironmentNamesTheSharedDataDirectory) {
  {
    const ScopedEnv set("JITSTAR_DATA_DIR", "/somewhere/data");
    EXPECT_EQ(sharedDataDirectory(), "/somewhere/data");
  }
  const ScopedEnv empty("JITSTAR_DATA_DIR", "");
  EXPECT_EQ(sharedDataDirectory(), std::string(JITSTAR_SHARED_DATA_DIR));
}

}  // namespace
}  // namespace jitstar
