// Covering spheres of a link's collision geometry: the surface as small convex pieces,
// clustered; each sphere the smallest ball around its pieces' corners.
#include "jitstar/Spherize.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <list>
#include <map>
#include <random>

namespace jitstar {

namespace {

using Vec = Eigen::Vector3d;

/** A small convex piece of the surface: the convex hull of its corners contains it (a
 *  triangle: 3 corners; a cylinder's side over an arc: 6). */
struct Piece {
  std::array<Vec, 6> p;
  int n{0};
  Vec centroid{Vec::Zero()};
  double area{0.0};
};

void addTriangle(std::vector<Piece>& out, const Vec& a, const Vec& b, const Vec& c, double maxEdge,
                 int depth = 0) {
  const double longest = std::max({(a - b).norm(), (b - c).norm(), (c - a).norm()});
  if (longest > maxEdge && depth < 10) {
    const Vec ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
    addTriangle(out, a, ab, ca, maxEdge, depth + 1);
    addTriangle(out, ab, b, bc, maxEdge, depth + 1);
    addTriangle(out, ca, bc, c, maxEdge, depth + 1);
    addTriangle(out, ab, bc, ca, maxEdge, depth + 1);
    return;
  }
  Piece piece;
  piece.p[0] = a;
  piece.p[1] = b;
  piece.p[2] = c;
  piece.n = 3;
  piece.centroid = (a + b + c) / 3;
  piece.area = 0.5 * (b - a).cross(c - a).norm();
  out.push_back(piece);
}

/** A cylinder's surface: the side over each arc [phi_k, phi_k+1] lies in the wedge of the
 *  arc's ends and their tangents' intersection; each cap in the circumscribed polygon. */
void addCylinder(std::vector<Piece>& out, const LinkGeometry& g, double maxEdge) {
  const double r = g.dims[0], len = g.dims[1];
  const int n = std::max(16, static_cast<int>(std::ceil(2 * M_PI * r / maxEdge)));
  const int m = std::max(1, static_cast<int>(std::ceil(len / maxEdge)));
  const double step = 2 * M_PI / n;
  const double outer = r / std::cos(step / 2);
  const auto at = [&](double radius, double angle, double z) {
    return g.origin * Vec(radius * std::cos(angle), radius * std::sin(angle), z);
  };
  for (int k = 0; k < n; ++k) {
    const double a0 = k * step, a1 = (k + 1) * step, mid = (k + 0.5) * step;
    for (int i = 0; i < m; ++i) {
      const double z0 = -len / 2 + len * i / m, z1 = -len / 2 + len * (i + 1) / m;
      Piece piece;
      piece.p = {at(r, a0, z0), at(outer, mid, z0), at(r, a1, z0),
                 at(r, a0, z1), at(outer, mid, z1), at(r, a1, z1)};
      piece.n = 6;
      piece.centroid = at(r, mid, (z0 + z1) / 2);
      piece.area = r * step * (z1 - z0);
      out.push_back(piece);
    }
    for (const double z : {-len / 2, len / 2}) {
      addTriangle(out, g.origin * Vec(0, 0, z), at(outer, mid, z), at(outer, mid + step, z),
                  maxEdge);
    }
  }
}

/** The smallest ball around points (Welzl's algorithm with move-to-front, Gaertner's
 *  form); the radius is then the largest distance to a point, so every point is inside
 *  whatever rounding did. */
class MinBall {
 public:
  explicit MinBall(std::vector<Vec> points) : points_(points.begin(), points.end()) {
    if (points_.empty()) return;
    support_.reserve(4);
    moveToFront(points_.end());
    radius_ = 0.0;
    for (const Vec& p : points_) radius_ = std::max(radius_, (p - centre_).norm());
  }
  const Vec& centre() const { return centre_; }
  double radius() const { return radius_; }

