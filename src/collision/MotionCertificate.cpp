#include "collision/MotionCertificate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jitstar::collision {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

inline double square(double x) { return x * x; }

/** Lower bound on the clearance of a sphere (centre x, y, z, radius r) from the candidate
 *  primitives [c, end), capped at `cap`: min(distance - r, cap), or -infinity when the
 *  sphere touches one (distance <= r, the collision checker's contact). Each primitive's
 *  padded bounding box is a lower bound on its distance and culls it first. */
double clearance(const Primitives& prims, const Candidate* c, const Candidate* end, double x,
                 double y, double z, double r, double cap) {
  double best = cap + r;  // distances beyond this are not needed
  for (; c != end; ++c) {
    // The distance to the primitive's bounding box first.
    if (boxDistanceSq(x - c->px, y - c->py, z - c->pz, c->ex, c->ey, c->ez) >= best * best) {
      continue;
    }
    const PrimitiveSet& set = prims.set(c->type);
    double d = 0.0;
    switch (c->type) {
      case kBox:
        d = std::sqrt(primitiveDistanceSq<kBox>(set, c->k, x, y, z));
        break;
      case kCylinder:
        d = std::sqrt(primitiveDistanceSq<kCylinder>(set, c->k, x, y, z));
        break;
      default:
        d = std::sqrt(primitiveDistanceSq<kSphere>(set, c->k, x, y, z)) - set.a[c->k];
        break;
    }
    if (d < best) {
      best = d;
      if (best <= r) return kMinusInfinity;
    }
  }
  return best - r;
}

}  // namespace

struct MotionCertifier::Config {
  std::vector<Frame> frames;
  std::vector<double> trig;
  std::vector<Eigen::Vector3d> bound;  ///< slots' bounding-sphere centres
  std::vector<double> slotEta;         ///< NaN until computed
  std::vector<unsigned char> placed;   ///< slot spheres placed in x, y, z
  std::vector<double> x, y, z;
  std::vector<double> sphereEta;  ///< NaN until computed
};

struct MotionCertifier::Item {
  enum Kind : std::uint32_t { SlotScene, SphereScene, PairSelf, SpherePairSelf };
  Kind kind{SlotScene};
  std::uint32_t index{0};    ///< slot (scene kinds) or self pair
  std::uint32_t i{0}, j{0};  ///< spheres
  double travel{0.0};        ///< lambda over the whole motion
};

struct MotionCertifier::Interval {
  std::uint32_t c0, c1;
  double t0, t1;
  std::uint32_t begin, end;  ///< its items
};

/** Per-thread scratch of certify(): configurations, items and intervals of one motion,
 *  and its travel sums. */
struct MotionCertifier::Work {
  std::vector<Config> configs;
  std::size_t used{0};
  std::vector<Item> items;
  std::vector<Interval> intervals;
  std::vector<double> absDq;
  std::vector<double> slotSuffix, sphereSuffix;
  std::vector<std::uint32_t> leftA, leftB;  ///< a self pair's spheres not yet proven
  std::vector<unsigned char> spheresDone;   ///< per slot: its spheres' travel sums made
};

