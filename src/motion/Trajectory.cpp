// Time-optimal timing along a joint-space path.
//
// The path: waypoints that lie within half the deviation of the chord that skips them
// dropped (Douglas-Peucker), then straight segments between the waypoints left, each
// interior corner replaced by a circular arc tangent to both segments (Kunz and
// Stilman, "Time-Optimal Trajectory
// Generation for Path Following with Bounded Acceleration and Velocity", RSS 2012): the
// arc's distance from the corner is at most the other half, and it takes at most half of
// each segment, so blends never overlap. A reversal (or a deviation of 0) leaves the corner
// unblended: the trajectory stops there.
//
// The timing: with s the arc length along the path, q' = dq/ds, q'' = d2q/ds2, and
// x = sdot^2, u = sddot, the limits are |q'_i| sqrt(x) <= v_i and |q'_i u + q''_i x| <= a_i.
// On a grid s_0 < ... < s_N (every segment's ends among them) with u constant on each
// step, x is linear in s. The timing is found by reachability analysis (Pham and Pham,
// "A New Approach to Time-Optimal Path Parameterization based on Reachability Analysis",
// 2018): backwards, the largest x_k from which the end (at rest) can still be reached
// while each step's (x_k, u_k) meets the acceleration limits at both of its ends and the
// velocity limits at the grid points; the controllable set of a step is an interval
// [0, hi_k] found in closed form from the step's linear constraints in (x, u). Forwards,
// each step takes the largest u that stays in the next controllable set. On straight
// segments this meets the limits everywhere; on a blend, between grid points, it may
// exceed them by a small amount, which a final uniform time stretch removes at the
// samples.
//
// Stop (exactly along the path, at rest at each waypoint): per segment the closed-form
// trapezoidal or triangular profile of s under the segment's own bounds on sdot and sddot.
#include "jitstar/Trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace jitstar {

namespace {

/** Consecutive waypoints closer than this (rad) are one. */
constexpr double kSameWaypoint = 1e-9;
/** Corner angles (rad) below which a corner is taken as straight, and above pi less which
 *  it is a reversal (stopped at, not blended). */
constexpr double kStraightAngle = 1e-6;
/** Smallest number of grid steps of a straight segment and of a blend. */
constexpr int kMinLineSteps = 4;
constexpr int kMinArcSteps = 16;
/** Largest number of grid steps and of samples of one trajectory. */
constexpr double kMaxGridSteps = 2e6;
constexpr double kMaxSamples = 1e7;

struct PathSegment {
  bool arc{false};
  double length{0.0};
  Eigen::VectorXd origin;  ///< line: start; arc: centre
  Eigen::VectorXd a;       ///< line: unit direction; arc: unit vector centre -> start
  Eigen::VectorXd b;       ///< arc: unit direction at the start
  double radius{0.0};