 private:
  void fromSupport() {
    if (support_.empty()) {
      centre_ = points_.front();
      radius2_ = -1.0;
      return;
    }
    const Vec& s0 = support_[0];
    const int k = static_cast<int>(support_.size()) - 1;
    if (k == 0) {
      centre_ = s0;
      radius2_ = 0.0;
      return;
    }
    Eigen::MatrixXd a(3, k);
    for (int j = 0; j < k; ++j) a.col(j) = support_[j + 1] - s0;
    const Eigen::MatrixXd m = a.transpose() * a;
    const Eigen::VectorXd rhs = 0.5 * m.diagonal();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(m);
    qr.setThreshold(1e-12);
    if (qr.rank() < k) {
      // Degenerate support (collinear or coplanar corners): keep the ball as it was; the
      // final radius still covers every point.
      degenerate_ = true;
      return;
    }
    centre_ = s0 + a * qr.solve(rhs);
    radius2_ = 0.0;
    for (const Vec& s : support_) radius2_ = std::max(radius2_, (s - centre_).squaredNorm());
  }

  void moveToFront(std::list<Vec>::iterator end) {
    degenerate_ = false;
    fromSupport();
    if (support_.size() == 4 || degenerate_) return;
    for (auto it = points_.begin(); it != end;) {
      const auto next = std::next(it);
      if ((*it - centre_).squaredNorm() > radius2_ * (1 + 1e-12) + 1e-24) {
        support_.push_back(*it);
        moveToFront(it);
        support_.pop_back();
        points_.splice(points_.begin(), points_, it);
      }
      it = next;
    }
  }

