// The collision check of one state: forward kinematics of the sphere-carrying links, then
// per link a bounding-sphere test against each primitive before its spheres are tested
// (the links of a frame with several as one group first, SceneGroups.h); then the self
// pairs, again bounding spheres first: the pairs of two frames as a group (the frames'
// bounding spheres), then those of one slot with a frame, then each pair. Returns at the
// first contact.
#include "jitstar/CollisionChecker.h"

#include <sstream>

#include "collision/Culling.h"
#include "collision/FloatLanes.h"
#include "collision/LaneChecker.h"
#include "collision/MotionCertificate.h"
#include "collision/Primitives.h"
#include "collision/SceneGroups.h"
#include "collision/SphereRobot.h"
#include "jitstar/Scene.h"

namespace jitstar {

using collision::Candidate;
using collision::Frame;
using collision::PrimitiveSet;

namespace {

/** Per-thread scratch: frames, joint sines and cosines, world sphere centres (placed
 *  lazily, per slot), bounding sphere centres, and the sphere lists of a self check. */
struct Scratch {
  std::vector<Frame> frames;
  std::vector<double> trig;
  std::vector<double> x, y, z;
  std::vector<Eigen::Vector3d> bound, frameBound;
  std::vector<unsigned char> placed;
  std::vector<std::uint32_t> nearA, nearB;
  void resize(const collision::SphereRobot& s) {
    if (frames.size() < s.numFrames()) frames.resize(s.numFrames());
    if (frameBound.size() < s.numFrames()) frameBound.resize(s.numFrames());
    if (trig.size() < 2 * s.steps.size()) trig.resize(2 * s.steps.size());
    if (x.size() < s.r.size()) {
      x.resize(s.r.size());
      y.resize(s.r.size());
      z.resize(s.r.size());
    }
    if (bound.size() < s.slotLink.size()) bound.resize(s.slotLink.size());
    if (placed.size() < s.slotLink.size()) placed.resize(s.slotLink.size());
    if (nearA.size() < s.r.size()) {
      nearA.resize(s.r.size());
      nearB.resize(s.r.size());
    }
  }
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

/** What a check tests: the scene (without the slots fixed in the world, whose contact
 *  with it CollisionChecker::Impl::fixedHit holds), the self pairs, or only the fixed
 *  slots against the scene (once, for fixedHit). */
enum : unsigned { kScene = 1u, kSelf = 2u, kFixedOnly = 4u };

/** A contact found: slot and the primitive (scene) or the other slot (self). */
struct Hit {
  bool found{false};
  bool self{false};
  std::size_t slot{0}, other{0};
};

}  // namespace

struct CollisionChecker::Impl {
  Impl(const RobotModel& r, const Scene& s)
      : robot(r),
        scene(s),
        spheres(r),
        prims(s),
        lanes(spheres, prims, candidates, candidateBegin) {
    const std::size_t slots = spheres.slotLink.size();
    candidateBegin.push_back(0);
    for (std::size_t k = 0; k < slots; ++k) {
      // Everything a slot can reach lies within `reach` of its root link's (fixed) origin:
      // the lengths of the joint offsets from the slot's frame up the chain, prismatic
      // travel, and the slot's bounding sphere in its frame. A slot fixed to the world
      // has its bounding sphere in world coordinates.
      const auto& links = robot.links();
      double reach = spheres.slotCenter[k].norm() + spheres.slotRadius[k];
      Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
      const std::int32_t frameLink =
          spheres.frameLink[static_cast<std::size_t>(spheres.slotFrame[k])];
      if (frameLink >= 0) {
        auto li = static_cast<std::size_t>(frameLink);
        while (true) {
          if (links[li].type == RobotModel::JointType::Prismatic) {
            reach += std::max(std::abs(links[li].lower), std::abs(links[li].upper));
          }
          if (links[li].parent < 0) break;
          reach += links[li].origin.translation().norm();
          li = static_cast<std::size_t>(links[li].parent);
        }
        anchor = links[li].origin.translation();
      }
      reach = collision::padForCulling(reach);
      for (std::uint32_t t = 0; t < collision::kPrimitiveTypes; ++t) {
        const PrimitiveSet& set = prims.set(t);
        for (std::uint32_t j = 0; j < set.size(); ++j) {
          const double d2 =
              collision::boxDistanceSq(anchor.x() - set.px[j], anchor.y() - set.py[j],
                                       anchor.z() - set.pz[j], set.ex[j], set.ey[j], set.ez[j]);
          if (d2 <= reach * reach) {
            candidates.push_back(
                {set.px[j], set.py[j], set.pz[j], set.ex[j], set.ey[j], set.ez[j], t, j});
          }
        }
      }
      candidateBegin.push_back(static_cast<std::uint32_t>(candidates.size()));
    }
    sceneGroups = collision::buildSceneGroups(spheres, candidates, candidateBegin);
    fixedHit = check(std::vector<double>(robot.dof(), 0.0).data(), kScene | kFixedOnly);
    floats = std::make_unique<collision::FloatLanes>(robot, spheres, prims, candidates,
                                                     candidateBegin, sceneGroups, fixedHit.found);
    certifier = std::make_unique<collision::MotionCertifier>(robot, spheres, prims, candidates,
                                                             candidateBegin, fixedHit.found);
  }