  Eigen::VectorXd position(double s) const {
    if (!arc) return origin + s * a;
    const double phi = s / radius;
    return origin + radius * (std::cos(phi) * a + std::sin(phi) * b);
  }
  Eigen::VectorXd first(double s) const {
    if (!arc) return a;
    const double phi = s / radius;
    return -std::sin(phi) * a + std::cos(phi) * b;
  }
  Eigen::VectorXd second(double s) const {
    if (!arc) return Eigen::VectorXd::Zero(a.size());
    const double phi = s / radius;
    return -(std::cos(phi) * a + std::sin(phi) * b) / radius;
  }
};

/** A stretch of constant sddot u on one segment, from s0 at speed v0 for dt seconds. */
struct Piece {
  std::size_t segment{0};
  double s0{0.0};
  double v0{0.0};
  double u{0.0};
  double t0{0.0};
  double dt{0.0};
};

struct Path {
  std::vector<PathSegment> segments;
  /** stopAfter[j]: the corner after segment j is not blended (the path is at rest there). */
  std::vector<bool> stopAfter;
};

PathSegment line(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  PathSegment l;
  l.origin = from;
  l.length = (to - from).norm();
  l.a = (to - from) / l.length;
  return l;
}

std::vector<Eigen::VectorXd> distinctWaypoints(const Eigen::MatrixXd& path) {
  std::vector<Eigen::VectorXd> w;
  for (Eigen::Index r = 0; r < path.rows(); ++r) {
    const Eigen::VectorXd q = path.row(r).transpose();
    if (w.empty() || (q - w.back()).norm() > kSameWaypoint) w.push_back(q);
  }
  // The last waypoint exactly (a last one within kSameWaypoint replaces its neighbour).
  w.back() = path.row(path.rows() - 1).transpose();
  return w;
}

/** Distance of q from the segment a-b. */
double segmentDistance(const Eigen::VectorXd& q, const Eigen::VectorXd& a,
                       const Eigen::VectorXd& b) {
  const Eigen::VectorXd d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((q - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (q - a - t * d).norm();
}

/** The waypoints of w that Douglas-Peucker keeps at tolerance eps: every dropped waypoint
 *  is within eps of the chord that replaces it, so the chord's capsule (convex) holds the
 *  path between its ends; the path's projection onto the chord covers it, so every point
 *  of the chord is within eps of the path as well. */
std::vector<Eigen::VectorXd> simplified(const std::vector<Eigen::VectorXd>& w, double eps) {
  std::vector<bool> keep(w.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> open{{0, w.size() - 1}};
  while (!open.empty()) {
    const auto [i, j] = open.back();
    open.pop_back();
    double worst = -1.0;
    std::size_t at = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = segmentDistance(w[k], w[i], w[j]);
      if (d > worst) {
        worst = d;
        at = k;
      }
    }
    if (at == i || worst <= eps) continue;
    keep[at] = true;
    open.emplace_back(i, at);
    open.emplace_back(at, j);
  }
  std::vector<Eigen::VectorXd> out;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (keep[k]) out.push_back(w[k]);
  }
  return out;
}

/** The blended path through w (at least two waypoints); deviation 0: no blends. */
Path blendedPath(const std::vector<Eigen::VectorXd>& w, double deviation) {
  const std::size_t n = w.size();
  std::vector<Eigen::VectorXd> dir(n - 1);
  std::vector<double> len(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    len[j] = (w[j + 1] - w[j]).norm();
    dir[j] = (w[j + 1] - w[j]) / len[j];
  }
  // Per corner i (1 .. n-2): its blend's length along each segment, its angle, whether the
  // path stops there.
  std::vector<double> cut(n, 0.0), angle(n, 0.0);
  std::vector<bool> stop(n, false);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double c = std::clamp(dir[i - 1].dot(dir[i]), -1.0, 1.0);
    const double alpha = std::acos(c);
    angle[i] = alpha;
    if (alpha < kStraightAngle) continue;
    if (deviation <= 0.0 || alpha > M_PI - kStraightAngle) {
      stop[i] = true;
      continue;
    }
    // Distance corner -> arc = r (1 / cos(alpha/2) - 1) with r = cut / tan(alpha/2).
    const double half = 0.5 * alpha;
    const double byDeviation =
        deviation * std::sin(half) / (2.0 * std::pow(std::sin(0.5 * half), 2));
    cut[i] = std::min({0.5 * len[i - 1], 0.5 * len[i], byDeviation});
  }
  Path p;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const Eigen::VectorXd from = w[j] + cut[j] * dir[j];
    const Eigen::VectorXd to = w[j + 1] - cut[j + 1] * dir[j];
    if (len[j] - cut[j] - cut[j + 1] > 1e-12) {
      p.segments.push_back(line(from, to));
      p.stopAfter.push_back(false);
    }
    const std::size_t i = j + 1;
    if (i + 1 >= n) break;
    if (stop[i]) {
      p.stopAfter.back() = true;
      continue;
    }
    if (cut[i] <= 0.0) continue;
    const double alpha = angle[i];
    PathSegment arc;
    arc.arc = true;
    arc.radius = cut[i] / std::tan(0.5 * alpha);
    arc.length = arc.radius * alpha;
    const Eigen::VectorXd normal = (dir[i] - std::cos(alpha) * dir[i - 1]).normalized();
    const Eigen::VectorXd start = w[i] - cut[i] * dir[i - 1];
    arc.origin = start + arc.radius * normal;
    arc.a = -normal;
    arc.b = dir[i - 1];
    p.segments.push_back(arc);
    p.stopAfter.push_back(false);
  }
  return p;
}

/** One grid step: [a, b] of one segment. */
struct Step {
  std::size_t segment;
  double a, b;
};