  std::list<Vec> points_;
  std::vector<Vec> support_;
  Vec centre_{Vec::Zero()};
  double radius2_{-1.0};
  double radius_{0.0};
  bool degenerate_{false};
};

/** The radius a ball at c needs to hold the piece. */
double reach(const Piece& piece, const Vec& c) {
  double d = 0.0;
  for (int j = 0; j < piece.n; ++j) d = std::max(d, (piece.p[j] - c).squaredNorm());
  return std::sqrt(d);
}

/** The balls of a clustering (cluster index per piece); empty clusters are dropped. */
std::vector<LinkSphere> clusterBalls(const std::vector<Piece>& pieces,
                                     const std::vector<int>& cluster, int k) {
  std::vector<std::vector<Vec>> corners(k);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (int j = 0; j < pieces[i].n; ++j) corners[cluster[i]].push_back(pieces[i].p[j]);
  }
  std::vector<LinkSphere> balls;
  for (auto& c : corners) {
    if (c.empty()) continue;
    std::sort(c.begin(), c.end(), [](const Vec& a, const Vec& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    c.erase(std::unique(c.begin(), c.end()), c.end());
    const MinBall ball(std::move(c));
    balls.push_back({ball.centre(), ball.radius()});
  }
  return balls;
}

/** k seeds by farthest-point traversal (Gonzalez): each new seed is the piece that the
 *  seeds so far reach worst. */
std::vector<Vec> farthestSeeds(const std::vector<Piece>& pieces, int k) {
  Vec mean = Vec::Zero();
  double area = 0.0;
  for (const Piece& p : pieces) {
    mean += p.area * p.centroid;
    area += p.area;
  }
  mean = area > 0 ? Vec(mean / area) : pieces.front().centroid;
  std::vector<double> best(pieces.size());
  std::size_t first = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    best[i] = reach(pieces[i], mean);
    if (best[i] > best[first]) first = i;
  }
  std::vector<Vec> seeds{pieces[first].centroid};
  while (static_cast<int>(seeds.size()) < k) {
    std::size_t far = 0;
    double farDistance = -1.0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      best[i] = seeds.size() == 1 ? reach(pieces[i], seeds[0])
                                  : std::min(best[i], reach(pieces[i], seeds.back()));
      if (best[i] > farDistance) {
        farDistance = best[i];
        far = i;
      }
    }
    if (farDistance <= 0.0) break;
    seeds.push_back(pieces[far].centroid);
  }
  return seeds;
}

/** k seeds evenly spaced along the principal axis of the pieces' centroids (area
 *  weighted), over the extent of the centroids along it. */
std::vector<Vec> axisSeeds(const std::vector<Piece>& pieces, int k) {
  Vec mean = Vec::Zero();
  double area = 0.0;
  for (const Piece& p : pieces) {
    mean += (p.area + 1e-12) * p.centroid;
    area += p.area + 1e-12;
  }
  mean /= area;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Piece& p : pieces) {
    const Vec d = p.centroid - mean;
    cov += (p.area + 1e-12) * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
  const Vec axis = eigen.eigenvectors().col(2);  // the largest eigenvalue's
  double lo = INFINITY, hi = -INFINITY;
  for (const Piece& p : pieces) {
    const double t = (p.centroid - mean).dot(axis);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  std::vector<Vec> out;
  for (int i = 0; i < k; ++i) out.push_back(mean + (lo + (hi - lo) * (i + 0.5) / k) * axis);
  return out;
}

std::vector<int> nearestCentre(const std::vector<Piece>& pieces, const std::vector<Vec>& centres,
                               bool byReach) {
  std::vector<int> cluster(pieces.size(), 0);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    double best = INFINITY;
    for (std::size_t c = 0; c < centres.size(); ++c) {
      const double d =
          byReach ? reach(pieces[i], centres[c]) : (pieces[i].centroid - centres[c]).squaredNorm();
      if (d < best) {
        best = d;
        cluster[i] = static_cast<int>(c);
      }
    }
  }
  return cluster;
}

double volumeProxy(const std::vector<LinkSphere>& balls) {
  double v = 0.0;
  for (const LinkSphere& b : balls) v += b.radius * b.radius * b.radius;
  return v;
}

/** Candidate coverings with at most k spheres: k-means on the pieces' centroids (area
 *  weighted) and the k-centre iteration (each piece to the centre that reaches it best,
 *  centres moved to their clusters' balls), both from farthest-point seeds. */
std::vector<std::vector<LinkSphere>> coverings(const std::vector<Piece>& pieces, int k) {
  const std::vector<Vec> seeds = farthestSeeds(pieces, k);
  const int kk = static_cast<int>(seeds.size());
  std::vector<std::vector<LinkSphere>> out;
  // k-means.
  {
    std::vector<Vec> centres = seeds;
    std::vector<int> cluster = nearestCentre(pieces, centres, false);
    for (int iteration = 0; iteration < 30; ++iteration) {
      std::vector<Vec> sum(kk, Vec::Zero());
      std::vector<double> weight(kk, 0.0);
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        const double w = pieces[i].area + 1e-12;
        sum[cluster[i]] += w * pieces[i].centroid;
        weight[cluster[i]] += w;
      }
      for (int c = 0; c < kk; ++c) {
        if (weight[c] > 0) centres[c] = sum[c] / weight[c];
      }
      std::vector<int> next = nearestCentre(pieces, centres, false);
      if (next == cluster) break;
      cluster = std::move(next);
    }
    out.push_back(clusterBalls(pieces, cluster, kk));
  }
  // k-centre, from farthest-point seeds and from seeds spread along the principal axis
  // (slabs of an elongated link, their centres inside it).
  for (const std::vector<Vec>& start : {seeds, axisSeeds(pieces, k)}) {
    std::vector<int> cluster = nearestCentre(pieces, start, true);
    std::vector<LinkSphere> best = clusterBalls(pieces, cluster, static_cast<int>(start.size()));
    std::vector<LinkSphere> balls = best;
    for (int iteration = 0; iteration < 15; ++iteration) {
      std::vector<Vec> centres;
      for (const LinkSphere& b : balls) centres.push_back(b.center);
      std::vector<int> next = nearestCentre(pieces, centres, true);
      if (next == cluster) break;
      cluster = std::move(next);
      balls = clusterBalls(pieces, cluster, static_cast<int>(centres.size()));
      if (volumeProxy(balls) < volumeProxy(best)) best = balls;
    }
    out.push_back(best);
  }
  return out;
}