MotionCertifier::MotionCertifier(const RobotModel& robot, const SphereRobot& spheres,
                                 const Primitives& prims, const std::vector<Candidate>& candidates,
                                 const std::vector<std::uint32_t>& candidateBegin, bool fixedHit)
    : spheres_(spheres),
      prims_(prims),
      candidates_(candidates),
      candidateBegin_(candidateBegin),
      fixedHit_(fixedHit),
      dof_(robot.dof()) {
  lower_.assign(robot.lowerLimits().data(), robot.lowerLimits().data() + dof_);
  upper_.assign(robot.upperLimits().data(), robot.upperLimits().data() + dof_);
  const std::size_t slots = spheres.slotLink.size();
  const std::size_t count = spheres.r.size();
  sphereSlot_.assign(count, 0);

  // Levers of a point p fixed in frame f about every joint above it, root first. Frame g
  // is made by steps[g - 1] from its parent h: p_h = t0 + R0 M(q) p_g. About g's own axis
  // (its z, or along it for a prismatic joint) the distance is exact for g = f; above, the
  // triangle inequality bounds |p_h| by |t0| + |p_g| (+ prismatic travel) and its distance
  // from h's z axis by the lateral part of t0 plus the same.
  const auto levers = [&](std::int32_t f, const Eigen::Vector3d& p) {
    std::vector<double> out;
    double norm = p.norm();
    double lateral = std::hypot(p.x(), p.y());
    for (std::int32_t g = f; g > 0;) {
      const KinematicStep& s = spheres.steps[static_cast<std::size_t>(g - 1)];
      const auto coord = static_cast<std::size_t>(s.coordinate);
      double travel = 0.0;
      if (s.prismatic) {
        out.push_back(1.0);
        travel = std::max(std::abs(lower_[coord]), std::abs(upper_[coord]));
      } else {
        out.push_back(lateral);
      }
      lateral = std::hypot(s.t0.x(), s.t0.y()) + norm + travel;
      norm = s.t0.norm() + norm + travel;
      g = s.parent;
    }
    std::reverse(out.begin(), out.end());
    return out;
  };
  // The steps of a frame's chain, root first.
  const auto chain = [&](std::int32_t f) {
    std::vector<std::uint32_t> out;
    for (std::int32_t g = f; g > 0; g = spheres.steps[static_cast<std::size_t>(g - 1)].parent) {
      out.push_back(static_cast<std::uint32_t>(g - 1));
    }
    std::reverse(out.begin(), out.end());
    return out;
  };
  const auto coordinate = [&](std::uint32_t step) {
    return static_cast<std::uint32_t>(spheres.steps[step].coordinate);
  };
  std::vector<std::vector<std::uint32_t>> steps(slots);
  slotChain_.push_back(0);
  sphereChain_.assign(count + 1, 0);
  for (std::size_t k = 0; k < slots; ++k) {
    const std::int32_t f = spheres.slotFrame[k];
    steps[k] = chain(f);
    for (const std::uint32_t step : steps[k]) chainCoord_.push_back(coordinate(step));
    const auto lk = levers(f, spheres.slotCenter[k]);
    slotLevers_.insert(slotLevers_.end(), lk.begin(), lk.end());
    slotChain_.push_back(static_cast<std::uint32_t>(chainCoord_.size()));
    for (std::uint32_t i = spheres.slotBegin[k]; i < spheres.slotEnd[k]; ++i) {
      const auto li = levers(f, Eigen::Vector3d(spheres.cx[i], spheres.cy[i], spheres.cz[i]));
      sphereChain_[i] = static_cast<std::uint32_t>(sphereLevers_.size());
      sphereLevers_.insert(sphereLevers_.end(), li.begin(), li.end());
      sphereSlot_[i] = static_cast<std::uint32_t>(k);
    }
    if (f != 0) movingSlots_.push_back(static_cast<std::uint32_t>(k));
  }
  sphereChain_[count] = static_cast<std::uint32_t>(sphereLevers_.size());
  // Self pairs: the joints both chains share come first in both (a tree); they move both
  // spheres rigidly and count for neither.
  for (const auto& [a, b] : spheres.selfPairs) {
    const auto& ca = steps[a];
    const auto& cb = steps[b];
    std::uint32_t shared = 0;
    while (shared < ca.size() && shared < cb.size() && ca[shared] == cb[shared]) ++shared;
    // Every step after the shared ones counts (suffix sums), even one whose coordinate
    // also drives a shared step.
    pairShared_.push_back(shared);
  }
}

double MotionCertifier::sphereLever(std::size_t sphere, std::size_t coordinate) const {
  const std::uint32_t slot = sphereSlot_[sphere];
  const std::uint32_t begin = slotChain_[slot], depth = slotChain_[slot + 1] - begin;
  double sum = 0.0;
  for (std::uint32_t m = 0; m < depth; ++m) {
    if (chainCoord_[begin + m] == coordinate) sum += sphereLevers_[sphereChain_[sphere] + m];
  }
  return sum;
}