/** The linear constraints of one step on (x, u): lower bounds u >= alpha x + beta, upper
 *  bounds u <= gamma x + delta, and an upper bound on x. */
struct StepConstraints {
  std::vector<double> lowA, lowB, upA, upB;
  double xMax{std::numeric_limits<double>::infinity()};

  void clear(double xLimit) {
    lowA.clear();
    lowB.clear();
    upA.clear();
    upB.clear();
    xMax = xLimit;
  }
  /** cu u + cx x <= d. */
  void add(double cu, double cx, double d) {
    if (std::abs(cu) <= 1e-12) {
      if (cx > 0.0) xMax = std::min(xMax, d / cx);
      return;
    }
    if (cu > 0.0) {
      upA.push_back(-cx / cu);
      upB.push_back(d / cu);
    } else {
      lowA.push_back(-cx / cu);
      lowB.push_back(d / cu);
    }
  }
  /** The largest x >= 0 with some u meeting every bound (x = 0, u = 0 always does). */
  double largestX() const {
    double hi = xMax;
    for (std::size_t l = 0; l < lowA.size(); ++l) {
      for (std::size_t k = 0; k < upA.size(); ++k) {
        const double slope = lowA[l] - upA[k];
        if (slope > 0.0) hi = std::min(hi, (upB[k] - lowB[l]) / slope);
      }
    }
    return std::max(0.0, hi);
  }
  double largestU(double x) const {
    double u = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < upA.size(); ++k) u = std::min(u, upA[k] * x + upB[k]);
    return u;
  }
};

class Timing {
 public:
  Timing(const Path& path, const TrajectoryLimits& limits, double pathStep)
      : path_(path), v_(limits.maxVelocity), a_(limits.maxAcceleration) {
    double total = 0.0;
    for (const PathSegment& s : path_.segments) total += s.length;
    const double step = std::max(pathStep, total / kMaxGridSteps);
    for (std::size_t j = 0; j < path_.segments.size(); ++j) {
      const PathSegment& seg = path_.segments[j];
      const int n = std::max(seg.arc ? kMinArcSteps : kMinLineSteps,
                             static_cast<int>(std::ceil(seg.length / step)));
      for (int k = 0; k < n; ++k) {
        steps_.push_back(
            {j, seg.length * k / n, k + 1 == n ? seg.length : seg.length * (k + 1) / n});
      }
    }
  }

  std::vector<Piece> pieces() {
    const std::size_t n = steps_.size();
    // The velocity limits at the grid points (x), 0 at both ends and at unblended corners.
    std::vector<double> xv(n + 1, std::numeric_limits<double>::infinity());
    xv[0] = xv[n] = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const PathSegment& seg = path_.segments[steps_[k].segment];
      xv[k] = std::min(xv[k], velocityBound(seg.first(steps_[k].a)));
      xv[k + 1] = std::min(xv[k + 1], velocityBound(seg.first(steps_[k].b)));
      const bool lastOfSegment = k + 1 == n || steps_[k + 1].segment != steps_[k].segment;
      if (lastOfSegment && path_.stopAfter[steps_[k].segment]) xv[k + 1] = 0.0;
    }
    // Backwards: the controllable sets [0, hi_k].
    std::vector<double> hi(n + 1, 0.0);
    StepConstraints c;
    for (std::size_t k = n; k-- > 0;) {
      constraints(k, xv[k], hi[k + 1], c);
      hi[k] = c.largestX();
    }
    // Forwards: the largest acceleration that stays controllable.
    std::vector<double> x(n + 1, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const double delta = steps_[k].b - steps_[k].a;
      constraints(k, xv[k], hi[k + 1], c);
      const double u = c.largestU(x[k]);
      x[k + 1] = std::clamp(x[k] + 2.0 * delta * u, 0.0, hi[k + 1]);
    }
    x[n] = 0.0;
    std::vector<Piece> out;
    double t = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double delta = steps_[k].b - steps_[k].a;
      const double v0 = std::sqrt(x[k]), v1 = std::sqrt(x[k + 1]);
      if (!(v0 + v1 > 0.0)) {
        throw std::logic_error("trajectory timing: the path is at rest over a whole step");
      }
      Piece p;
      p.segment = steps_[k].segment;
      p.s0 = steps_[k].a;
      p.v0 = v0;
      p.u = (x[k + 1] - x[k]) / (2.0 * delta);
      p.t0 = t;
      p.dt = 2.0 * delta / (v0 + v1);
      t += p.dt;
      out.push_back(p);
    }
    return out;
  }

 private:
  double velocityBound(const Eigen::VectorXd& d) const {
    double x = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      if (std::abs(d[i]) > 1e-12) x = std::min(x, v_[i] * v_[i] / (d[i] * d[i]));
    }
    return x;
  }

  void constraints(std::size_t k, double xLimit, double hiNext, StepConstraints& c) const {
    const Step& st = steps_[k];
    const PathSegment& seg = path_.segments[st.segment];
    const double delta = st.b - st.a;
    c.clear(xLimit);
    const Eigen::VectorXd p0 = seg.first(st.a), c0 = seg.second(st.a);
    const Eigen::VectorXd p1 = seg.first(st.b), c1 = seg.second(st.b);
    for (Eigen::Index i = 0; i < p0.size(); ++i) {
      // At the step's start (x, u) and at its end (x + 2 delta u, u).
      c.add(p0[i], c0[i], a_[i]);
      c.add(-p0[i], -c0[i], a_[i]);
      const double cu = p1[i] + 2.0 * delta * c1[i];
      c.add(cu, c1[i], a_[i]);
      c.add(-cu, -c1[i], a_[i]);
    }
    c.add(2.0 * delta, 1.0, hiNext);  // the next point controllable
    c.add(-2.0 * delta, -1.0, 0.0);   // and not moving backwards
  }

  const Path& path_;
  Eigen::VectorXd v_, a_;
  std::vector<Step> steps_;
};

