// Documentation that cannot drift: docs/parameters.md names every parameter JIT* declares
// with its actual default, and docs/architecture.md names every public header.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

std::string readSourceFile(const std::string& relative) {
  std::ifstream in(std::string(JITSTAR_SOURCE_DIR) + "/" + relative);
  EXPECT_TRUE(in) << relative;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/** The rows of docs/parameters.md's table: parameter name -> default text. */
std::map<std::string, std::string> documentedDefaults() {
  std::istringstream doc(readSourceFile("docs/parameters.md"));
  std::map<std::string, std::string> rows;
  // | `name` | default | valid values | meaning |
  const std::regex row(R"(^\| `([a-z_]+)` \| `([^`]*)` \|)");
  for (std::string line; std::getline(doc, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) rows[m[1]] = m[2];
  }
  return rows;
}

TEST(Docs, ParametersMdGivesEveryJitParameterWithItsDefault) {
  JITstar planner(makeSetup(makeNarrowPassage(2)).si);
  const auto rows = documentedDefaults();
  ASSERT_FALSE(rows.empty()) << "docs/parameters.md has no parameter table";
  std::set<std::string> declared;
  for (const ParamSpec& spec : planner.parameterSpecs()) {
    declared.insert(spec.name);
    const auto it = rows.find(spec.name);
    ASSERT_NE(it, rows.end()) << "docs/parameters.md does not document " << spec.name;
    EXPECT_EQ(it->second, planner.params()[spec.name].getValue())
        << spec.name << ": docs/parameters.md gives another default than the planner's";
  }
  for (const auto& [name, value] : rows) {
    EXPECT_EQ(declared.count(name), 1u)
        << "docs/parameters.md documents " << name << ", which JITstar does not declare";
  }
}

TEST(Docs, ArchitectureMdNamesEveryPublicHeaderAndOnlyThose) {
  const std::string doc = readSourceFile("docs/architecture.md");
  const std::filesystem::path include =
      std::filesystem::path(JITSTAR_SOURCE_DIR) / "include/jitstar";
  std::set<std::string> headers;
  for (const auto& entry : std::filesystem::directory_iterator(include)) {
    if (entry.path().extension() == ".h") headers.insert(entry.path().filename().string());
  }
  ASSERT_FALSE(headers.empty());
  for (const auto& h : headers) {
    EXPECT_NE(doc.find("`" + h + "`"), std::string::npos)
        << "docs/architecture.md does not name include/jitstar/" << h;
  }
  // Every header named as `Name.h` exists (a public one, or a private one under src/).
  const std::regex named("`([A-Z][A-Za-z]*\\.h)`");
  for (auto it = std::sregex_iterator(doc.begin(), doc.end(), named); it != std::sregex_iterator();
       ++it) {
    const std::string h = (*it)[1];
    if (headers.count(h) || h == "GitCommit.h") continue;  // GitCommit.h: generated
    bool found = false;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(
             std::filesystem::path(JITSTAR_SOURCE_DIR) / "src")) {
      if (entry.path().filename() == h) found = true;
    }
    EXPECT_TRUE(found) << "docs/architecture.md names " << h << ", which does not exist";
  }
}

}  // namespace
}  // namespace jitstar