void MotionCertifier::startMotion(const double* absDq, Work& w) const {
  // Suffix sums of |dq| * lever along each slot's chain: entry m is the travel from the
  // joints at chain positions m and after.
  const std::size_t slots = spheres_.slotLink.size();
  w.slotSuffix.resize(slotChain_.back() + slots);
  for (std::size_t k = 0; k < slots; ++k) {
    const std::uint32_t begin = slotChain_[k], depth = slotChain_[k + 1] - begin;
    double* out = &w.slotSuffix[begin + k];
    out[depth] = 0.0;
    for (std::uint32_t m = depth; m-- > 0;) {
      out[m] = out[m + 1] + absDq[chainCoord_[begin + m]] * slotLevers_[begin + m];
    }
  }
  w.sphereSuffix.resize(sphereLevers_.size() + spheres_.r.size());
  w.spheresDone.assign(slots, 0);
}

void MotionCertifier::sphereTravels(std::size_t slot, Work& w) const {
  if (w.spheresDone[slot]) return;
  w.spheresDone[slot] = 1;
  const double* absDq = w.absDq.data();
  const std::uint32_t begin = slotChain_[slot], depth = slotChain_[slot + 1] - begin;
  for (std::uint32_t sphere = spheres_.slotBegin[slot]; sphere < spheres_.slotEnd[slot]; ++sphere) {
    const double* lever = &sphereLevers_[sphereChain_[sphere]];
    double* out = &w.sphereSuffix[sphereChain_[sphere] + sphere];
    out[depth] = 0.0;
    for (std::uint32_t m = depth; m-- > 0;) {
      out[m] = out[m + 1] + absDq[chainCoord_[begin + m]] * lever[m];
    }
  }
}

void MotionCertifier::evaluate(const double* a, const double* b, double t, Config& c) const {
  thread_local std::vector<double> q;
  q.resize(dof_);
  const double* state = q.data();
  if (t == 0.0) {
    state = a;
  } else if (t == 1.0) {
    state = b;
  } else {
    for (std::size_t i = 0; i < dof_; ++i) q[i] = a[i] + t * (b[i] - a[i]);
  }
  const std::size_t frames = spheres_.numFrames();
  const std::size_t slots = spheres_.slotLink.size();
  const std::size_t count = spheres_.r.size();
  if (c.frames.size() < frames) c.frames.resize(frames);
  if (c.trig.size() < 2 * spheres_.steps.size()) c.trig.resize(2 * spheres_.steps.size());
  if (c.bound.size() < slots) {
    c.bound.resize(slots);
    c.slotEta.resize(slots);
    c.placed.resize(slots);
  }
  if (c.x.size() < count) {
    c.x.resize(count);
    c.y.resize(count);
    c.z.resize(count);
    c.sphereEta.resize(count);
  }
  c.frames[0].R.setIdentity();
  c.frames[0].t.setZero();
  spheres_.forward(state, c.frames.data(), c.trig.data());
  for (std::size_t k = 0; k < slots; ++k) {
    const Frame& f = c.frames[static_cast<std::size_t>(spheres_.slotFrame[k])];
    c.bound[k].noalias() = f.R * spheres_.slotCenter[k];
    c.bound[k] += f.t;
  }
  std::fill(c.slotEta.begin(), c.slotEta.begin() + static_cast<std::ptrdiff_t>(slots),
            kNotComputed);
  std::fill(c.placed.begin(), c.placed.begin() + static_cast<std::ptrdiff_t>(slots), 0);
  std::fill(c.sphereEta.begin(), c.sphereEta.begin() + static_cast<std::ptrdiff_t>(count),
            kNotComputed);
}

void MotionCertifier::place(Config& c, std::size_t slot) const {
  if (c.placed[slot]) return;
  spheres_.placeSpheres(slot, c.frames.data(), c.x.data(), c.y.data(), c.z.data());
  c.placed[slot] = 1;
}

double MotionCertifier::slotSceneEta(Config& c, std::size_t slot, double cap) const {
  double& e = c.slotEta[slot];
  if (std::isnan(e)) {
    const Eigen::Vector3d& p = c.bound[slot];
    e = clearance(prims_, candidates_.data() + candidateBegin_[slot],
                  candidates_.data() + candidateBegin_[slot + 1], p.x(), p.y(), p.z(),
                  spheres_.slotRadius[slot], cap);
  }
  return e;
}