/** Nearest-point distances to a point set (a k-d tree). */
class PointTree {
 public:
  explicit PointTree(std::vector<Vec> points) : points_(std::move(points)) {
    order_.resize(points_.size());
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    build(0, order_.size(), 0);
  }
  double distance(const Vec& q) const {
    double best = INFINITY;
    search(q, 0, order_.size(), 0, best);
    return std::sqrt(best);
  }

 private:
  void build(std::size_t begin, std::size_t end, int axis) {
    if (end - begin <= 8) return;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
        [&](std::size_t a, std::size_t b) { return points_[a][axis] < points_[b][axis]; });
    build(begin, mid, (axis + 1) % 3);
    build(mid + 1, end, (axis + 1) % 3);
  }
  void search(const Vec& q, std::size_t begin, std::size_t end, int axis, double& best) const {
    if (end - begin <= 8) {
      for (std::size_t i = begin; i < end; ++i) {
        best = std::min(best, (points_[order_[i]] - q).squaredNorm());
      }
      return;
    }
    const std::size_t mid = begin + (end - begin) / 2;
    const Vec& m = points_[order_[mid]];
    best = std::min(best, (m - q).squaredNorm());
    const double d = q[axis] - m[axis];
    const int next = (axis + 1) % 3;
    if (d < 0) {
      search(q, begin, mid, next, best);
      if (d * d < best) search(q, mid + 1, end, next, best);
    } else {
      search(q, mid + 1, end, next, best);
      if (d * d < best) search(q, begin, mid, next, best);
    }
  }
  std::vector<Vec> points_;
  std::vector<std::size_t> order_;
};

/** Points on the boundary of the union: evenly spread on each sphere (a Fibonacci
 *  lattice), those inside another sphere left out. */
std::vector<Vec> unionBoundary(const std::vector<LinkSphere>& spheres, std::size_t perSphere) {
  double largest = 0.0;
  for (const LinkSphere& s : spheres) largest = std::max(largest, s.radius);
  std::vector<Vec> out;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const LinkSphere& s = spheres[i];
    const double share = largest > 0 ? (s.radius * s.radius) / (largest * largest) : 1.0;
    const int n = std::max(40, static_cast<int>(std::ceil(perSphere * share)));
    for (int j = 0; j < n; ++j) {
      const double z = 1.0 - (2.0 * j + 1.0) / n;
      const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
      const Vec q =
          s.center + s.radius * Vec(rho * std::cos(golden * j), rho * std::sin(golden * j), z);
      bool inside = false;
      for (std::size_t k = 0; k < spheres.size() && !inside; ++k) {
        inside = k != i && (q - spheres[k].center).norm() < spheres[k].radius - 1e-12;
      }
      if (!inside) out.push_back(q);
    }
  }
  return out;
}

/** Moves each sphere's centre while that lowers the union's over-approximation (a pattern
 *  search; `over` measures it). Each piece stays with a sphere that holds it, and a
 *  sphere's radius is always the largest distance to its pieces' corners, so the union
 *  still holds every piece; a sphere left with no piece of its own is dropped. */
