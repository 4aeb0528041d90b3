// loadCollisionGeometry: a URDF's <collision> elements (UrdfCollisions.h) with their mesh
// files resolved and read by assimp.
#include "jitstar/RobotGeometry.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/stat.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdlib>
#include <map>

#include "robot/InputFile.h"
#include "robot/UrdfCollisions.h"

namespace jitstar {

namespace {

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string baseName(const std::string& path) {
  std::string p = path;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  const auto slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

std::string join(const std::string& dir, const std::string& rest) {
  if (dir.empty()) return rest;
  return dir.back() == '/' ? dir + rest : dir + "/" + rest;
}

bool isRegularFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/** The absolute form of a folder (realpath), or the folder itself when it has none. */
std::string absoluteFolder(const std::string& dir) {
  char* resolved = ::realpath(dir.c_str(), nullptr);
  if (!resolved) return dir;
  std::string out(resolved);
  std::free(resolved);
  return out;
}

std::vector<std::string> packageDirectories(const GeometryOptions& options) {
  std::vector<std::string> dirs = options.packagePath;
  if (options.usePackagePathEnvironment) {
    if (const char* env = std::getenv("JITSTAR_PACKAGE_PATH")) {
      std::string all(env);
      std::size_t start = 0;
      while (start <= all.size()) {
        const auto colon = all.find(':', start);
        const std::string dir =
            all.substr(start, colon == std::string::npos ? colon : colon - start);
        if (!dir.empty()) dirs.push_back(dir);
        if (colon == std::string::npos) break;
        start = colon + 1;
      }
    }
  }
  return dirs;
}

/** The candidate files of a filename, in the order they are tried. */
std::vector<std::string> candidates(const std::string& filename, const std::string& urdfPath,
                                    const GeometryOptions& options) {
  const std::string urdfDir = folderOf(urdfPath);
  const std::string package = "package://";
  const std::string file = "file://";
  std::vector<std::string> out;
  if (filename.compare(0, package.size(), package) == 0) {
    const std::string path = filename.substr(package.size());
    const auto slash = path.find('/');
    const std::string pkg = slash == std::string::npos ? "" : path.substr(0, slash);
    const std::string rest = slash == std::string::npos ? path : path.substr(slash + 1);
    for (const std::string& dir : packageDirectories(options)) {
      if (!pkg.empty()) out.push_back(join(join(dir, pkg), rest));
    }
    // The URDF's folder and its parents, as for a URDF kept beside its meshes.
    std::string dir = absoluteFolder(urdfDir);
    for (int depth = 0; depth < 64; ++depth) {
      if (!pkg.empty()) out.push_back(join(join(dir, pkg), rest));
      if (pkg.empty() || baseName(dir) == pkg) out.push_back(join(dir, rest));
      if (dir == "/" || dir.empty()) break;
      dir = folderOf(dir);
    }
    return out;
  }
  std::string path = filename;
  if (path.compare(0, file.size(), file) == 0) path = path.substr(file.size());
  out.push_back(!path.empty() && path.front() == '/' ? path : join(urdfDir, path));
  return out;
}

std::string where(const std::string& link) { return "link '" + link + "'"; }

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0 && v <= kMaxShapeExtent; }

/** Appends the meshes of a node and its children, their vertices in the file's frame. */
void addNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             LinkGeometry& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are no surface
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    addNode(scene, *node.mChildren[c], transform, out);
  }
}

void readMesh(LinkGeometry& g) {
  Assimp::Importer importer;
  // ROS's convention: z is up, whatever a COLLADA file says (its unit is still applied).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      g.meshFile, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    throw RobotError(where(g.link) + ": mesh '" + g.meshFile +
                     "' cannot be read: " + importer.GetErrorString());
  }
  addNode(*scene, *scene->mRootNode, aiMatrix4x4(), g);
  for (Eigen::Vector3d& v : g.vertices) v = v.cwiseProduct(g.scale);
  bool anyArea = false;
  for (const Eigen::Vector3i& t : g.triangles) {
    const Eigen::Vector3d a = g.vertices[t[1]] - g.vertices[t[0]];
    const Eigen::Vector3d b = g.vertices[t[2]] - g.vertices[t[0]];
    if (a.cross(b).norm() > 0.0) anyArea = true;
  }
  bool finite = true;
  for (const Eigen::Vector3d& v : g.vertices) {
    finite = finite && v.allFinite() && v.cwiseAbs().maxCoeff() <= kMaxShapeExtent;
  }
  if (!finite) {
    throw RobotError(where(g.link) + ": mesh '" + g.meshFile +
                     "' has a vertex that is not finite or farther than " +
                     std::to_string(static_cast<int>(kMaxShapeExtent)) + " m (after its scale)");
  }
  if (!anyArea) {
    throw RobotError(
        where(g.link) + ": mesh '" + g.meshFile +
        (g.triangles.empty() ? "' has no triangles" : "' has only triangles of zero area"));
  }
}

