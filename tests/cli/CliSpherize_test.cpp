// `jitstar spherize ROBOT.urdf --out OUT.urdf`: the spherized URDF loads with the same
// spheres as the automatic spherisation, the report names every link, bad input exits 2.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::readFile;
using testing::runCli;
using testing::shellQuote;
using testing::TempDir;
using testing::writeFile;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(CliSpherize, PandaUrdfBecomesASpherizedUrdfWithAReport) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  TempDir dir;
  ::setenv("JITSTAR_CACHE_DIR", dir.file("cache").c_str(), 1);
  const std::string urdf = testing::sharedData("robots/panda/panda.urdf");
  const auto r =
      runCli("spherize " + shellQuote(urdf) + " --out " + shellQuote(dir.file("panda_s.urdf")) +
             " --report " + shellQuote(dir.file("report.json")));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("panda_link0"), std::string::npos) << r.out;
  const auto report = nlohmann::json::parse(readFile(dir.file("report.json")));
  ASSERT_EQ(report.at("links").size(), 11u);
  const std::size_t total = report.at("spheres").get<std::size_t>();
  EXPECT_LE(total, 59u);  // the shipped panda_spherized.urdf's count
  for (const auto& l : report.at("links")) {
    EXPECT_TRUE(l.at("spherized").get<bool>());
    EXPECT_LE(l.at("over_approximation_m").get<double>(), 0.06) << l;
    EXPECT_GT(l.at("volume_ratio").get<double>(), 1.0) << l;
  }
  const std::string text = readFile(dir.file("panda_s.urdf"));
  EXPECT_EQ(count(text, "<sphere"), total);
  EXPECT_EQ(count(text, "<collision"), total);  // each mesh collision replaced
  EXPECT_GE(count(text, "<visual"), 11u);       // the rest is kept
  // Loaded: the same spheres as the automatic spherisation of the mesh URDF, and no
  // spherisation (nothing left without spheres).
  const RobotModel written = RobotModel::fromUrdf(dir.file("panda_s.urdf"));
  const RobotModel automatic = RobotModel::fromUrdf(urdf);
  EXPECT_TRUE(written.warnings().empty());
  ASSERT_EQ(written.links().size(), automatic.links().size());
  for (std::size_t i = 0; i < written.links().size(); ++i) {
    const auto& a = written.links()[i].spheres;
    const auto& b = automatic.links()[i].spheres;
    ASSERT_EQ(a.size(), b.size()) << written.links()[i].name;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].center, b[k].center);
      EXPECT_EQ(a[k].radius, b[k].radius);
    }
  }
  // A smaller budget.
  const auto small = runCli("spherize " + shellQuote(urdf) + " --max-spheres-per-link 2 --out " +
                            shellQuote(dir.file("small.urdf")));
  ASSERT_EQ(small.status, 0) << small.err;
  EXPECT_LE(count(readFile(dir.file("small.urdf")), "<sphere"), 22u);
  ::unsetenv("JITSTAR_CACHE_DIR");
}

TEST(CliSpherize, PackagePathFindsAnotherPackagesMeshes) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "pkgs" / "tools" / "meshes");
  writeFile((dir.path() / "pkgs" / "tools" / "meshes" / "tet.obj").string(),
            "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  writeFile(dir.file("r.urdf"),
            "<robot name=\"r\"><link name=\"tool\"><collision><geometry><mesh "
            "filename=\"package://tools/meshes/tet.obj\"/></geometry></collision></link></robot>");
  const std::string base =
      "spherize " + shellQuote(dir.file("r.urdf")) + " --out " + shellQuote(dir.file("o.urdf"));
  const auto missing = runCli(base);
  EXPECT_EQ(missing.status, 2) << missing.out << missing.err;
  EXPECT_NE(missing.err.find("link 'tool'"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("package://tools/meshes/tet.obj"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("--package-path"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("o.urdf")));
  const auto found = runCli(base + " --package-path " + shellQuote(dir.file("pkgs")));
  EXPECT_EQ(found.status, 0) << found.out << found.err;
  EXPECT_GE(count(readFile(dir.file("o.urdf")), "<sphere"), 1u);
}

TEST(CliSpherize, BadInputExitsTwo) {
  TempDir dir;
  writeFile(dir.file("tet.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\n");
  const auto urdf = [&](const std::string& mesh) {
    writeFile(dir.file("r.urdf"), "<robot name=\"r\"><link name=\"l\"><collision><geometry>" +
                                      mesh + "</geometry></collision></link></robot>");
    return shellQuote(dir.file("r.urdf"));
  };
  const std::string out = " --out " + shellQuote(dir.file("o.urdf"));
  const auto expect2 = [](const testing::CliResult& r, const std::string& part) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  };
  expect2(runCli("spherize " + urdf("<mesh filename=\"tet.obj\" scale=\"0 1 1\"/>") + out),
          "link 'l'");
  expect2(runCli("spherize " + urdf("<mesh filename=\"gone.stl\"/>") + out), "gone.stl");
  expect2(runCli("spherize " + urdf("<mesh filename=\"tet.obj\"/>") + out +
                 " --max-spheres-per-link 0"),
          "--max-spheres-per-link");
  expect2(runCli("spherize " + urdf("<mesh filename=\"tet.obj\"/>") + " --out " +
                 shellQuote(dir.file("r.urdf"))),
          "is the input URDF");
  expect2(runCli("spherize " + shellQuote(dir.file("none.urdf")) + out), "none.urdf");
  EXPECT_EQ(runCli("spherize " + urdf("<mesh filename=\"tet.obj\"/>") + out).status, 0);
}

}  // namespace
}  // namespace jitstar