  RobotModel robot;
  Scene scene;
  collision::SphereRobot spheres;
  collision::Primitives prims;
  /** The primitives each slot can reach at all: candidates[candidateBegin[slot] ..
   *  candidateBegin[slot + 1]). */
  std::vector<Candidate> candidates;
  std::vector<std::uint32_t> candidateBegin;
  collision::SceneGroups sceneGroups;
  /** The first contact of the slots fixed in the world with the scene (none found: not
   *  found), the same in every state: checks test them only through this. */
  Hit fixedHit;
  collision::LaneChecker lanes;
  /** The AVX2 filter's data (used where collision::avx2LanesActive()). */
  std::unique_ptr<collision::FloatLanes> floats;
  /** Motion certificates on the same spheres and candidate lists. */
  std::unique_ptr<collision::MotionCertifier> certifier;

  /** anyInCollision on the AVX2 path: groups of 8 states through the float filter; the
   *  states it cannot clear are decided by the scalar check, so every verdict is the
   *  scalar one. */
  bool anyInCollisionAvx2(const double* states, std::size_t count) const {
    constexpr std::size_t W = collision::kAvx2Lanes;
    const std::size_t n = robot.dof();
    thread_local std::vector<double> q;
    q.resize(n * W);
    collision::FloatLaneCounts& counts = collision::floatLaneCounts();
    for (std::size_t first = 0; first < count; first += W) {
      // Coordinate-major; lanes beyond a short last group repeat its last state and are
      // left out of the test.
      const std::size_t lanes = std::min(W, count - first);
      for (std::size_t l = 0; l < W; ++l) {
        const double* state = states + (first + std::min(l, lanes - 1)) * n;
        for (std::size_t i = 0; i < n; ++i) q[i * W + l] = state[i];
      }
      ++counts.groups;
      counts.states += lanes;
      unsigned active = (1u << lanes) - 1u;
      while (active != 0) {
        const unsigned uncertain = floats->uncertainLanes(q.data(), active);
        if (uncertain == 0) break;
        for (std::size_t l = 0; l < lanes; ++l) {
          if (!(uncertain & (1u << l))) continue;
          ++counts.rechecked;
          if (check(states + (first + l) * n, kScene | kSelf).found) return true;
        }
        active &= ~uncertain;
      }
    }
    return false;
  }

  /** validMany on the AVX2 path: the float filter clears lanes, the scalar check decides
   *  the others. out[i] is already false for states outside the limits, which are left
   *  out of the lanes. */
  void validManyAvx2(const double* states, std::size_t count, bool* out) const {
    constexpr std::size_t W = collision::kAvx2Lanes;
    const std::size_t n = robot.dof();
    thread_local std::vector<double> q;
    thread_local std::vector<std::size_t> index;
    q.resize(n * W);
    index.resize(W);
    std::size_t next = 0;
    while (next < count) {
      // The next W states within the limits.
      std::size_t lanes = 0;
      while (lanes < W && next < count) {
        if (out[next]) index[lanes++] = next;
        ++next;
      }
      if (lanes == 0) break;
      for (std::size_t l = 0; l < W; ++l) {
        const double* state = states + index[std::min(l, lanes - 1)] * n;
        for (std::size_t i = 0; i < n; ++i) q[i * W + l] = state[i];
      }
      // The filter may stop at the first lanes it cannot clear: asked again for the rest.
      unsigned active = (1u << lanes) - 1u;
      while (active != 0) {
        const unsigned uncertain = floats->uncertainLanes(q.data(), active);
        if (uncertain == 0) break;
        for (std::size_t l = 0; l < lanes; ++l) {
          if (uncertain & (1u << l)) {
            out[index[l]] = !check(states + index[l] * n, kScene | kSelf).found;
          }
        }
        active &= ~uncertain;
      }
    }
  }

