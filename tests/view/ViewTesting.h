// Test helpers for the 3-D views: skipping without three.js, and reading a page's data.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/View.h"
#include "view/Page.h"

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

/** The page without its inlined three.js (which must be in it once): what the view itself
 *  writes around three's code. three's own text holds JavaScript such as `image.src=url`
 *  (its loaders), which is no reference of the page. */
inline std::string withoutThree(const std::string& html) {
  const std::string& three = view::inlinedThree();
  const auto at = html.find(three);
  if (at == std::string::npos || html.find(three, at + 1) != std::string::npos) return "";
  return html.substr(0, at) + html.substr(at + three.size());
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
