// A proof that a straight joint-space motion is collision-free for the sphere model, not
// a check of points at a resolution: conservative advancement by two clearance balls
// (Schwarzer, Saha and Latombe, T-RO 2005), for the scene and for the self pairs.
//
// Each sphere's centre moves, over the motion q(t) = a + t (b - a), by at most
//   lambda = sum over the joints i of its chain of |b_i - a_i| * rho_i,
// with rho_i an upper bound, for every configuration, on its distance from joint i's axis
// (1 along a prismatic joint). With eta(q) a lower bound on its clearance (distance of
// the centre to the nearest primitive, less the radius) the sphere is free on [t0, t1]
// when eta(q(t0)) + eta(q(t1)) > (t1 - t0) lambda: at every t it lies in one of the two
// clearance balls. A self pair counts only the joints that are in one chain and not the
// other (the shared ones move both rigidly) and its distance less both radii. Intervals
// that are not proven are halved (breadth first, coarse to fine) down to a minimum
// joint-space length; a motion with an unproven interval shorter than that, or with a
// sphere in contact at an evaluated configuration, is refused.
//
// Levels of the proof: a slot's (link's) bounding sphere first, then its spheres; a self
// pair's two bounding spheres, then each side's spheres against the other side's bounding
// sphere, then the pairs of the spheres neither of those proved. An interval re-tests only what its
// parent could not prove.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "collision/Primitives.h"
#include "collision/SphereRobot.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/Robot.h"

namespace jitstar::collision {

/** Added to lambda before the two-ball comparison (metres): the proof needs
 *  eta0 + eta1 > lambda * (1 + kCertificateMargin) + kCertificateMargin, so that
 *  rounding in the forward kinematics and the distances (about 1e-15 m here) cannot
 *  turn a touching sphere into a certified one. */
constexpr double kCertificateMargin = 1e-9;

using CertificateLimits = MotionCertificateOptions;
using CertificateStats = MotionCertificateStats;

class MotionCertifier {
 public:
  /** candidates[candidateBegin[slot] .. candidateBegin[slot + 1]) are the primitives a
   *  slot can reach (CollisionChecker's lists); fixedHit: the slots fixed in the world
   *  touch the scene (then nothing is certified). */
  MotionCertifier(const RobotModel& robot, const SphereRobot& spheres, const Primitives& prims,
                  const std::vector<Candidate>& candidates,
                  const std::vector<std::uint32_t>& candidateBegin, bool fixedHit);

  /** True only when no sphere touches a primitive and no self pair touches for any t in
   *  [0, 1] of the straight motion a -> b (both within the joint limits; ends included).
   *  Refuses what it cannot prove within the limits. */
  bool certify(const double* a, const double* b, const CertificateLimits& limits,
               CertificateStats* stats = nullptr) const;

  /** The travel bound, for tests: rho of sphere s's centre about coordinate i (the sum
   *  over the joints of its chain that the coordinate drives; 0 for none). */
  double sphereLever(std::size_t sphere, std::size_t coordinate) const;

 private:
  struct Config;
  struct Item;
  struct Interval;
  struct Work;

  void evaluate(const double* a, const double* b, double t, Config& c) const;
  double slotSceneEta(Config& c, std::size_t slot, double cap) const;
  /** The sphere's clearance bound; -infinity when it touches (the state collides). */
  double sphereSceneEta(Config& c, std::size_t slot, std::size_t sphere, double cap) const;
  void place(Config& c, std::size_t slot) const;
  /** Per motion: the travel sums of every slot's bounding-sphere centre along its chain
   *  (Work::slotSuffix): entry m is the travel owed to the joints at chain positions m
   *  and after. */
  void startMotion(const double* absDq, Work& w) const;
  /** The same for the spheres of a slot (Work::sphereSuffix), once per motion. */
  void sphereTravels(std::size_t slot, Work& w) const;

  /** Tests one item on an interval; appends what it cannot prove to `out`. Returns false
   *  when a sphere touches at an end (the motion collides). */
  bool test(const Item& item, Config& c0, Config& c1, double fraction, Work& w,
            std::vector<Item>& out) const;

  const SphereRobot& spheres_;
  const Primitives& prims_;
  const std::vector<Candidate>& candidates_;
  const std::vector<std::uint32_t>& candidateBegin_;
  bool fixedHit_;
  std::size_t dof_;
  std::vector<double> lower_, upper_;
  std::vector<std::uint32_t> sphereSlot_;  ///< slot of each sphere
  /** Each slot's chain, root first: coordinates chainCoord_[slotChain_[k] ..
   *  slotChain_[k + 1]) with the levers of its bounding-sphere centre at the same
   *  positions of slotLevers_; a sphere's levers at sphereLevers_[sphereChain_[s] ..]
   *  (its slot's depth). */
  std::vector<std::uint32_t> chainCoord_, slotChain_, sphereChain_;
  std::vector<double> slotLevers_, sphereLevers_;
  /** Per self pair (SphereRobot::selfPairs): how many chain positions the two share. */
  std::vector<std::uint32_t> pairShared_;
  /** Slots that move (not fixed in the world): the scene items of a motion. */
  std::vector<std::uint32_t> movingSlots_;
};

}  // namespace jitstar::collision
