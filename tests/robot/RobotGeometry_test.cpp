// A URDF's collision geometry: shapes with their origins, meshes read by assimp with their
// scale, package:// names resolved beside the URDF and on the package path, bad input
// named.
#include "jitstar/RobotGeometry.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::TempDir;
using testing::writeFile;

template <typename F>
void expectRobotError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected RobotError mentioning '" << *parts.begin() << "'";
  } catch (const RobotError& e) {
    for (const auto& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

/** A one-link robot whose link "body" has the given <collision> elements. */
std::string bodyUrdf(const std::string& collisions) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\"><link name=\"body\">" + collisions +
         "</link></robot>\n";
}

std::string meshCollision(const std::string& filename, const std::string& extra = "") {
  return "<collision><geometry><mesh filename=\"" + filename + "\"" + extra +
         "/></geometry></collision>";
}

/** A unit tetrahedron as an OBJ file. */
const char* kTetrahedron =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

TEST(RobotGeometry, PandaMeshesLoadThroughPackageNamesBesideTheUrdf) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const auto geometry = loadCollisionGeometry(testing::sharedData("robots/panda/panda.urdf"));
  ASSERT_EQ(geometry.size(), 11u);
  EXPECT_EQ(geometry.front().link, "panda_link0");  // document order
  for (const LinkGeometry& g : geometry) {
    SCOPED_TRACE(g.link);
    EXPECT_EQ(g.type, LinkGeometry::Type::Mesh);
    EXPECT_NE(g.meshFile.find("meshes/collision/"), std::string::npos) << g.meshFile;
    EXPECT_GE(g.triangles.size(), 12u);
    for (const auto& t : g.triangles) {
      for (int k = 0; k < 3; ++k) ASSERT_LT(static_cast<std::size_t>(t[k]), g.vertices.size());
    }
    // The Panda's links are a few decimetres at most: metres, not millimetres.
    double extent = 0.0;
    for (const auto& v : g.vertices) extent = std::max(extent, v.norm());
    EXPECT_GT(extent, 0.02);
    EXPECT_LT(extent, 0.5);
  }
}

TEST(RobotGeometry, BaxterShapesKeepTheirKindsSizesAndOrigins) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter.urdf");
  const auto geometry = loadCollisionGeometry(testing::sharedData("robots/baxter/baxter.urdf"));
  ASSERT_EQ(geometry.size(), 42u);
  std::map<LinkGeometry::Type, int> kinds;
  for (const LinkGeometry& g : geometry) ++kinds[g.type];
  EXPECT_EQ(kinds[LinkGeometry::Type::Mesh], 7);
  EXPECT_EQ(kinds[LinkGeometry::Type::Sphere], 1);
  EXPECT_EQ(kinds[LinkGeometry::Type::Box], 12);
  EXPECT_EQ(kinds[LinkGeometry::Type::Cylinder], 22);
  const auto shoulder = std::find_if(geometry.begin(), geometry.end(), [](const LinkGeometry& g) {
    return g.link == "right_upper_shoulder";
  });
  ASSERT_NE(shoulder, geometry.end());
  EXPECT_EQ(shoulder->type, LinkGeometry::Type::Cylinder);
  EXPECT_DOUBLE_EQ(shoulder->dims[0], 0.06);
  EXPECT_DOUBLE_EQ(shoulder->dims[1], 0.2722);
  EXPECT_DOUBLE_EQ(shoulder->origin.translation().z(), 0.1361);
}

TEST(RobotGeometry, OriginAndScaleAreApplied) {
  TempDir dir;
  writeFile(dir.file("tet.obj"), kTetrahedron);
  writeFile(dir.file("r.urdf"),
            bodyUrdf("<collision><origin xyz=\"1 2 3\" rpy=\"0 0 1.5707963267948966\"/>"
                     "<geometry><mesh filename=\"tet.obj\" scale=\"2 3 4\"/></geometry>"
                     "</collision>"));
  const auto geometry = loadCollisionGeometry(dir.file("r.urdf"));
  ASSERT_EQ(geometry.size(), 1u);
  const TriangleMesh m = linkFrameMesh(geometry[0]);
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 4u);
  // (1,0,0) scaled to (2,0,0), turned a quarter about z to (0,2,0), moved by (1,2,3).
  bool found = false;
  for (const auto& v : m.vertices) found = found || (v - Eigen::Vector3d(1, 4, 3)).norm() < 1e-9;
  EXPECT_TRUE(found);
}