template <typename Over>
std::vector<LinkSphere> refineCentres(const std::vector<Piece>& pieces,
                                      std::vector<LinkSphere> balls, const Over& over) {
  const std::size_t k = balls.size();
  std::vector<std::vector<Vec>> corners(k);
  for (const Piece& piece : pieces) {
    std::size_t owner = 0;
    double slack = INFINITY;
    for (std::size_t i = 0; i < k; ++i) {
      const double s = reach(piece, balls[i].center) - balls[i].radius;
      if (s < slack) {
        slack = s;
        owner = i;
      }
    }
    for (int j = 0; j < piece.n; ++j) corners[owner].push_back(piece.p[j]);
  }
  const auto radiusAt = [](const std::vector<Vec>& c, const Vec& centre) {
    double r = 0.0;
    for (const Vec& p : c) r = std::max(r, (p - centre).squaredNorm());
    return std::sqrt(r);
  };
  std::vector<LinkSphere> kept;
  std::vector<std::vector<Vec>> keptCorners;
  for (std::size_t i = 0; i < k; ++i) {
    if (corners[i].empty()) continue;
    kept.push_back({balls[i].center, radiusAt(corners[i], balls[i].center)});
    keptCorners.push_back(std::move(corners[i]));
  }
  balls = std::move(kept);
  double current = over(balls);
  const Vec directions[6] = {Vec::UnitX(),  -Vec::UnitX(), Vec::UnitY(),
                             -Vec::UnitY(), Vec::UnitZ(),  -Vec::UnitZ()};
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < balls.size(); ++i) {
      double step = 0.3 * balls[i].radius;
      const double smallest = std::max(1e-4, 0.02 * balls[i].radius);
      while (step > smallest) {
        bool moved = false;
        for (const Vec& d : directions) {
          std::vector<LinkSphere> trial = balls;
          trial[i].center = balls[i].center + step * d;
          trial[i].radius = radiusAt(keptCorners[i], trial[i].center);
          const double value = over(trial);
          if (value < current - 1e-6) {
            current = value;
            balls = std::move(trial);
            moved = true;
            break;
          }
        }
        if (!moved) step /= 2;
      }
    }
  }
  return balls;
}

/** A uniform double in [0, 1) from the generator's bits (the same on every platform). */
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/** Uniform on the triangle abc. */
Vec onTriangle(const Vec& a, const Vec& b, const Vec& c, std::mt19937_64& rng) {
  double u = uniform(rng), v = uniform(rng);
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  return a + u * (b - a) + v * (c - a);
}

double surfaceArea(const LinkGeometry& g) {
  switch (g.type) {
    case LinkGeometry::Type::Box:
      return 2 * (g.dims.x() * g.dims.y() + g.dims.y() * g.dims.z() + g.dims.z() * g.dims.x());
    case LinkGeometry::Type::Cylinder:
      return 2 * M_PI * g.dims[0] * (g.dims[0] + g.dims[1]);
    case LinkGeometry::Type::Sphere:
      return 4 * M_PI * g.dims[0] * g.dims[0];
    case LinkGeometry::Type::Mesh: {
      double a = 0.0;
      for (const auto& t : g.triangles) {
        a +=
            0.5 *
            (g.vertices[t[1]] - g.vertices[t[0]]).cross(g.vertices[t[2]] - g.vertices[t[0]]).norm();
      }
      return a;
    }
  }
  return 0.0;
}