/** Stop: each segment's rest-to-rest profile of s under its own bounds. */
std::vector<Piece> stopPieces(const Path& path, const TrajectoryLimits& limits) {
  std::vector<Piece> out;
  double t = 0.0;
  const auto add = [&](std::size_t seg, double s0, double v0, double u, double dt) {
    if (!(dt > 0.0)) return;
    out.push_back({seg, s0, v0, u, t, dt});
    t += dt;
  };
  for (std::size_t j = 0; j < path.segments.size(); ++j) {
    const PathSegment& seg = path.segments[j];
    double vmax = std::numeric_limits<double>::infinity(), amax = vmax;
    for (Eigen::Index i = 0; i < seg.a.size(); ++i) {
      const double d = std::abs(seg.a[i]);
      if (d <= 1e-12) continue;
      vmax = std::min(vmax, limits.maxVelocity[i] / d);
      amax = std::min(amax, limits.maxAcceleration[i] / d);
    }
    const double L = seg.length;
    if (vmax * vmax / amax >= L) {
      const double peak = std::sqrt(amax * L);
      const double ta = peak / amax;
      add(j, 0.0, 0.0, amax, ta);
      add(j, 0.5 * L, peak, -amax, ta);
    } else {
      const double ta = vmax / amax;
      const double da = 0.5 * vmax * ta;
      add(j, 0.0, 0.0, amax, ta);
      add(j, da, vmax, 0.0, (L - 2.0 * da) / vmax);
      add(j, L - da, vmax, -amax, ta);
    }
  }
  return out;
}

