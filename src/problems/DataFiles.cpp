// Data and script locations (see include/jitstar/DataFiles.h).
#include "jitstar/DataFiles.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#ifndef JITSTAR_SHARED_DATA_DIR
#define JITSTAR_SHARED_DATA_DIR "../shared/data"
#endif
#ifndef JITSTAR_REPO_DATA_DIR
#define JITSTAR_REPO_DATA_DIR "data"
#endif
#ifndef JITSTAR_PLOT_SCRIPT
#define JITSTAR_PLOT_SCRIPT ""
#endif

namespace fs = std::filesystem;

namespace jitstar {

std::string installedShareDirectory(const std::string& executable) {
  std::error_code ec;
  const fs::path bin = fs::path(executable).parent_path();
  if (bin.filename() != "bin") return {};
  const fs::path share = bin.parent_path() / "share" / "jitstar";
  if (!fs::is_directory(share / "data", ec)) return {};
  return share.lexically_normal().string();
}

std::string installedShareDirectory() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : installedShareDirectory(self.string());
}

std::string sharedDataDirectory() {
  const char* env = std::getenv("JITSTAR_DATA_DIR");
  if (env && *env) return env;
  const std::string share = installedShareDirectory();
  return share.empty() ? std::string(JITSTAR_SHARED_DATA_DIR) : share + "/data";
}

std::string projectDataDirectory() {
  const std::string share = installedShareDirectory();
  return share.empty() ? std::string(JITSTAR_REPO_DATA_DIR) : share + "/data";
}

std::string plotScriptPath() {
  const std::string share = installedShareDirectory();
  return share.empty() ? std::string(JITSTAR_PLOT_SCRIPT) : share + "/plot_benchmark.py";
}

}  // namespace jitstar
