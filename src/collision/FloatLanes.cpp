#include "collision/FloatLanes.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace jitstar::collision {

namespace {

/** x in float, rounded up (a radius or half size: rounding never shrinks a test). */
float roundUp(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

std::atomic<bool>& avx2Flag() {
  static std::atomic<bool> on{avx2Supported() &&
                              avx2LanesAllowedBy(std::getenv("JITSTAR_AVX2_LANES"))};
  return on;
}

}  // namespace

bool avx2LanesAllowedBy(const char* value) {
  if (value == nullptr || std::string(value) == "1") return true;
  if (std::string(value) == "0") return false;
  throw std::invalid_argument("JITSTAR_AVX2_LANES must be 0 or 1, not '" + std::string(value) +
                              "'");
}

bool avx2Supported() {
  static const bool supported = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return supported;
}

bool avx2LanesActive() { return avx2Flag().load(std::memory_order_relaxed); }

void setAvx2Lanes(bool on) { avx2Flag().store(on && avx2Supported(), std::memory_order_relaxed); }

FloatLaneCounts& floatLaneCounts() {
  thread_local FloatLaneCounts counts;
  return counts;
}

// The margin. The filter computes in float what the scalar checker computes in double;
// with u = 2^-24 (float's unit roundoff) and first-order error terms:
//
// Rotations. A frame's rotation R_f = R_parent * R0 * Rz(q). Float R0 (entries rounded:
// |dR0|_F <= sqrt(3) u), the 3x3 product (each entry a 3-term dot product of unit rows
// and columns: error <= 3u, so |.|_F <= 9u), sin and cos (double reduction, float
// polynomials: <= 3u each, |dRz|_F <= 6u) and the column mix (<= 3u per entry, 6 entries:
// < 7.4u) add at most 25u to the spectral norm of the error per joint; a frame D joints
// from the world has |dR_f| <= 25 u D.
// Translations. t_f = R_parent t0 + t_parent: the parent's rotation error times |t0|,
// plus the dot products' and t0's rounding (<= 6.2u |t0|) and the addition's (u |t_f|,
// |t_f| <= L_f): |dt_f| <= u L_f (26 D + 7), L_f the sum of |t0| along the chain plus
// the prismatic travel (a prismatic joint's q axis is an offset of at most that length).
// Sphere centres c = R_f l + t_f: |dc| <= u (L_f + |l|)(26 D + 8) =: E (bounding sphere
// centres likewise, l their centre in the frame).
// Distances. Against a primitive (centre p, half sizes up to A, all rounded: sizes up,
// never shrinking a test), from a point at most S = L_f + |l| from the world origin: the
// difference (u (S + |p|)), the float inverse rotation and its dot products (7u (S +
// |p|)), the box or cylinder clamp (u (|l| + A)), the squares and their sum (1.5u of the
// distance, at most S + |p|) and the squared threshold (1.5u of (r + A + margin)):
// <= 12u (S + |p| + A). Between two robot spheres (both centres within S of the origin):
// <= 6u S.
// So a float distance is within E + 12u (S + |p| + A) of the double one; the margin is
// twice the largest such bound over the robot's spheres and bounding spheres and the
// primitives they can reach (the factor covers the second-order terms), and at least
// 1e-6 m. A float test "distance > radius + margin" then implies the double distance
// exceeds the radius: the scalar checker finds no contact there either (self pairs: each
// centre may be off by E, and the test inflates by two margins). For the Panda in a
// MotionBenchMaker scene (L_f + |l| <= 1.6 m, D <= 7, |p| + A <= 2 m) that is about
// 4e-5 m; tests/collision/LaneChecker_test.cpp measures the float centre error of 100,000
// states per robot (about 1e-6 m) against it.
FloatLanes::FloatLanes(const RobotModel& robot, const SphereRobot& spheres, const Primitives& prims,
                       const std::vector<Candidate>& candidates,
                       const std::vector<std::uint32_t>& candidateBegin, const SceneGroups& groups,
                       bool fixedCollides) {
  constexpr double u = 0x1p-24;
  // Per frame: joints from the world (D) and chain length (L).
  const std::size_t frames = spheres.numFrames();
  std::vector<double> depth(frames, 0.0), length(frames, 0.0);
  for (std::size_t k = 0; k < spheres.steps.size(); ++k) {
    const KinematicStep& s = spheres.steps[k];
    const auto p = static_cast<std::size_t>(s.parent);
    double travel = 0.0;
    if (s.prismatic) {
      const auto i = static_cast<Eigen::Index>(s.coordinate);
      travel = std::max(std::abs(robot.lowerLimits()[i]), std::abs(robot.upperLimits()[i]));
    }
    depth[k + 1] = depth[p] + 1.0;
    length[k + 1] = length[p] + s.t0.norm() + travel;
  }
  // The largest reach of a primitive any slot can reach (|p| + largest half size).
  double sceneReach = 0.0;
  for (const Candidate& c : candidates) {
    const PrimitiveSet& set = prims.set(c.type);
    const double size = std::max({set.a[c.k], set.b[c.k], set.c[c.k]});
    sceneReach = std::max(sceneReach, std::hypot(set.px[c.k], set.py[c.k], set.pz[c.k]) + size);
  }
  double worst = 0.0;
  const auto bound = [&](std::size_t frame, double local) {
    const double S = length[frame] + local;
    const double E = u * S * (26.0 * depth[frame] + 8.0);
    worst = std::max(worst, E + 12.0 * u * (S + sceneReach));
  };
  const std::size_t slots = spheres.slotLink.size();
  for (std::size_t k = 0; k < slots; ++k) {
    const auto f = static_cast<std::size_t>(spheres.slotFrame[k]);
    bound(f, spheres.slotCenter[k].norm());
    for (std::uint32_t i = spheres.slotBegin[k]; i < spheres.slotEnd[k]; ++i) {
      bound(f, std::hypot(spheres.cx[i], spheres.cy[i], spheres.cz[i]));
    }
  }
  for (std::size_t f = 0; f < spheres.numFrames(); ++f) {
    if (spheres.frameRadius[f] > 0.0) bound(f, spheres.frameCenter[f].norm());
  }
  margin_ = std::max(2.0 * worst, 1e-6);
  const double m = margin_;

  for (const KinematicStep& s : spheres.steps) {
    FloatStep f{};
    f.parent = s.parent;
    f.coordinate = s.coordinate;
    f.prismatic = s.prismatic ? 1 : 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) f.R0[3 * i + j] = static_cast<float>(s.R0(i, j));
      f.t0[i] = static_cast<float>(s.t0[i]);
      f.axis[i] = static_cast<float>(s.axis[i]);
    }
    steps_.push_back(f);
  }
  for (std::size_t k = 0; k < slots; ++k) {
    slotFrame_.push_back(spheres.slotFrame[k]);
    slotBegin_.push_back(spheres.slotBegin[k]);
    slotEnd_.push_back(spheres.slotEnd[k]);
    slotCx_.push_back(static_cast<float>(spheres.slotCenter[k].x()));
    slotCy_.push_back(static_cast<float>(spheres.slotCenter[k].y()));
    slotCz_.push_back(static_cast<float>(spheres.slotCenter[k].z()));
    slotSceneRadius_.push_back(roundUp(spheres.slotRadius[k] + m));
    slotSelfRadius_.push_back(roundUp(spheres.slotRadius[k] + m));
  }
  for (std::size_t i = 0; i < spheres.r.size(); ++i) {
    cx_.push_back(static_cast<float>(spheres.cx[i]));
    cy_.push_back(static_cast<float>(spheres.cy[i]));
    cz_.push_back(static_cast<float>(spheres.cz[i]));
    sceneRadius_.push_back(roundUp(spheres.r[i] + m));
    selfRadius_.push_back(roundUp(spheres.r[i] + m));
  }
  candidateBegin_ = candidateBegin;
  for (std::size_t k = 0; k < slots; ++k) {
    const double br = spheres.slotRadius[k] + m;
    for (std::uint32_t j = candidateBegin[k]; j < candidateBegin[k + 1]; ++j) {
      const Candidate& c = candidates[j];
      candidates_.push_back({static_cast<float>(c.px), static_cast<float>(c.py),
                             static_cast<float>(c.pz), roundUp(c.ex + br), roundUp(c.ey + br),
                             roundUp(c.ez + br), c.type, c.k});
    }
  }
  for (std::uint32_t t = 0; t < kPrimitiveTypes; ++t) {
    const PrimitiveSet& from = prims.set(t);
    Set& to = sets_[t];
    const std::vector<double>* rot[9] = {&from.r00, &from.r01, &from.r02, &from.r10, &from.r11,
                                         &from.r12, &from.r20, &from.r21, &from.r22};
    for (std::size_t k = 0; k < from.size(); ++k) {
      for (int e = 0; e < 9; ++e) to.r[e].push_back(static_cast<float>((*rot[e])[k]));
      to.px.push_back(static_cast<float>(from.px[k]));
      to.py.push_back(static_cast<float>(from.py[k]));
      to.pz.push_back(static_cast<float>(from.pz[k]));
      to.a.push_back(roundUp(from.a[k]));
      to.b.push_back(roundUp(from.b[k]));
      to.c.push_back(roundUp(from.c[k]));
    }
    FloatPrimitives& v = model_.sets[t];
    const float** fields[9] = {&v.r00, &v.r01, &v.r02, &v.r10, &v.r11,
                               &v.r12, &v.r20, &v.r21, &v.r22};
    for (int e = 0; e < 9; ++e) *fields[e] = to.r[e].data();
    v.px = to.px.data();
    v.py = to.py.data();
    v.pz = to.pz.data();
    v.a = to.a.data();
    v.b = to.b.data();
    v.c = to.c.data();
  }
  for (const auto& [a, b] : spheres.selfPairs) {
    selfPairs_.push_back(a);
    selfPairs_.push_back(b);
  }
  for (const auto& g : spheres.selfGroups) {
    selfGroups_.insert(selfGroups_.end(),
                       {static_cast<std::uint32_t>(g.frameA), static_cast<std::uint32_t>(g.frameB),
                        g.begin, g.end, g.runBegin, g.runEnd});
  }
  for (const auto& r : spheres.selfRuns)
    selfRuns_.insert(selfRuns_.end(), {r.slot, r.begin, r.end});
  for (std::size_t f = 0; f < spheres.numFrames(); ++f) {
    frameCx_.push_back(static_cast<float>(spheres.frameCenter[f].x()));
    frameCy_.push_back(static_cast<float>(spheres.frameCenter[f].y()));
    frameCz_.push_back(static_cast<float>(spheres.frameCenter[f].z()));
    frameSelfRadius_.push_back(spheres.frameRadius[f] > 0.0 ? roundUp(spheres.frameRadius[f] + m)
                                                            : 0.0f);
  }
  slotGroup_ = groups.slotGroup;
  groupSlots_ = groups.slots;
  for (const auto& g : groups.groups) {
    sceneGroups_.insert(sceneGroups_.end(),
                        {g.frame, g.candidateBegin, g.candidateEnd, g.slotBegin, g.slotEnd});
    groupExtentBegin_.push_back(static_cast<std::uint32_t>(groupSlotExtents_.size()));
    const double fr = spheres.frameRadius[g.frame] + m;
    for (std::uint32_t i = g.candidateBegin; i < g.candidateEnd; ++i) {
      const Candidate& c = groups.candidates[i];
      groupCandidates_.push_back({static_cast<float>(c.px), static_cast<float>(c.py),
                                  static_cast<float>(c.pz), roundUp(c.ex + fr), roundUp(c.ey + fr),
                                  roundUp(c.ez + fr), c.type, c.k});
      for (std::uint32_t j = g.slotBegin; j < g.slotEnd; ++j) {
        const double br = spheres.slotRadius[groups.slots[j]] + m;
        groupSlotExtents_.insert(groupSlotExtents_.end(),
                                 {roundUp(c.ex + br), roundUp(c.ey + br), roundUp(c.ez + br)});
      }
    }
  }
  model_.fixedCollides = fixedCollides ? 1u : 0u;
  model_.slotGroup = slotGroup_.data();
  model_.sceneGroups = sceneGroups_.data();
  model_.groupSlots = groupSlots_.data();
  model_.groupCandidates = groupCandidates_.data();
  model_.groupSlotExtents = groupSlotExtents_.data();
  model_.groupExtentBegin = groupExtentBegin_.data();
  model_.steps = steps_.data();
  model_.numSteps = static_cast<std::uint32_t>(steps_.size());
  model_.numSlots = static_cast<std::uint32_t>(slots);
  model_.slotFrame = slotFrame_.data();
  model_.slotBegin = slotBegin_.data();
  model_.slotEnd = slotEnd_.data();
  model_.slotCx = slotCx_.data();
  model_.slotCy = slotCy_.data();
  model_.slotCz = slotCz_.data();
  model_.slotSceneRadius = slotSceneRadius_.data();
  model_.slotSelfRadius = slotSelfRadius_.data();
  model_.cx = cx_.data();
  model_.cy = cy_.data();
  model_.cz = cz_.data();
  model_.sceneRadius = sceneRadius_.data();
  model_.selfRadius = selfRadius_.data();
  model_.candidates = candidates_.data();
  model_.candidateBegin = candidateBegin_.data();
  model_.selfPairs = selfPairs_.data();
  model_.numSelfPairs = static_cast<std::uint32_t>(spheres.selfPairs.size());
  model_.selfGroups = selfGroups_.data();
  model_.numSelfGroups = static_cast<std::uint32_t>(spheres.selfGroups.size());
  model_.selfRuns = selfRuns_.data();
  model_.frameCx = frameCx_.data();
  model_.frameCy = frameCy_.data();
  model_.frameCz = frameCz_.data();
  model_.frameSelfRadius = frameSelfRadius_.data();
  model_.numSpheres = static_cast<std::uint32_t>(cx_.size());
}

float* FloatLanes::scratch() const {
  thread_local std::vector<float> s;
  const std::size_t need = avx2ScratchFloats(model_);
  if (s.size() < need) s.resize(need);
  return s.data();
}

unsigned FloatLanes::uncertainLanes(const double* q, unsigned active) const {
  return avx2UncertainLanes(model_, q, active, scratch());
}

void FloatLanes::sphereCentres(const double* q, float* x, float* y, float* z) const {
  avx2SphereCentres(model_, q, scratch(), x, y, z);
}

}  // namespace jitstar::collision