  void place(std::size_t slot, Scratch& s) const {
    if (s.placed[slot]) return;
    spheres.placeSpheres(slot, s.frames.data(), s.x.data(), s.y.data(), s.z.data());
    s.placed[slot] = 1;
  }

  /** The exact test of a slot against one primitive whose bounding box its bounding
   *  sphere reaches: the primitive against the bounding sphere, then the slot's spheres. */
  template <std::uint32_t Type>
  bool slotHits(const PrimitiveSet& set, std::uint32_t k, std::size_t slot, Scratch& s) const {
    const Eigen::Vector3d& b = s.bound[slot];
    if (!collision::touches<Type>(set, k, b.x(), b.y(), b.z(), spheres.slotRadius[slot])) {
      return false;
    }
    place(slot, s);
    return collision::anyTouches<Type>(set, k, s.x.data(), s.y.data(), s.z.data(), spheres.r.data(),
                                       spheres.slotBegin[slot], spheres.slotEnd[slot]);
  }

  /** Slot against the primitives it can reach: each primitive's world bounding box grown
   *  by the slot's bounding radius first (|d| <= e + r on every axis), then the exact
   *  test. */
  bool slotHitsScene(std::size_t slot, Scratch& s, std::size_t* which) const {
    const Candidate* c = candidates.data() + candidateBegin[slot];
    const Candidate* end = candidates.data() + candidateBegin[slot + 1];
    for (; c != end; ++c) {
      if (slotHitsCandidate(slot, *c, s, which)) return true;
    }
    return false;
  }

  /** Slot against one candidate primitive: the box test, then the exact test. */
  bool slotHitsCandidate(std::size_t slot, const Candidate& c, Scratch& s,
                         std::size_t* which) const {
    const Eigen::Vector3d& b = s.bound[slot];
    const double br = spheres.slotRadius[slot];
    if (std::abs(b.x() - c.px) > c.ex + br || std::abs(b.y() - c.py) > c.ey + br ||
        std::abs(b.z() - c.pz) > c.ez + br) {
      return false;
    }
    const PrimitiveSet& set = prims.set(c.type);
    bool hit = false;
    switch (c.type) {
      case collision::kBox:
        hit = slotHits<collision::kBox>(set, c.k, slot, s);
        break;
      case collision::kCylinder:
        hit = slotHits<collision::kCylinder>(set, c.k, slot, s);
        break;
      default:
        hit = slotHits<collision::kSphere>(set, c.k, slot, s);
        break;
    }
    if (hit) *which = set.index[c.k];
    return hit;
  }

  /** The slots of a scene group against their primitives: each primitive against the
   *  frame's bounding sphere first (box grown by its radius), then against each slot. */
  bool groupHitsScene(const collision::SceneGroups::Group& g, Scratch& s, std::size_t* slot,
                      std::size_t* which) const {
    const Eigen::Vector3d& f = s.frameBound[g.frame];
    const double fr = spheres.frameRadius[g.frame];
    for (std::uint32_t i = g.candidateBegin; i < g.candidateEnd; ++i) {
      const Candidate& c = sceneGroups.candidates[i];
      if (std::abs(f.x() - c.px) > c.ex + fr || std::abs(f.y() - c.py) > c.ey + fr ||
          std::abs(f.z() - c.pz) > c.ez + fr) {
        continue;
      }
      for (std::uint32_t j = g.slotBegin; j < g.slotEnd; ++j) {
        *slot = sceneGroups.slots[j];
        if (slotHitsCandidate(*slot, c, s, which)) return true;
      }
    }
    return false;
  }

  /** Spheres of two slots: each side's spheres are first filtered against the other's
   *  bounding sphere, then the survivors are tested pairwise. */
  bool slotsTouch(std::size_t a, std::size_t b, Scratch& s) const {
    const Eigen::Vector3d d = s.bound[a] - s.bound[b];
    const double rr = spheres.slotRadius[a] + spheres.slotRadius[b];
    if (d.squaredNorm() > rr * rr) return false;
    place(a, s);
    place(b, s);
    const std::size_t na = near(a, b, s, s.nearA.data());
    if (na == 0) return false;
    const std::size_t nb = near(b, a, s, s.nearB.data());
    for (std::size_t u = 0; u < na; ++u) {
      const std::uint32_t i = s.nearA[u];
      const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = spheres.r[i];
      for (std::size_t v = 0; v < nb; ++v) {
        const std::uint32_t j = s.nearB[v];
        const double r = ri + spheres.r[j];
        if (collision::spheresTouch(xi, yi, zi, s.x[j], s.y[j], s.z[j], r)) return true;
      }
    }
    return false;
  }

