#include "OptionNames.h"

#include <map>

namespace jitstar::cli {

std::string optionFlag(const std::string& field) {
  // The fields whose flag is not their name with dashes.
  static const std::map<std::string, std::string> kFlags = {
      {"dimension", "--dim"},
      {"params", "--param"},
      {"motion_performance", "--no-motion-performance"},
  };
  if (const auto it = kFlags.find(field); it != kFlags.end()) return it->second;
  std::string flag = "--" + field;
  for (char& c : flag) {
    if (c == '_') c = '-';
  }
  return flag;
}

std::string cliMessage(const bench::PlanError& error) { return error.message(optionFlag); }

}  // namespace jitstar::cli