void checkInput(const Eigen::MatrixXd& path, const TrajectoryLimits& limits,
                const TrajectoryOptions& options) {
  const Eigen::Index dof = static_cast<Eigen::Index>(limits.jointNames.size());
  if (limits.maxVelocity.size() != dof || limits.maxAcceleration.size() != dof) {
    throw TrajectoryError("trajectory limits: " + std::to_string(dof) + " joint names but " +
                          std::to_string(limits.maxVelocity.size()) + " velocity and " +
                          std::to_string(limits.maxAcceleration.size()) + " acceleration limits");
  }
  for (Eigen::Index i = 0; i < dof; ++i) {
    const std::string& name = limits.jointNames[static_cast<std::size_t>(i)];
    for (const auto& [what, v] : {std::pair<const char*, double>{"velocity", limits.maxVelocity[i]},
                                  {"acceleration", limits.maxAcceleration[i]}}) {
      if (!(std::isfinite(v) && v > 0.0)) {
        throw TrajectoryError("joint '" + name + "': the " + what + " limit " + std::to_string(v) +
                              " is not a positive finite number");
      }
    }
  }
  if (path.rows() == 0) throw TrajectoryError("the path has no waypoints");
  if (path.cols() != dof) {
    throw TrajectoryError("the path has " + std::to_string(path.cols()) +
                          " columns; the robot has " + std::to_string(dof) + " joints");
  }
  for (Eigen::Index r = 0; r < path.rows(); ++r) {
    for (Eigen::Index c = 0; c < path.cols(); ++c) {
      if (!std::isfinite(path(r, c))) {
        throw TrajectoryError("path waypoint " + std::to_string(r) + ", joint '" +
                              limits.jointNames[static_cast<std::size_t>(c)] + "' is not finite");
      }
    }
  }
  if (!(std::isfinite(options.maxDeviation) && options.maxDeviation >= 0.0)) {
    throw TrajectoryError("the maximum deviation must be a finite number >= 0 (got " +
                          std::to_string(options.maxDeviation) + ")");
  }
  if (!(std::isfinite(options.samplePeriod) && options.samplePeriod >= 1e-6 &&
        options.samplePeriod <= 10.0)) {
    throw TrajectoryError("the sample period must be from 1e-6 to 10 s (got " +
                          std::to_string(options.samplePeriod) + ")");
  }
  if (!(std::isfinite(options.pathStep) && options.pathStep > 0.0)) {
    throw TrajectoryError("the path step must be a positive number (got " +
                          std::to_string(options.pathStep) + ")");
  }
}

struct Sampler {
  const Path& path;
  const std::vector<Piece>& pieces;

  double duration() const { return pieces.empty() ? 0.0 : pieces.back().t0 + pieces.back().dt; }

  void at(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v,
          Eigen::Ref<Eigen::VectorXd> a) const {
    // The last piece starting at or before t.
    auto it = std::upper_bound(pieces.begin(), pieces.end(), t,
                               [](double time, const Piece& p) { return time < p.t0; });
    const Piece& p = it == pieces.begin() ? pieces.front() : *(it - 1);
    const double tau = std::clamp(t - p.t0, 0.0, p.dt);
    const PathSegment& seg = path.segments[p.segment];
    const double s = std::clamp(p.s0 + p.v0 * tau + 0.5 * p.u * tau * tau, 0.0, seg.length);
    const double sdot = std::max(0.0, p.v0 + p.u * tau);
    const Eigen::VectorXd d1 = seg.first(s);
    q = seg.position(s);
    v = d1 * sdot;
    a = d1 * p.u + seg.second(s) * (sdot * sdot);
  }
};

void stretch(std::vector<Piece>& pieces, double lambda) {
  for (Piece& p : pieces) {
    p.v0 /= lambda;
    p.u /= lambda * lambda;
    p.t0 *= lambda;
    p.dt *= lambda;
  }
}

}  // namespace

