// The collision geometry of a URDF's links as shapes and triangle meshes: every
// <collision> element, meshes read with assimp, in the link frame.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

/** The largest extent of a collision shape or mesh (metres) loadCollisionGeometry takes:
 *  a larger box, cylinder or mesh is an error naming the link. */
constexpr double kMaxShapeExtent = 1e3;

/** Where loadCollisionGeometry looks for mesh files. */
struct GeometryOptions {
  /** Package folders, searched first for `package://PKG/rest` as DIR/PKG/rest (like
   *  ROS_PACKAGE_PATH; the CLI's --package-path). The environment variable
   *  JITSTAR_PACKAGE_PATH (colon-separated) is searched after these. */
  std::vector<std::string> packagePath;
  /** Reads JITSTAR_PACKAGE_PATH (off: packagePath only). */
  bool usePackagePathEnvironment{true};
  /** A link with a <sphere> is given by its spheres only, its other elements not read
   *  (RobotModel::fromUrdf's rule: such a link's spheres are its collision model). */
  bool spheresOnlyWhereGiven{false};
};

/** One <collision> element of a link. */
struct LinkGeometry {
  enum class Type { Mesh, Box, Cylinder, Sphere };
  std::string link;
  Type type{Type::Mesh};
  /** Box: the size along x, y, z. Cylinder: (radius, length, 0), axis z. Sphere:
   *  (radius, 0, 0). Mesh: unused (zero). */
  Eigen::Vector3d dims{Eigen::Vector3d::Zero()};
  /** The element's <origin>: the shape's frame in the link frame. */
  Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};
  /** The mesh's scale (each component finite and > 0); 1 1 1 for the other types. */
  Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
  std::string meshUri;   ///< the filename as the URDF gives it (meshes)
  std::string meshFile;  ///< the file it resolved to (meshes)
  /** Meshes: the vertices in the shape frame with the scale applied (a point of the link
   *  frame is origin * v), and the triangles (vertex indices, at least one of non-zero
   *  area). Open or non-manifold meshes are kept as they are. */
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/** A triangle mesh in one frame. */
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/** Reads every link's <collision> elements, in URDF order (links in document order).
 *  Numbers are read strictly (each must parse completely and be finite, as
 *  RobotModel::fromUrdf does). Meshes are read with assimp (STL, OBJ, COLLADA and the
 *  other formats it knows; a COLLADA file's up axis is ignored, ROS's z-up convention,
 *  its unit is applied). Mesh filenames resolve as ROS does for a URDF beside its meshes:
 *  `package://PKG/rest` as DIR/PKG/rest for each DIR of the package path, then, for the
 *  URDF's folder and each of its parents D, D/PKG/rest, and D/rest when D's name is PKG;
 *  `file:///abs` as /abs; a relative filename (or `file://rel`) against the URDF's folder.
 *  RobotError (naming the link, and the file where there is one) for: a mesh not found
 *  (listing where it was looked for), one assimp cannot read, a mesh without a triangle
 *  of non-zero area, a scale or size component that is zero, negative or not finite, a shape larger
 *  than kMaxShapeExtent,
 *  and a <capsule> (not a URDF shape urdfdom reads). */
std::vector<LinkGeometry> loadCollisionGeometry(const std::string& urdfPath,
                                                const GeometryOptions& options = {});

/** The mesh file a URDF filename resolves to, by the rules of loadCollisionGeometry;
 *  RobotError naming the filename and the places tried when there is none. */
std::string resolveMeshFile(const std::string& filename, const std::string& urdfPath,
                            const GeometryOptions& options = {});

/** The geometry as triangles in the link frame: a mesh as it is (origin and scale
 *  applied), a box as 12 triangles, a cylinder as a closed prism of `segments` sides
 *  circumscribing it (the prism contains the cylinder), a sphere as no triangles (it is
 *  its centre and radius). */
TriangleMesh linkFrameMesh(const LinkGeometry& geometry, int segments = 32);

}  // namespace jitstar