LinkGeometry shapeGeometry(const std::string& link, const CollisionShape& s,
                           const std::string& urdfPath, const GeometryOptions& options) {
  LinkGeometry g;
  g.link = link;
  g.origin = s.origin;
  if (s.kind == "capsule") {
    throw RobotError(where(link) +
                     ": <capsule> collision geometry is not a URDF shape (use a cylinder)");
  }
  if (s.kind == "box") {
    g.type = LinkGeometry::Type::Box;
    if (s.dims.size() != 3) throw RobotError(where(link) + ": <box> without a size");
    g.dims = Eigen::Vector3d(s.dims[0], s.dims[1], s.dims[2]);
    if (!(positiveFinite(s.dims[0]) && positiveFinite(s.dims[1]) && positiveFinite(s.dims[2]))) {
      throw RobotError(where(link) + ": <box> size must be three numbers > 0 and at most 1000 (m)");
    }
    return g;
  }
  if (s.kind == "cylinder") {
    g.type = LinkGeometry::Type::Cylinder;
    if (s.dims.size() != 2) throw RobotError(where(link) + ": <cylinder> without radius or length");
    g.dims = Eigen::Vector3d(s.dims[0], s.dims[1], 0.0);
    if (!(positiveFinite(s.dims[0]) && positiveFinite(s.dims[1]))) {
      throw RobotError(where(link) +
                       ": <cylinder> radius and length must be > 0 and at most 1000 (m)");
    }
    return g;
  }
  g.type = LinkGeometry::Type::Mesh;
  g.meshUri = s.filename;
  g.scale = s.scale;
  if (s.filename.empty()) throw RobotError(where(link) + ": <mesh> without a filename");
  if (!(positiveFinite(s.scale[0]) && positiveFinite(s.scale[1]) && positiveFinite(s.scale[2]))) {
    throw RobotError(where(link) + ": mesh '" + s.filename +
                     "': scale must be three finite numbers > 0 (at most 1000)");
  }
  try {
    g.meshFile = resolveMeshFile(s.filename, urdfPath, options);
  } catch (const RobotError& e) {
    throw RobotError(where(link) + ": " + e.what());
  }
  readMesh(g);
  return g;
}

}  // namespace

std::string resolveMeshFile(const std::string& filename, const std::string& urdfPath,
                            const GeometryOptions& options) {
  const std::vector<std::string> tried = candidates(filename, urdfPath, options);
  for (const std::string& c : tried) {
    if (isRegularFile(c)) return c;
  }
  std::string list;
  for (std::size_t i = 0; i < tried.size() && i < 6; ++i) list += (i ? ", " : "") + tried[i];
  if (tried.size() > 6) list += " and " + std::to_string(tried.size() - 6) + " more";
  const bool package = filename.compare(0, 10, "package://") == 0;
  throw RobotError(
      "mesh '" + filename + "' not found (tried " + list + ")" +
      (package ? "; --package-path DIR or JITSTAR_PACKAGE_PATH adds DIR/PKG/..." : ""));
}

std::vector<LinkGeometry> loadCollisionGeometry(const std::string& urdfPath,
                                                const GeometryOptions& options) {
  std::string text;
  try {
    text = readInputFile(urdfPath, "URDF");
  } catch (const InputFileError& e) {
    throw RobotError(e.what());
  }
  std::map<std::string, LinkCollisions> collisions;
  try {
    collisions = readUrdfCollisions(text);
  } catch (const RobotError& e) {
    throw RobotError("URDF '" + urdfPath + "': " + e.what());
  }
  std::vector<std::pair<std::size_t, const std::string*>> order;
  for (const auto& [link, c] : collisions) order.emplace_back(c.order, &link);
  std::sort(order.begin(), order.end());
  std::vector<LinkGeometry> out;
  for (const auto& [index, name] : order) {
    (void)index;
    const LinkCollisions& c = collisions.at(*name);
    for (const LinkSphere& s : c.spheres) {
      LinkGeometry g;
      g.link = *name;
      g.type = LinkGeometry::Type::Sphere;
      g.dims = Eigen::Vector3d(s.radius, 0.0, 0.0);
      g.origin.translation() = s.center;
      out.push_back(std::move(g));
    }
    if (options.spheresOnlyWhereGiven && !c.spheres.empty()) continue;
    for (const CollisionShape& s : c.shapes) {
      try {
        out.push_back(shapeGeometry(*name, s, urdfPath, options));
      } catch (const RobotError& e) {
        throw RobotError("URDF '" + urdfPath + "': " + e.what());
      }
    }
  }
  return out;
}

TriangleMesh linkFrameMesh(const LinkGeometry& g, int segments) {
  TriangleMesh m;
  switch (g.type) {
    case LinkGeometry::Type::Mesh:
      for (const Eigen::Vector3d& v : g.vertices) m.vertices.push_back(g.origin * v);
      m.triangles = g.triangles;
      break;
    case LinkGeometry::Type::Box: {
      const Eigen::Vector3d h = g.dims / 2.0;
      for (int i = 0; i < 8; ++i) {
        m.vertices.push_back(g.origin * Eigen::Vector3d((i & 1) ? h.x() : -h.x(),
                                                        (i & 2) ? h.y() : -h.y(),
                                                        (i & 4) ? h.z() : -h.z()));
      }
      // Two triangles per face, outward normals.
      const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& f : faces) {
        m.triangles.emplace_back(f[0], f[1], f[2]);
        m.triangles.emplace_back(f[0], f[2], f[3]);
      }
      break;
    }
    case LinkGeometry::Type::Cylinder: {
      const int n = std::max(segments, 3);
      const double r = g.dims[0] / std::cos(M_PI / n);  // the sides touch the cylinder
      const double h = g.dims[1] / 2.0;
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * (i + 0.5) / n;
        m.vertices.push_back(g.origin * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -h));
        m.vertices.push_back(g.origin * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), h));
      }
      const int bottom = static_cast<int>(m.vertices.size());
      m.vertices.push_back(g.origin * Eigen::Vector3d(0.0, 0.0, -h));
      m.vertices.push_back(g.origin * Eigen::Vector3d(0.0, 0.0, h));
      for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
        m.triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
        m.triangles.emplace_back(bottom, 2 * j, 2 * i);
        m.triangles.emplace_back(bottom + 1, 2 * i + 1, 2 * j + 1);
      }
      break;
    }
    case LinkGeometry::Type::Sphere:
      break;  // a sphere is its centre and radius
  }
  return m;
}

}  // namespace jitstar
