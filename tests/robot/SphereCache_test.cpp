// RobotModel::fromUrdf spherises links without spheres and caches the coverings: the
// second load reads the cache, a changed mesh is covered again, a cache that cannot be
// written or read is a warning, --allow-unspherized still drops such links.
#include "robot/SphereCache.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "jitstar/Robot.h"
#include "jitstar/Spherize.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::TempDir;
using testing::writeFile;

/** Sets JITSTAR_CACHE_DIR for the test's lifetime. */
class CacheDir {
 public:
  explicit CacheDir(const std::string& dir) {
    const char* old = std::getenv("JITSTAR_CACHE_DIR");
    had_ = old != nullptr;
    if (old) old_ = old;
    ::setenv("JITSTAR_CACHE_DIR", dir.c_str(), 1);
  }
  ~CacheDir() {
    if (had_) {
      ::setenv("JITSTAR_CACHE_DIR", old_.c_str(), 1);
    } else {
      ::unsetenv("JITSTAR_CACHE_DIR");
    }
  }

 private:
  bool had_{false};
  std::string old_;
};

/** Base (a sphere) and a revolute "arm" link with the given collision elements. */
std::string armUrdf(const std::string& armCollisions) {
  return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="arm">)" +
         armCollisions + R"(</link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="tool"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)";
}

const char* kBlock =
    "v 0 -0.05 -0.05\nv 0.5 -0.05 -0.05\nv 0.5 0.05 -0.05\nv 0 0.05 -0.05\n"
    "v 0 -0.05 0.05\nv 0.5 -0.05 0.05\nv 0.5 0.05 0.05\nv 0 0.05 0.05\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
    "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

std::string warningWith(const RobotModel& r, const std::string& part) {
  for (const std::string& w : r.warnings()) {
    if (w.find(part) != std::string::npos) return w;
  }
  return "";
}

std::size_t cacheFiles(const std::string& dir) {
  std::size_t n = 0;
  if (!std::filesystem::is_directory(dir)) return 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    n += e.path().extension() == ".json";
  return n;
}

TEST(SphereCache, TheSecondLoadReadsTheCacheAndAChangedMeshIsCoveredAgain) {
  TempDir dir;
  const CacheDir cache(dir.file("cache"));
  writeFile(dir.file("block.obj"), kBlock);
  writeFile(dir.file("arm.urdf"),
            armUrdf("<collision><geometry><mesh filename=\"block.obj\"/></geometry></collision>"));
  const RobotModel first = RobotModel::fromUrdf(dir.file("arm.urdf"));
  const auto& spheres = first.links()[first.linkIndex("arm")].spheres;
  ASSERT_GE(spheres.size(), 1u);
  EXPECT_LE(spheres.size(), kDefaultMaxSpheresPerLink);
  EXPECT_NE(warningWith(first, "spherized 1 link").find("computed and cached: 'arm'"),
            std::string::npos)
      << warningWith(first, "spherized");
  EXPECT_EQ(cacheFiles(dir.file("cache/spheres")), 1u);

  const RobotModel second = RobotModel::fromUrdf(dir.file("arm.urdf"));
  EXPECT_NE(warningWith(second, "spherized 1 link").find("from the cache: 'arm'"),
            std::string::npos)
      << warningWith(second, "spherized");
  const auto& again = second.links()[second.linkIndex("arm")].spheres;
  ASSERT_EQ(again.size(), spheres.size());
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    EXPECT_EQ(again[i].center, spheres[i].center);  // bit for bit
    EXPECT_EQ(again[i].radius, spheres[i].radius);
  }

  // The mesh file changes (twice as long): its covering is computed again, never stale.
  std::string longer = kBlock;
  for (std::size_t at = longer.find("0.5 "); at != std::string::npos; at = longer.find("0.5 ")) {
    longer.replace(at, 4, "1.0 ");
  }
  writeFile(dir.file("block.obj"), longer);
  const RobotModel changed = RobotModel::fromUrdf(dir.file("arm.urdf"));
  EXPECT_NE(warningWith(changed, "spherized 1 link").find("computed and cached: 'arm'"),
            std::string::npos)
      << warningWith(changed, "spherized");
  double reach = 0.0;
  for (const LinkSphere& s : changed.links()[changed.linkIndex("arm")].spheres) {
    reach = std::max(reach, s.center.x() + s.radius);
  }
  EXPECT_GE(reach, 1.0);
  EXPECT_EQ(cacheFiles(dir.file("cache/spheres")), 2u);

  // A different budget is another covering too.
  UrdfLoadOptions one;
  one.maxSpheresPerLink = 1;
  const RobotModel single = RobotModel::fromUrdf(dir.file("arm.urdf"), "", {}, one);
  EXPECT_EQ(single.links()[single.linkIndex("arm")].spheres.size(), 1u);
  EXPECT_EQ(cacheFiles(dir.file("cache/spheres")), 3u);
}