Vec sampleOn(const LinkGeometry& g, std::mt19937_64& rng, const std::vector<double>& cumulative) {
  switch (g.type) {
    case LinkGeometry::Type::Box: {
      const double areas[3] = {g.dims.y() * g.dims.z(), g.dims.x() * g.dims.z(),
                               g.dims.x() * g.dims.y()};
      const double pick = uniform(rng) * (areas[0] + areas[1] + areas[2]);
      const int axis = pick < areas[0] ? 0 : (pick < areas[0] + areas[1] ? 1 : 2);
      Vec p;
      for (int i = 0; i < 3; ++i) p[i] = (uniform(rng) - 0.5) * g.dims[i];
      p[axis] = (uniform(rng) < 0.5 ? -0.5 : 0.5) * g.dims[axis];
      return g.origin * p;
    }
    case LinkGeometry::Type::Cylinder: {
      const double r = g.dims[0], len = g.dims[1];
      const double side = 2 * M_PI * r * len, caps = 2 * M_PI * r * r;
      const double angle = 2 * M_PI * uniform(rng);
      if (uniform(rng) * (side + caps) < side) {
        return g.origin * Vec(r * std::cos(angle), r * std::sin(angle), (uniform(rng) - 0.5) * len);
      }
      const double rho = r * std::sqrt(uniform(rng));
      return g.origin * Vec(rho * std::cos(angle), rho * std::sin(angle),
                            (uniform(rng) < 0.5 ? -0.5 : 0.5) * len);
    }
    case LinkGeometry::Type::Sphere: {
      const double z = 2 * uniform(rng) - 1, angle = 2 * M_PI * uniform(rng);
      const double rho = std::sqrt(std::max(0.0, 1 - z * z));
      return g.origin * Vec(g.dims[0] * rho * std::cos(angle), g.dims[0] * rho * std::sin(angle),
                            g.dims[0] * z);
    }
    case LinkGeometry::Type::Mesh: {
      const double pick = uniform(rng) * cumulative.back();
      const std::size_t t = std::min<std::size_t>(
          std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
          g.triangles.size() - 1);
      const auto& tri = g.triangles[t];
      return g.origin * onTriangle(g.vertices[tri[0]], g.vertices[tri[1]], g.vertices[tri[2]], rng);
    }
  }
  return Vec::Zero();
}

/** Welded vertices (equal positions) of a mesh and whether every edge has exactly two
 *  triangles (a closed surface). */
bool isClosed(const LinkGeometry& g) {
  std::map<std::array<double, 3>, int> weld;
  std::vector<int> id(g.vertices.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    const auto& v = g.vertices[i];
    id[i] = weld.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(weld.size()))
                .first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : g.triangles) {
    for (int k = 0; k < 3; ++k) {
      int a = id[t[k]], b = id[t[(k + 1) % 3]];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      ++edges[{a, b}];
    }
  }
  for (const auto& [edge, count] : edges) {
    (void)edge;
    if (count != 2) return false;
  }
  return !edges.empty();
}

double meshVolume(const LinkGeometry& g) {
  double v = 0.0;
  for (const auto& t : g.triangles) {
    v += g.vertices[t[0]].dot(g.vertices[t[1]].cross(g.vertices[t[2]]));
  }
  return std::abs(v) / 6.0;
}

/** The volume of the convex hull of points (incremental hull; 0 when flat). */
double hullVolume(const std::vector<Vec>& points) {
  if (points.size() < 4) return 0.0;
  Eigen::AlignedBox3d box;
  for (const Vec& p : points) box.extend(p);
  const double eps = 1e-12 * std::max(1.0, box.diagonal().norm());
  // A first tetrahedron: extreme points.
  std::size_t i0 = 0, i1 = 0, i2 = 0, i3 = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].x() < points[i0].x()) i0 = i;
  }
  double best = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = (points[i] - points[i0]).norm();
    if (d > best) best = d, i1 = i;
  }
  best = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = (points[i] - points[i0]).cross(points[i1] - points[i0]).norm();
    if (d > best) best = d, i2 = i;
  }
  best = -1;
  const Vec normal = (points[i1] - points[i0]).cross(points[i2] - points[i0]);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = std::abs((points[i] - points[i0]).dot(normal));
    if (d > best) best = d, i3 = i;
  }
  if (best <= eps * normal.norm()) return 0.0;
  const Vec inside = (points[i0] + points[i1] + points[i2] + points[i3]) / 4;
  std::vector<std::array<std::size_t, 3>> faces;
  const auto addFace = [&](std::size_t a, std::size_t b, std::size_t c) {
    const Vec n = (points[b] - points[a]).cross(points[c] - points[a]);
    if (n.dot(inside - points[a]) > 0) std::swap(b, c);
    faces.push_back({a, b, c});
  };
  addFace(i0, i1, i2);
  addFace(i0, i1, i3);
  addFace(i0, i2, i3);
  addFace(i1, i2, i3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec& p = points[i];
    std::vector<bool> visible(faces.size(), false);
    bool any = false;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      const Vec n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
      if (n.dot(p - points[t[0]]) > eps * n.norm()) visible[f] = any = true;
    }
    if (!any) continue;
    std::map<std::pair<std::size_t, std::size_t>, bool> directed;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (!visible[f]) continue;
      for (int k = 0; k < 3; ++k) directed[{faces[f][k], faces[f][(k + 1) % 3]}] = true;
    }
    std::vector<std::array<std::size_t, 3>> kept;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (!visible[f]) kept.push_back(faces[f]);
    }
    for (const auto& [edge, unused] : directed) {
      (void)unused;
      if (!directed.count({edge.second, edge.first})) kept.push_back({edge.first, edge.second, i});
    }
    faces = std::move(kept);
  }
  double v = 0.0;
  for (const auto& t : faces) {
    v += (points[t[0]] - inside).dot((points[t[1]] - inside).cross(points[t[2]] - inside));
  }
  return std::abs(v) / 6.0;
}

