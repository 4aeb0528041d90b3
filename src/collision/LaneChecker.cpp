#include "collision/LaneChecker.h"

namespace jitstar::collision {

namespace {

using VL = VectorOps<LaneDouble>;

}  // namespace

/** Per-thread scratch: frames, bounding sphere centres per slot, world sphere centres
 *  (placed lazily, per slot), and the spheres of a self check that survive the filter
 *  against the other slot's bounding sphere, with the lanes where they survive. */
struct LaneChecker::Scratch {
  std::vector<LaneFrame> frames;
  std::vector<Lane> bx, by, bz;
  std::vector<Lane> x, y, z;
  std::vector<unsigned char> placed;
  std::vector<std::uint32_t> nearA, nearB;
  std::vector<LaneMask> maskA, maskB;

  void resize(const SphereRobot& s) {
    if (frames.size() < s.numFrames()) frames.resize(s.numFrames());
    const std::size_t slots = s.slotLink.size(), spheres = s.r.size();
    if (bx.size() < slots) {
      bx.resize(slots);
      by.resize(slots);
      bz.resize(slots);
      placed.resize(slots);
    }
    if (x.size() < spheres) {
      x.resize(spheres);
      y.resize(spheres);
      z.resize(spheres);
      nearA.resize(spheres);
      nearB.resize(spheres);
      maskA.resize(spheres);
      maskB.resize(spheres);
    }
  }
};

LaneChecker::LaneChecker(const SphereRobot& robot, const Primitives& prims,
                         const std::vector<Candidate>& candidates,
                         const std::vector<std::uint32_t>& candidateBegin)
    : robot_(robot), prims_(prims), candidates_(candidates), candidateBegin_(candidateBegin) {}

void LaneChecker::place(std::size_t slot, Scratch& s) const {
  if (s.placed[slot]) return;
  robot_.placeSphereLanes(slot, s.frames.data(), s.x.data(), s.y.data(), s.z.data());
  s.placed[slot] = 1;
}

bool LaneChecker::slotHitsScene(std::size_t slot, Scratch& s) const {
  const LaneDouble bx = s.bx[slot].v, by = s.by[slot].v, bz = s.bz[slot].v;
  const double br = robot_.slotRadius[slot];
  const Candidate* c = candidates_.data() + candidateBegin_[slot];
  const Candidate* end = candidates_.data() + candidateBegin_[slot + 1];
  for (; c != end; ++c) {
    // The bounding-box pre-test, then the primitive against the bounding sphere, then
    // the spheres: each only in the lanes that passed the tests before it.
    const LaneMask outside =
        outsideBox(bx, by, bz, VL::broadcast(c->px), VL::broadcast(c->py), VL::broadcast(c->pz),
                   VL::broadcast(c->ex + br), VL::broadcast(c->ey + br), VL::broadcast(c->ez + br));
    LaneMask lanes = outside == 0;
    if (!any(lanes)) continue;
    const PrimitiveSet& set = prims_.set(c->type);
    const auto test = [&](auto type) {
      constexpr std::uint32_t kType = decltype(type)::value;
      lanes &= touches<kType>(set, c->k, bx, by, bz, VL::broadcast(br));
      if (!any(lanes)) return false;
      place(slot, s);
      LaneMask hit{};
      for (std::uint32_t i = robot_.slotBegin[slot]; i < robot_.slotEnd[slot]; ++i) {
        hit |= touches<kType>(set, c->k, s.x[i].v, s.y[i].v, s.z[i].v, VL::broadcast(robot_.r[i]));
      }
      return any(hit & lanes);
    };
    bool hit = false;
    switch (c->type) {
      case kBox:
        hit = test(std::integral_constant<std::uint32_t, kBox>());
        break;
      case kCylinder:
        hit = test(std::integral_constant<std::uint32_t, kCylinder>());
        break;
      default:
        hit = test(std::integral_constant<std::uint32_t, kSphere>());
        break;
    }
    if (hit) return true;
  }
  return false;
}

bool LaneChecker::slotsTouch(std::size_t a, std::size_t b, Scratch& s) const {
  const double rr = robot_.slotRadius[a] + robot_.slotRadius[b];
  const LaneMask lanes = spheresTouch(s.bx[a].v, s.by[a].v, s.bz[a].v, s.bx[b].v, s.by[b].v,
                                      s.bz[b].v, VL::broadcast(rr));
  if (!any(lanes)) return false;
  place(a, s);
  place(b, s);
  // Spheres of one slot near the other's bounding sphere, and in which lanes.
  const auto near = [&](std::size_t slot, std::size_t other, std::uint32_t* out,
                        LaneMask* outMask) {
    const LaneDouble cx = s.bx[other].v, cy = s.by[other].v, cz = s.bz[other].v;
    const double rb = robot_.slotRadius[other];
    std::size_t n = 0;
    for (std::uint32_t i = robot_.slotBegin[slot]; i < robot_.slotEnd[slot]; ++i) {
      const double r = robot_.r[i] + rb;
      const LaneMask m =
          spheresTouch(s.x[i].v, s.y[i].v, s.z[i].v, cx, cy, cz, VL::broadcast(r)) & lanes;
      out[n] = i;
      outMask[n] = m;
      n += any(m) ? 1 : 0;
    }
    return n;
  };
  const std::size_t na = near(a, b, s.nearA.data(), s.maskA.data());
  if (na == 0) return false;
  const std::size_t nb = near(b, a, s.nearB.data(), s.maskB.data());
  for (std::size_t u = 0; u < na; ++u) {
    const std::uint32_t i = s.nearA[u];
    const LaneDouble xi = s.x[i].v, yi = s.y[i].v, zi = s.z[i].v;
    const double ri = robot_.r[i];
    for (std::size_t v = 0; v < nb; ++v) {
      const std::uint32_t j = s.nearB[v];
      const double r = ri + robot_.r[j];
      const LaneMask m = spheresTouch(xi, yi, zi, s.x[j].v, s.y[j].v, s.z[j].v, VL::broadcast(r));
      if (any(m & s.maskA[u] & s.maskB[v])) return true;
    }
  }
  return false;
}

bool LaneChecker::anyInCollision(const double* q) const {
  thread_local Scratch s;
  s.resize(robot_);
  LaneFrame& world = s.frames[0];
  for (int i = 0; i < 9; ++i) world.R[i] = broadcast(i % 4 == 0 ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i) world.t[i] = LaneDouble{};
  robot_.forwardLanes(q, s.frames.data());
  const std::size_t slots = robot_.slotLink.size();
  for (std::size_t k = 0; k < slots; ++k) {
    const LaneFrame& f = s.frames[static_cast<std::size_t>(robot_.slotFrame[k])];
    const Eigen::Vector3d& c = robot_.slotCenter[k];
    placePoint(f, c.x(), c.y(), c.z(), s.bx[k].v, s.by[k].v, s.bz[k].v);
    s.placed[k] = 0;
  }
  for (std::size_t k = 0; k < slots; ++k) {
    if (slotHitsScene(k, s)) return true;
  }
  for (const auto& [a, b] : robot_.selfPairs) {
    if (slotsTouch(a, b, s)) return true;
  }
  return false;
}

}  // namespace jitstar::collision