double MotionCertifier::sphereSceneEta(Config& c, std::size_t slot, std::size_t sphere,
                                       double cap) const {
  double& e = c.sphereEta[sphere];
  if (std::isnan(e)) {
    place(c, slot);
    e = clearance(prims_, candidates_.data() + candidateBegin_[slot],
                  candidates_.data() + candidateBegin_[slot + 1], c.x[sphere], c.y[sphere],
                  c.z[sphere], spheres_.r[sphere], cap);
  }
  return e;
}

bool MotionCertifier::test(const Item& it, Config& c0, Config& c1, double fraction, Work& w,
                           std::vector<Item>& out) const {
  const auto slotSuffix = [&](std::size_t k) { return &w.slotSuffix[slotChain_[k] + k]; };
  const double lambda = fraction * it.travel;
  const double needed = lambda * (1.0 + kCertificateMargin) + kCertificateMargin;
  const auto proven = [needed](double e0, double e1) { return e0 + e1 > needed; };
  // Clearances beyond this are not needed: a capped end and a free one prove it.
  const double cap = needed + kCertificateMargin;
  switch (it.kind) {
    case Item::SlotScene: {
      const std::size_t k = it.index;
      if (proven(slotSceneEta(c0, k, cap), slotSceneEta(c1, k, cap))) return true;
      sphereTravels(k, w);
      for (std::uint32_t s = spheres_.slotBegin[k]; s < spheres_.slotEnd[k]; ++s) {
        const Item sub{Item::SphereScene, it.index, s, 0, w.sphereSuffix[sphereChain_[s] + s]};
        if (!test(sub, c0, c1, fraction, w, out)) return false;
      }
      return true;
    }
    case Item::SphereScene: {
      const double e0 = sphereSceneEta(c0, it.index, it.i, cap);
      if (e0 == kMinusInfinity) return false;
      const double e1 = sphereSceneEta(c1, it.index, it.i, cap);
      if (e1 == kMinusInfinity) return false;
      if (!proven(e0, e1)) out.push_back(it);
      return true;
    }
    case Item::PairSelf: {
      const auto [a, b] = spheres_.selfPairs[it.index];
      const double rr = spheres_.slotRadius[a] + spheres_.slotRadius[b];
      if (proven((c0.bound[a] - c0.bound[b]).norm() - rr, (c1.bound[a] - c1.bound[b]).norm() - rr))
        return true;
      // Each side's spheres against the other's bounding sphere: a sphere proven free of
      // it is free of all its spheres. The pairs of the rest are tested one by one.
      const std::uint32_t shared = pairShared_[it.index];
      sphereTravels(a, w);
      sphereTravels(b, w);
      const auto survivors = [&](std::uint32_t side, std::uint32_t other,
                                 std::vector<std::uint32_t>& left) {
        place(c0, side);
        place(c1, side);
        left.clear();
        const double travelOther = slotSuffix(other)[shared];
        const Eigen::Vector3d& o0 = c0.bound[other];
        const Eigen::Vector3d& o1 = c1.bound[other];
        for (std::uint32_t s = spheres_.slotBegin[side]; s < spheres_.slotEnd[side]; ++s) {
          const double rs = spheres_.r[s] + spheres_.slotRadius[other];
          const double e0 = std::sqrt(square(c0.x[s] - o0.x()) + square(c0.y[s] - o0.y()) +
                                      square(c0.z[s] - o0.z())) -
                            rs;
          const double e1 = std::sqrt(square(c1.x[s] - o1.x()) + square(c1.y[s] - o1.y()) +
                                      square(c1.z[s] - o1.z())) -
                            rs;
          const double need =
              fraction * (w.sphereSuffix[sphereChain_[s] + s + shared] + travelOther);
          if (!(e0 + e1 > need * (1.0 + kCertificateMargin) + kCertificateMargin)) {
            left.push_back(s);
          }
        }
      };
      survivors(a, b, w.leftA);
      if (w.leftA.empty()) return true;
      survivors(b, a, w.leftB);
      if (w.leftB.empty()) return true;
      // (SpherePairSelf items do not use leftA and leftB.)
      for (const std::uint32_t s : w.leftA) {
        for (const std::uint32_t u : w.leftB) {
          const Item sub{Item::SpherePairSelf, it.index, s, u,
                         w.sphereSuffix[sphereChain_[s] + s + shared] +
                             w.sphereSuffix[sphereChain_[u] + u + shared]};
          if (!test(sub, c0, c1, fraction, w, out)) return false;
        }
      }
      return true;
    }
    case Item::SpherePairSelf: {
      const auto [a, b] = spheres_.selfPairs[it.index];
      place(c0, a);
      place(c0, b);
      place(c1, a);
      place(c1, b);
      const std::uint32_t s = it.i, u = it.j;
      const double rr = spheres_.r[s] + spheres_.r[u];
      const auto gap = [&](const Config& c) {
        const double dx = c.x[s] - c.x[u], dy = c.y[s] - c.y[u], dz = c.z[s] - c.z[u];
        const double d2 = dx * dx + dy * dy + dz * dz;
        // The checker's contact: |c1 - c2| <= r1 + r2.
        return d2 <= rr * rr ? kMinusInfinity : std::sqrt(d2) - rr;
      };
      const double e0 = gap(c0);
      if (e0 == kMinusInfinity) return false;
      const double e1 = gap(c1);
      if (e1 == kMinusInfinity) return false;
      if (!proven(e0, e1)) out.push_back(it);
      return true;
    }
  }
  return false;
}