TEST(SphereCache, AnUnwritableOrCorruptCacheIsAWarning) {
  TempDir dir;
  writeFile(dir.file("block.obj"), kBlock);
  writeFile(dir.file("arm.urdf"),
            armUrdf("<collision><geometry><mesh filename=\"block.obj\"/></geometry></collision>"));
  {
    writeFile(dir.file("not_a_folder"), "x");  // the cache folder would be inside a file
    const CacheDir cache(dir.file("not_a_folder"));
    const RobotModel r = RobotModel::fromUrdf(dir.file("arm.urdf"));
    EXPECT_FALSE(r.links()[r.linkIndex("arm")].spheres.empty());
    EXPECT_NE(warningWith(r, "cannot be written"), "");
  }
  {
    const CacheDir cache(dir.file("cache"));
    const RobotModel good = RobotModel::fromUrdf(dir.file("arm.urdf"));
    ASSERT_EQ(cacheFiles(dir.file("cache/spheres")), 1u);
    for (const auto& e : std::filesystem::directory_iterator(dir.file("cache/spheres"))) {
      writeFile(e.path().string(), "{\"key\": \"truncated");
    }
    const RobotModel r = RobotModel::fromUrdf(dir.file("arm.urdf"));
    EXPECT_NE(warningWith(r, "is not a covering of link 'arm'"), "");
    EXPECT_NE(warningWith(r, "computed and cached: 'arm'"), "");
    EXPECT_EQ(r.links()[r.linkIndex("arm")].spheres.size(),
              good.links()[good.linkIndex("arm")].spheres.size());
    // Rewritten: the next load reads it.
    EXPECT_NE(warningWith(RobotModel::fromUrdf(dir.file("arm.urdf")), "from the cache: 'arm'"), "");
  }
}

TEST(SphereCache, TheFolderFollowsTheEnvironment) {
  const CacheDir cache("/some/where");
  EXPECT_EQ(sphereCacheDirectory(), "/some/where/spheres");
  ::unsetenv("JITSTAR_CACHE_DIR");
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const std::string oldXdg = xdg ? xdg : "";
  ::setenv("XDG_CACHE_HOME", "/xdg", 1);
  EXPECT_EQ(sphereCacheDirectory(), "/xdg/jitstar/spheres");
  ::unsetenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(sphereCacheDirectory(), std::string(home) + "/.cache/jitstar/spheres");
  }
  if (xdg) ::setenv("XDG_CACHE_HOME", oldXdg.c_str(), 1);
}

TEST(SphereCache, ShapesAndTheMixedLinkRule) {
  TempDir dir;
  const CacheDir cache(dir.file("cache"));
  // A box and a cylinder are spherised like meshes.
  writeFile(dir.file("shapes.urdf"),
            armUrdf("<collision><origin xyz=\"0.25 0 0\" rpy=\"0 1.5707963 0\"/><geometry>"
                    "<cylinder radius=\"0.05\" length=\"0.5\"/></geometry></collision>"
                    "<collision><origin xyz=\"0.5 0 0\"/><geometry><box size=\"0.1 0.1 0.1\"/>"
                    "</geometry></collision>"));
  const RobotModel shapes = RobotModel::fromUrdf(dir.file("shapes.urdf"));
  EXPECT_GE(shapes.links()[shapes.linkIndex("arm")].spheres.size(), 2u);
  // A link with a sphere and a mesh: the sphere is its model, the mesh is named in a
  // warning and not read (it need not exist).
  writeFile(dir.file("mixed.urdf"),
            armUrdf("<collision><geometry><sphere radius=\"0.06\"/></geometry></collision>"
                    "<collision><geometry><mesh filename=\"absent.stl\"/></geometry>"
                    "</collision>"));
  const RobotModel mixed = RobotModel::fromUrdf(dir.file("mixed.urdf"));
  EXPECT_EQ(mixed.links()[mixed.linkIndex("arm")].spheres.size(), 1u);
  EXPECT_NE(warningWith(mixed, "link 'arm': its mesh collision geometry is not checked"), "");
  EXPECT_EQ(warningWith(mixed, "spherized"), "");
  // --allow-unspherized keeps its meaning: the link has no collision model, a warning.
  UrdfLoadOptions allow;
  allow.allowUnspherized = true;
  const RobotModel dropped = RobotModel::fromUrdf(dir.file("shapes.urdf"), "", {}, allow);
  EXPECT_TRUE(dropped.links()[dropped.linkIndex("arm")].spheres.empty());
  EXPECT_NE(warningWith(dropped, "not checked for collisions"), "");
}

TEST(SphereCache, TheMeshPandaLoadsWithCoveringSpheres) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  TempDir dir;
  const CacheDir cache(dir.file("cache"));
  const RobotModel panda = RobotModel::fromUrdf(testing::sharedData("robots/panda/panda.urdf"),
                                                testing::sharedData("robots/panda/panda.srdf"));
  std::size_t total = 0;
  for (const auto& l : panda.links()) total += l.spheres.size();
  EXPECT_GT(total, 11u);
  EXPECT_LE(total, 59u);  // the shipped panda_spherized.urdf's count
  EXPECT_NE(warningWith(panda, "spherized 11 links"), "");
}

}  // namespace
}  // namespace jitstar