TEST(RobotGeometry, PackageNamesResolveBesideTheUrdfItsParentsAndThePackagePath) {
  TempDir dir;
  const auto& root = dir.path();
  std::filesystem::create_directories(root / "robot_description" / "urdf");
  std::filesystem::create_directories(root / "robot_description" / "meshes");
  std::filesystem::create_directories(root / "elsewhere" / "other_pkg" / "meshes");
  writeFile((root / "robot_description" / "meshes" / "a.obj").string(), kTetrahedron);
  writeFile((root / "elsewhere" / "other_pkg" / "meshes" / "b.obj").string(), kTetrahedron);
  const std::string urdf = (root / "robot_description" / "urdf" / "r.urdf").string();
  writeFile(urdf, bodyUrdf(""));
  // The package is a parent folder of the URDF (ROS's layout).
  const auto a = root / "robot_description" / "meshes" / "a.obj";
  EXPECT_TRUE(std::filesystem::equivalent(
      resolveMeshFile("package://robot_description/meshes/a.obj", urdf), a));
  // A relative name against the URDF's folder, and file://.
  EXPECT_TRUE(std::filesystem::equivalent(resolveMeshFile("../meshes/a.obj", urdf), a));
  EXPECT_TRUE(std::filesystem::equivalent(resolveMeshFile("file://" + a.string(), urdf), a));
  // Another package: only on the package path (option, or environment).
  expectRobotError([&] { resolveMeshFile("package://other_pkg/meshes/b.obj", urdf); },
                   {"package://other_pkg/meshes/b.obj", "not found", "--package-path"});
  GeometryOptions options;
  options.packagePath = {(root / "elsewhere").string()};
  EXPECT_EQ(resolveMeshFile("package://other_pkg/meshes/b.obj", urdf, options),
            (root / "elsewhere" / "other_pkg" / "meshes" / "b.obj").string());
  ::setenv("JITSTAR_PACKAGE_PATH", ("/nonexistent:" + (root / "elsewhere").string()).c_str(), 1);
  EXPECT_EQ(resolveMeshFile("package://other_pkg/meshes/b.obj", urdf),
            (root / "elsewhere" / "other_pkg" / "meshes" / "b.obj").string());
  GeometryOptions noEnvironment;
  noEnvironment.usePackagePathEnvironment = false;
  EXPECT_THROW(resolveMeshFile("package://other_pkg/meshes/b.obj", urdf, noEnvironment),
               RobotError);
  ::unsetenv("JITSTAR_PACKAGE_PATH");
}

TEST(RobotGeometry, BadMeshesAreErrorsNamingTheLinkAndFile) {
  TempDir dir;
  writeFile(dir.file("tet.obj"), kTetrahedron);
  writeFile(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  writeFile(dir.file("flat.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  const auto load = [&](const std::string& collision) {
    writeFile(dir.file("r.urdf"), bodyUrdf(collision));
    return loadCollisionGeometry(dir.file("r.urdf"));
  };
  expectRobotError([&] { load(meshCollision("missing.stl")); },
                   {"link 'body'", "missing.stl", "not found"});
  for (const char* scale : {"0 1 1", "1 -1 1", "1 1 1e999"}) {
    SCOPED_TRACE(scale);
    expectRobotError(
        [&] { load(meshCollision("tet.obj", std::string(" scale=\"") + scale + "\"")); },
        {"link 'body'", "scale"});
  }
  expectRobotError([&] { load(meshCollision("points.obj")); }, {"link 'body'", "points.obj"});
  expectRobotError([&] { load(meshCollision("flat.obj")); },
                   {"link 'body'", "flat.obj", "zero area"});
  expectRobotError(
      [&] { load("<collision><geometry><box size=\"0.1 0 0.1\"/></geometry></collision>"); },
      {"link 'body'", "<box>"});
  expectRobotError(
      [&] {
        load("<collision><geometry><cylinder radius=\"-1\" length=\"1\"/></geometry></collision>");
      },
      {"link 'body'", "<cylinder>"});
  EXPECT_EQ(load(meshCollision("tet.obj")).size(), 1u);
}

TEST(RobotGeometry, BoxAndCylinderMeshesContainTheShape) {
  LinkGeometry box;
  box.type = LinkGeometry::Type::Box;
  box.dims = Eigen::Vector3d(0.2, 0.4, 0.6);
  const TriangleMesh b = linkFrameMesh(box);
  EXPECT_EQ(b.triangles.size(), 12u);
  for (const auto& v : b.vertices)
    EXPECT_NEAR(v.cwiseAbs().cwiseQuotient(box.dims / 2).maxCoeff(), 1.0, 1e-12);
  LinkGeometry cylinder;
  cylinder.type = LinkGeometry::Type::Cylinder;
  cylinder.dims = Eigen::Vector3d(0.1, 0.5, 0.0);
  const TriangleMesh c = linkFrameMesh(cylinder, 16);
  EXPECT_EQ(c.triangles.size(), 64u);
  for (const auto& v : c.vertices) {
    const double r = v.head<2>().norm();
    if (r > 0.0) {
      EXPECT_NEAR(r * std::cos(M_PI / 16), 0.1, 1e-12);  // the sides touch the cylinder
    }
  }
}

}  // namespace
}  // namespace jitstar