/** The union's volume by Monte-Carlo in its bounding box. */
double unionVolume(const std::vector<LinkSphere>& spheres, std::uint64_t seed) {
  if (spheres.empty()) return 0.0;
  Eigen::AlignedBox3d box;
  for (const LinkSphere& s : spheres) {
    box.extend(s.center - Vec::Constant(s.radius));
    box.extend(s.center + Vec::Constant(s.radius));
  }
  std::mt19937_64 rng(seed ^ 0x5eedu);
  const int n = 200000;
  int hits = 0;
  const Vec size = box.sizes();
  for (int i = 0; i < n; ++i) {
    const Vec q = box.min() + Vec(uniform(rng), uniform(rng), uniform(rng)).cwiseProduct(size);
    for (const LinkSphere& s : spheres) {
      if ((q - s.center).squaredNorm() <= s.radius * s.radius) {
        ++hits;
        break;
      }
    }
  }
  return size.prod() * hits / n;
}

}  // namespace

std::vector<Eigen::Vector3d> sampleSurface(const std::vector<LinkGeometry>& linkGeometry,
                                           std::size_t count, std::uint64_t seed) {
  std::vector<Vec> out;
  std::vector<double> areas;
  std::vector<std::vector<double>> cumulative(linkGeometry.size());
  double total = 0.0;
  for (std::size_t i = 0; i < linkGeometry.size(); ++i) {
    const LinkGeometry& g = linkGeometry[i];
    areas.push_back(surfaceArea(g));
    total += areas.back();
    if (g.type == LinkGeometry::Type::Mesh) {
      double sum = 0.0;
      for (const auto& t : g.triangles) {
        sum +=
            0.5 *
            (g.vertices[t[1]] - g.vertices[t[0]]).cross(g.vertices[t[2]] - g.vertices[t[0]]).norm();
        cumulative[i].push_back(sum);
      }
      for (const Vec& v : g.vertices) out.push_back(g.origin * v);
    }
  }
  if (total <= 0.0) return out;
  std::mt19937_64 rng(seed);
  for (std::size_t i = 0; i < linkGeometry.size(); ++i) {
    const std::size_t n =
        static_cast<std::size_t>(std::ceil(static_cast<double>(count) * areas[i] / total));
    for (std::size_t j = 0; j < n; ++j)
      out.push_back(sampleOn(linkGeometry[i], rng, cumulative[i]));
  }
  return out;
}

