// JSON input with duplicate keys refused (see include/jitstar/JsonInput.h).
#include "jitstar/JsonInput.h"

#include <set>
#include <vector>

namespace jitstar {
namespace {

/** One open object or array of the text being parsed. */
struct Level {
  bool object{false};
  std::set<std::string> keys;  ///< the keys seen so far (objects)
  std::string key;             ///< the last key (objects)
};

std::string pathOf(const std::vector<Level>& levels) {
  std::string path;
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
    if (levels[i].object) {
      path += (path.empty() ? "" : ".") + levels[i].key;
    } else {
      path += "[]";
    }
  }
  return path;
}

}  // namespace

nlohmann::json parseJsonInput(const std::string& text) {
  using nlohmann::json;
  std::vector<Level> levels;
  const json::parser_callback_t check = [&levels](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        levels.push_back({true, {}, {}});
        break;
      case json::parse_event_t::array_start:
        levels.push_back({false, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!levels.empty()) levels.pop_back();
        break;
      case json::parse_event_t::key: {
        Level& level = levels.back();
        level.key = parsed.get<std::string>();
        if (!level.keys.insert(level.key).second) {
          const std::string where = pathOf(levels);
          throw JsonInputError("duplicate key '" + level.key + "'" +
                               (where.empty() ? std::string() : " in '" + where + "'"));
        }
        break;
      }
      case json::parse_event_t::value:
        break;
    }
    return true;
  };
  return json::parse(text, check);
}

}  // namespace jitstar
