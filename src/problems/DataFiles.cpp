// Data and script locations (see include/jitstar/DataFiles.h).
#include "jitstar/DataFiles.h"

#include <dlfcn.h>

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
  if (!ec) {
    std::string share = installedShareDirectory(self.string());
    if (!share.empty()) return share;
  }
  // The shared object that holds this code, when it is not the executable: the Python
  // module, PREFIX/lib/python3/dist-packages/jitstar/_jitstar*.so.
  static const int marker = 0;
  Dl_info info{};
  if (::dladdr(&marker, &info) == 0 || info.dli_fname == nullptr) return {};
  const fs::path object = fs::absolute(info.dli_fname, ec);
  if (ec) return {};
  for (fs::path dir = object.parent_path(); dir.has_relative_path(); dir = dir.parent_path()) {
    if (dir.filename() != "lib") continue;
    const fs::path share = dir.parent_path() / "share" / "jitstar";
    if (fs::is_directory(share / "data", ec)) return share.lexically_normal().string();
    break;
  }
  return {};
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
