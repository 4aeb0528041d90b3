// Test helpers: where the shared robot and scene data live, and skipping when absent.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace jitstar::testing {

inline std::string sharedData(const std::string& relative) {
  return std::string(JITSTAR_SHARED_DATA_DIR) + "/" + relative;
}
inline std::string repoData(const std::string& relative) {
  return std::string(JITSTAR_REPO_DATA_DIR) + "/" + relative;
}
inline bool haveFile(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

}  // namespace jitstar::testing

/** Skips the test when a shared data file is missing (e.g. a clone without ../shared). */
#define JITSTAR_REQUIRE_SHARED(relative)                                                       \
  do {                                                                                         \
    if (!::jitstar::testing::haveFile(::jitstar::testing::sharedData(relative))) {             \
      GTEST_SKIP() << "shared data " << ::jitstar::testing::sharedData(relative) << " absent"; \
    }                                                                                          \
  } while (0)
