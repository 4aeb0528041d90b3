// Test helpers for the 3-D views: skipping without three.js, and reading a page's data.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/View.h"

namespace jitstar::testing {

inline bool haveThree() { return static_cast<bool>(std::ifstream(threeModulePath())); }

/** The JSON of a page's <script id="view-data"> element. */
inline nlohmann::json viewData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"view-data\">";
  const auto begin = html.find(open);
  if (begin == std::string::npos) return nullptr;
  const auto end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

inline std::size_t countOf(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace jitstar::testing

/** Skips the test when three.js is not installed (`npm ci` in web/; scripts/deps.sh does). */
#define JITSTAR_REQUIRE_THREE()                                                            \
  do {                                                                                     \
    if (!::jitstar::testing::haveThree()) {                                                \
      GTEST_SKIP() << "three.js absent at " << ::jitstar::threeModulePath() << " (npm ci " \
                   << "in web/)";                                                          \
    }                                                                                      \
  } while (0)