SpherizedLink spherizeLink(const std::vector<LinkGeometry>& linkGeometry,
                           const SpherizeOptions& options) {
  SpherizedLink out;
  if (linkGeometry.empty()) return out;
  out.link = linkGeometry.front().link;
  std::vector<LinkGeometry> shapes;
  Eigen::AlignedBox3d box;
  for (const LinkGeometry& g : linkGeometry) {
    if (g.type == LinkGeometry::Type::Sphere) {
      out.spheres.push_back({g.origin.translation(), g.dims[0]});
      continue;
    }
    shapes.push_back(g);
    for (const Vec& v : linkFrameMesh(g).vertices) box.extend(v);
  }
  out.keptSpheres = out.spheres.size();
  if (shapes.empty()) return out;
  const double diagonal = box.diagonal().norm();
  const double maxEdge = std::max(diagonal / 16.0, 1e-9);
  std::vector<Piece> pieces;
  for (const LinkGeometry& g : shapes) {
    if (g.type == LinkGeometry::Type::Cylinder) {
      addCylinder(pieces, g, maxEdge);
      continue;
    }
    const TriangleMesh m = linkFrameMesh(g);
    for (const auto& t : m.triangles) {
      addTriangle(pieces, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]], maxEdge);
    }
  }
  out.triangles = pieces.size();
  // The measurement: a dense sample of the surface, and the union's boundary.
  const std::vector<Vec> surface = sampleSurface(shapes, 8000, options.seed);
  const PointTree tree(surface);
  const auto overApproximation = [&](const std::vector<LinkSphere>& spheres) {
    double worst = 0.0;
    for (const Vec& q : unionBoundary(spheres, 600)) worst = std::max(worst, tree.distance(q));
    return worst;
  };
  const int most = static_cast<int>(std::max<std::size_t>(options.maxSpheresPerLink, 1));
  const double tolerance = std::min(options.tolerance, options.relativeTolerance * diagonal);
  std::vector<LinkSphere> best;
  double bestOver = INFINITY;
  int bestK = 0;
  for (int k = 1; k <= most; ++k) {
    for (const auto& candidate : coverings(pieces, k)) {
      const double over = overApproximation(candidate);
      // A covering with more spheres must be tighter by a millimetre to be taken.
      if (over < bestOver - (bestK < k ? 1e-3 : 0.0)) {
        bestOver = over;
        best = candidate;
        bestK = k;
      }
    }
    // Done when tight enough.
    if (bestOver <= tolerance) break;
  }
  // The chosen covering's centres are moved where its spheres stick out least.
  best = refineCentres(pieces, best, [&](const std::vector<LinkSphere>& spheres) {
    double worst = 0.0;
    for (const Vec& q : unionBoundary(spheres, 150)) worst = std::max(worst, tree.distance(q));
    return worst;
  });
  out.overApproximation = overApproximation(best);
  out.spheres.insert(out.spheres.end(), best.begin(), best.end());
  if (options.measureVolume) {
    bool closed = true;
    double volume = 0.0;
    std::vector<Vec> corners;
    for (const LinkGeometry& g : shapes) {
      const TriangleMesh m = linkFrameMesh(g, 64);
      corners.insert(corners.end(), m.vertices.begin(), m.vertices.end());
      if (g.type == LinkGeometry::Type::Box) {
        volume += g.dims.prod();
      } else if (g.type == LinkGeometry::Type::Cylinder) {
        volume += M_PI * g.dims[0] * g.dims[0] * g.dims[1];
      } else if (isClosed(g)) {
        volume += meshVolume(g);
      } else {
        closed = false;
      }
    }
    out.volumeBasis = closed ? "mesh" : "hull";
    if (!closed) volume = hullVolume(corners);
    out.volumeRatio = volume > 0 ? unionVolume(best, options.seed) / volume : INFINITY;
  }
  return out;
}

std::vector<SpherizedLink> spherize(const std::vector<LinkGeometry>& geometry,
                                    const SpherizeOptions& options) {
  std::vector<SpherizedLink> out;
  std::vector<std::string> order;
  std::map<std::string, std::vector<LinkGeometry>> byLink;
  for (const LinkGeometry& g : geometry) {
    if (!byLink.count(g.link)) order.push_back(g.link);
    byLink[g.link].push_back(g);
  }
  for (const std::string& link : order) out.push_back(spherizeLink(byLink[link], options));
  return out;
}

}  // namespace jitstar