  /** Spheres of `slot` that touch the bounding sphere of `other`, into out. */
  std::size_t near(std::size_t slot, std::size_t other, const Scratch& s,
                   std::uint32_t* out) const {
    const Eigen::Vector3d& c = s.bound[other];
    const double cx = c.x(), cy = c.y(), cz = c.z(), rb = spheres.slotRadius[other];
    std::size_t n = 0;
    for (std::uint32_t i = spheres.slotBegin[slot]; i < spheres.slotEnd[slot]; ++i) {
      const double r = spheres.r[i] + rb;
      out[n] = i;
      n += collision::spheresTouch(s.x[i], s.y[i], s.z[i], cx, cy, cz, r) ? 1 : 0;
    }
    return n;
  }

  Hit check(const double* q, unsigned what) const {
    Scratch& s = scratch();
    s.resize(spheres);
    s.frames[0].R.setIdentity();
    s.frames[0].t.setZero();
    spheres.forward(q, s.frames.data(), s.trig.data());
    const std::size_t slots = spheres.slotLink.size();
    for (std::size_t k = 0; k < slots; ++k) {
      const Frame& f = s.frames[static_cast<std::size_t>(spheres.slotFrame[k])];
      s.bound[k].noalias() = f.R * spheres.slotCenter[k];
      s.bound[k] += f.t;
      s.placed[k] = 0;
    }
    // The frames' bounding spheres, for the scene groups and the self groups.
    for (std::size_t f = 0; f < spheres.numFrames(); ++f) {
      if (spheres.frameRadius[f] > 0.0) {
        s.frameBound[f].noalias() = s.frames[f].R * spheres.frameCenter[f];
        s.frameBound[f] += s.frames[f].t;
      }
    }
    if (what & kScene) {
      // The slots fixed in the world (frame 0) touch the scene in every state or in none.
      if (!(what & kFixedOnly) && fixedHit.found) return fixedHit;
      // Slot by slot; the slots of a frame with several as one group, in the place of its
      // first slot.
      for (std::size_t k = 0; k < slots; ++k) {
        if ((spheres.slotFrame[k] == 0) != ((what & kFixedOnly) != 0)) continue;
        std::size_t which = 0;
        const std::int32_t g = sceneGroups.slotGroup[k];
        if (g < 0) {
          if (slotHitsScene(k, s, &which)) return {true, false, k, which};
          continue;
        }
        const auto& group = sceneGroups.groups[static_cast<std::size_t>(g)];
        std::size_t slot = 0;
        if (sceneGroups.slots[group.slotBegin] == k && groupHitsScene(group, s, &slot, &which))
          return {true, false, slot, which};
      }
    }
    if (what & kSelf) {
      // A group of several pairs first as a whole: its two frames' bounding spheres.
      // Then a run of several pairs of one slot as a whole: the slot's bounding sphere
      // against the other frame's.
      for (const auto& g : spheres.selfGroups) {
        const auto fa = static_cast<std::size_t>(g.frameA);
        const auto fb = static_cast<std::size_t>(g.frameB);
        if (g.end - g.begin > 1) {
          const double rr = spheres.frameRadius[fa] + spheres.frameRadius[fb];
          if ((s.frameBound[fa] - s.frameBound[fb]).squaredNorm() > rr * rr) continue;
        }
        for (std::uint32_t r = g.runBegin; r < g.runEnd; ++r) {
          const auto& run = spheres.selfRuns[r];
          if (run.end - run.begin > 1) {
            const double rr = spheres.slotRadius[run.slot] + spheres.frameRadius[fb];
            if ((s.bound[run.slot] - s.frameBound[fb]).squaredNorm() > rr * rr) continue;
          }
          for (std::uint32_t i = run.begin; i < run.end; ++i) {
            const auto [a, b] = spheres.selfPairs[i];
            if (slotsTouch(a, b, s)) return {true, true, a, b};
          }
        }
      }
    }
    return {};
  }