Trajectory timeParameterize(const Eigen::MatrixXd& path, const TrajectoryLimits& limits,
                            const TrajectoryOptions& options) {
  checkInput(path, limits, options);
  const Eigen::Index dof = path.cols();
  Trajectory out;
  out.jointNames = limits.jointNames;
  const std::vector<Eigen::VectorXd> w = distinctWaypoints(path);
  if (w.size() == 1) {
    out.time = {0.0};
    out.positions = path.row(path.rows() - 1);
    out.velocities = Eigen::MatrixXd::Zero(1, dof);
    out.accelerations = Eigen::MatrixXd::Zero(1, dof);
    return out;
  }
  const bool blend = options.blending == TrajectoryBlending::Blend;
  // Blend: half the deviation for dropping waypoints whose corners are needless, half for
  // the blends of the corners kept.
  const Path p =
      blend && options.maxDeviation > 0.0
          ? blendedPath(simplified(w, 0.5 * options.maxDeviation), 0.5 * options.maxDeviation)
          : blendedPath(w, blend ? options.maxDeviation : 0.0);
  std::vector<Piece> pieces =
      blend ? Timing(p, limits, options.pathStep).pieces() : stopPieces(p, limits);
  const Sampler sampler{p, pieces};
  Eigen::VectorXd q(dof), v(dof), a(dof);
  for (int round = 0;; ++round) {
    const double T = sampler.duration();
    if (T / options.samplePeriod > kMaxSamples) {
      throw TrajectoryError("a trajectory of " + std::to_string(T) + " s at a sample period of " +
                            std::to_string(options.samplePeriod) + " s has too many samples");
    }
    std::size_t n = 0;  // regular samples, k * period < T
    while (static_cast<double>(n) * options.samplePeriod < T * (1.0 - 1e-12)) ++n;
    out.time.assign(n + 1, 0.0);
    out.positions.resize(static_cast<Eigen::Index>(n + 1), dof);
    out.velocities.resizeLike(out.positions);
    out.accelerations.resizeLike(out.positions);
    double ratio = 0.0;  // of the limits, velocity or sqrt(acceleration)
    for (std::size_t k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * options.samplePeriod;
      sampler.at(t, q, v, a);
      if (k == 0) v.setZero();
      const auto r = static_cast<Eigen::Index>(k);
      out.time[k] = t;
      out.positions.row(r) = q.transpose();
      out.velocities.row(r) = v.transpose();
      out.accelerations.row(r) = a.transpose();
      for (Eigen::Index i = 0; i < dof; ++i) {
        ratio = std::max({ratio, std::abs(v[i]) / limits.maxVelocity[i],
                          std::sqrt(std::abs(a[i]) / limits.maxAcceleration[i])});
      }
    }
    const auto last = static_cast<Eigen::Index>(n);
    out.time[n] = T;
    out.positions.row(last) = path.row(path.rows() - 1);
    out.velocities.row(last).setZero();
    out.accelerations.row(last).setZero();
    if (ratio <= 1.0 + 1e-12) break;
    if (round == 20) {
      throw std::logic_error("trajectory timing: the samples still exceed the limits by a factor " +
                             std::to_string(ratio));
    }
    const double lambda = ratio * (1.0 + 1e-9);
    stretch(pieces, lambda);
    out.timeStretch *= lambda;
  }
  return out;
}

namespace {

/** Rest-to-rest time over distance d with |v| <= vmax, |a| <= amax. */
double restToRest(double d, double vmax, double amax) {
  if (d <= 0.0) return 0.0;
  if (d <= vmax * vmax / amax) return 2.0 * std::sqrt(d / amax);
  return d / vmax + vmax / amax;
}

}  // namespace

double trajectoryLowerBound(const Eigen::MatrixXd& path, const TrajectoryLimits& limits,
                            double deviation) {
  checkInput(path, limits, {});
  double bound = 0.0;
  for (Eigen::Index j = 0; j < path.cols(); ++j) {
    double total = 0.0, run = 0.0;
    int direction = 0;
    bool fromTurn = false;  // the run started at a turn (not at the path's start)
    const auto close = [&](bool toTurn) {
      const double shrink = deviation * ((fromTurn ? 1 : 0) + (toTurn ? 1 : 0));
      total += restToRest(run - shrink, limits.maxVelocity[j], limits.maxAcceleration[j]);
    };
    for (Eigen::Index r = 1; r < path.rows(); ++r) {
      const double d = path(r, j) - path(r - 1, j);
      if (d == 0.0) continue;
      const int dir = d > 0.0 ? 1 : -1;
      if (direction != 0 && dir != direction) {
        close(true);
        run = 0.0;
        fromTurn = true;
      }
      direction = dir;
      run += std::abs(d);
    }
    close(false);
    bound = std::max(bound, total);
  }
  return bound;
}

double pathDeviation(const Eigen::MatrixXd& path, const Eigen::MatrixXd& positions) {
  double worst = 0.0;
  for (Eigen::Index r = 0; r < positions.rows(); ++r) {
    const Eigen::VectorXd q = positions.row(r).transpose();
    double best = (q - path.row(0).transpose()).norm();
    for (Eigen::Index k = 0; k + 1 < path.rows(); ++k) {
      const Eigen::VectorXd a = path.row(k).transpose();
      const Eigen::VectorXd d = path.row(k + 1).transpose() - a;
      const double dd = d.squaredNorm();
      const double t = dd > 0.0 ? std::clamp((q - a).dot(d) / dd, 0.0, 1.0) : 0.0;
      best = std::min(best, (q - a - t * d).norm());
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace jitstar