bool MotionCertifier::certify(const double* a, const double* b, const CertificateLimits& limits,
                              CertificateStats* stats) const {
  thread_local Work w;
  CertificateStats local;
  CertificateStats& st = stats != nullptr ? *stats : local;
  st = {};
  w.absDq.resize(dof_);
  double length2 = 0.0;
  for (std::size_t i = 0; i < dof_; ++i) {
    if (!(a[i] >= lower_[i] && a[i] <= upper_[i] && b[i] >= lower_[i] && b[i] <= upper_[i])) {
      return false;
    }
    w.absDq[i] = std::abs(b[i] - a[i]);
    length2 += w.absDq[i] * w.absDq[i];
  }
  if (fixedHit_) return false;
  const double length = std::sqrt(length2);
  w.used = 0;
  const auto acquire = [&](double t) {
    if (w.used == w.configs.size()) w.configs.emplace_back();
    evaluate(a, b, t, w.configs[w.used]);
    ++st.evaluations;
    return static_cast<std::uint32_t>(w.used++);
  };
  w.items.clear();
  w.intervals.clear();
  const std::uint32_t c0 = acquire(0.0);
  const std::uint32_t c1 = acquire(1.0);
  startMotion(w.absDq.data(), w);
  for (const std::uint32_t k : movingSlots_) {
    w.items.push_back({Item::SlotScene, k, 0, 0, w.slotSuffix[slotChain_[k] + k]});
  }
  for (std::uint32_t p = 0; p < spheres_.selfPairs.size(); ++p) {
    const auto [sa, sb] = spheres_.selfPairs[p];
    const std::uint32_t shared = pairShared_[p];
    w.items.push_back(
        {Item::PairSelf, p, 0, 0,
         w.slotSuffix[slotChain_[sa] + sa + shared] + w.slotSuffix[slotChain_[sb] + sb + shared]});
  }
  w.intervals.push_back({c0, c1, 0.0, 1.0, 0, static_cast<std::uint32_t>(w.items.size())});
  for (std::size_t head = 0; head < w.intervals.size(); ++head) {
    const Interval iv = w.intervals[head];
    ++st.intervals;
    const auto begin = static_cast<std::uint32_t>(w.items.size());
    const double fraction = iv.t1 - iv.t0;
    for (std::uint32_t k = iv.begin; k < iv.end; ++k) {
      const Item it = w.items[k];  // a copy: test appends to w.items
      if (!test(it, w.configs[iv.c0], w.configs[iv.c1], fraction, w, w.items)) return false;
    }
    const auto end = static_cast<std::uint32_t>(w.items.size());
    if (begin == end) continue;
    if (fraction * length < limits.minStep || st.evaluations >= limits.maxEvaluations) {
      return false;
    }
    const double mid = 0.5 * (iv.t0 + iv.t1);
    const std::uint32_t cm = acquire(mid);
    w.intervals.push_back({iv.c0, cm, iv.t0, mid, begin, end});
    w.intervals.push_back({cm, iv.c1, mid, iv.t1, begin, end});
  }
  return true;
}

}  // namespace jitstar::collision