  void checkSize(const Eigen::VectorXd& q) const {
    if (static_cast<std::size_t>(q.size()) != robot.dof()) {
      throw RobotError("state has " + std::to_string(q.size()) + " coordinates, robot '" +
                       robot.name() + "' has " + std::to_string(robot.dof()));
    }
  }
};

CollisionChecker::CollisionChecker(const RobotModel& robot, const Scene& scene)
    : impl_(std::make_unique<Impl>(robot, scene)) {}
CollisionChecker::~CollisionChecker() = default;

const RobotModel& CollisionChecker::robot() const { return impl_->robot; }

bool CollisionChecker::inCollision(const double* q) const {
  return impl_->check(q, kScene | kSelf).found;
}
bool CollisionChecker::inCollision(const Eigen::VectorXd& q) const {
  impl_->checkSize(q);
  return inCollision(q.data());
}
bool CollisionChecker::sceneCollision(const Eigen::VectorXd& q) const {
  impl_->checkSize(q);
  return impl_->check(q.data(), kScene).found;
}
bool CollisionChecker::selfCollision(const Eigen::VectorXd& q) const {
  impl_->checkSize(q);
  return impl_->check(q.data(), kSelf).found;
}

std::size_t CollisionChecker::laneWidth() {
  return collision::avx2LanesActive() ? collision::kAvx2Lanes : collision::kLanes;
}

bool CollisionChecker::anyInCollision(const double* states, std::size_t count) const {
  if (collision::avx2LanesActive()) return impl_->anyInCollisionAvx2(states, count);
  constexpr std::size_t W = collision::kLanes;
  const std::size_t n = impl_->robot.dof();
  thread_local std::vector<double> q;
  q.resize(n * W);
  // Groups of W states, transposed to coordinate-major; a short last group repeats its
  // last state.
  for (std::size_t first = 0; first < count; first += W) {
    for (std::size_t l = 0; l < W; ++l) {
      const double* state = states + std::min(first + l, count - 1) * n;
      for (std::size_t i = 0; i < n; ++i) q[i * W + l] = state[i];
    }
    if (impl_->lanes.anyInCollision(q.data())) return true;
  }
  return false;
}

void CollisionChecker::validMany(const double* states, std::size_t count, bool* out) const {
  const std::size_t n = impl_->robot.dof();
  const auto& lo = impl_->robot.lowerLimits();
  const auto& hi = impl_->robot.upperLimits();
  for (std::size_t k = 0; k < count; ++k) {
    const double* q = states + k * n;
    bool within = true;
    for (std::size_t i = 0; i < n && within; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      within = q[i] >= lo[e] && q[i] <= hi[e];
    }
    out[k] = within;
  }
  if (collision::avx2LanesActive()) {
    impl_->validManyAvx2(states, count, out);
    return;
  }
  // Without AVX2 the 4 double lanes answer only per group and are slower than the scalar
  // check (as for motions: defaultMotionCheckOrder), so each state is checked alone.
  for (std::size_t k = 0; k < count; ++k) {
    if (out[k]) out[k] = !inCollision(states + k * n);
  }
}

bool CollisionChecker::isValid(const double* q) const {
  const auto& lo = impl_->robot.lowerLimits();
  const auto& hi = impl_->robot.upperLimits();
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (!(q[i] >= lo[i] && q[i] <= hi[i])) return false;
  }
  return !inCollision(q);
}
bool CollisionChecker::isValid(const Eigen::VectorXd& q) const {
  impl_->checkSize(q);
  return isValid(q.data());
}

std::string CollisionChecker::describeCollision(const Eigen::VectorXd& q) const {
  impl_->checkSize(q);
  const Hit h = impl_->check(q.data(), kScene | kSelf);
  if (!h.found) return {};
  const auto& links = impl_->robot.links();
  const auto linkName = [&](std::size_t slot) {
    return links[static_cast<std::size_t>(impl_->spheres.slotLink[slot])].name;
  };
  std::ostringstream os;
  if (h.self) {
    os << "self collision of " << linkName(h.slot) << " and " << linkName(h.other);
  } else {
    const ScenePrimitive& p = impl_->scene.primitives[h.other];
    os << linkName(h.slot) << " touches object '" << p.object << "'";
  }
  return os.str();
}

bool CollisionChecker::motionCertified(const double* a, const double* b,
                                       const MotionCertificateOptions& options,
                                       MotionCertificateStats* stats) const {
  return impl_->certifier->certify(a, b, options, stats);
}

std::size_t CollisionChecker::selfPairCount() const { return impl_->spheres.selfPairs.size(); }

}  // namespace jitstar
