// The collision check of one state: forward kinematics of the sphere-carrying links, then
// per link a bounding-sphere test against each primitive before its spheres are tested;
// then the self pairs, again bounding spheres first. Returns at the first contact.
#include <sstream>

#include "collision/Primitives.h"
#include "collision/SphereRobot.h"
#include "jitstar/Scene.h"

namespace jitstar {

using collision::Frame;
using collision::PrimitiveSet;

namespace {

/** Per-thread scratch: link frames, world sphere centres (placed lazily, per slot),
 *  bounding sphere centres, and hit flags of one slot against one primitive set. */
struct Scratch {
  std::vector<Frame> frames;
  std::vector<double> x, y, z;
  std::vector<Eigen::Vector3d> bound;
  std::vector<unsigned char> placed;
  std::vector<std::uint32_t> flags;
  void resize(const collision::SphereRobot& s, std::size_t primitives) {
    if (frames.size() < s.numLinks) frames.resize(s.numLinks);
    if (x.size() < s.r.size()) {
      x.resize(s.r.size());
      y.resize(s.r.size());
      z.resize(s.r.size());
    }
    if (bound.size() < s.slotLink.size()) bound.resize(s.slotLink.size());
    if (placed.size() < s.slotLink.size()) placed.resize(s.slotLink.size());
    if (flags.size() < primitives) flags.resize(primitives);
  }
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

enum : unsigned { kScene = 1u, kSelf = 2u };

/** A contact found: slot and the primitive (scene) or the other slot (self). */
struct Hit {
  bool found{false};
  bool self{false};
  std::size_t slot{0}, other{0};
};

}  // namespace

struct CollisionChecker::Impl {
  Impl(const RobotModel& r, const Scene& s) : robot(r), scene(s), spheres(r), prims(s) {}

  RobotModel robot;
  Scene scene;
  collision::SphereRobot spheres;
  collision::Primitives prims;

  void place(std::size_t slot, Scratch& s) const {
    if (s.placed[slot]) return;
    spheres.placeSpheres(slot, s.frames.data(), s.x.data(), s.y.data(), s.z.data());
    s.placed[slot] = 1;
  }

  /** Slot against one primitive set: the bounding sphere against every primitive, then
   *  the slot's spheres against the primitives it touched. Pre-tests: the primitive's
   *  world bounding box, then the primitive itself, against the slot's bounding sphere. */
  template <int Type>
  bool slotHitsSet(const PrimitiveSet& set, std::size_t slot, Scratch& s,
                   std::size_t* which) const {
    if (set.size() == 0) return false;
    const Eigen::Vector3d& b = s.bound[slot];
    std::uint32_t* flags = s.flags.data();
    const double br = spheres.slotRadius[slot];
    if (!collision::flagNearBoxes(set, b.x(), b.y(), b.z(), br, flags)) return false;
    for (std::size_t k = 0; k < set.size(); ++k) {
      if (!flags[k] || !collision::touches<Type>(set, k, b.x(), b.y(), b.z(), br)) continue;
      place(slot, s);
      if (collision::anyTouches<Type>(set, k, s.x.data(), s.y.data(), s.z.data(), spheres.r.data(),
                                      spheres.slotBegin[slot], spheres.slotEnd[slot])) {
        *which = set.index[k];
        return true;
      }
    }
    return false;
  }

  bool slotsTouch(std::size_t a, std::size_t b, Scratch& s) const {
    const Eigen::Vector3d d = s.bound[a] - s.bound[b];
    const double rr = spheres.slotRadius[a] + spheres.slotRadius[b];
    if (d.squaredNorm() > rr * rr) return false;
    place(a, s);
    place(b, s);
    const Eigen::Vector3d& cb = s.bound[b];
    const double rb = spheres.slotRadius[b];
    for (std::uint32_t i = spheres.slotBegin[a]; i < spheres.slotEnd[a]; ++i) {
      const double xi = s.x[i], yi = s.y[i], zi = s.z[i], ri = spheres.r[i];
      const double ex = xi - cb.x(), ey = yi - cb.y(), ez = zi - cb.z();
      if (ex * ex + ey * ey + ez * ez > (ri + rb) * (ri + rb)) continue;  // clear of b
      bool hit = false;
      for (std::uint32_t j = spheres.slotBegin[b]; j < spheres.slotEnd[b]; ++j) {
        const double dx = xi - s.x[j], dy = yi - s.y[j], dz = zi - s.z[j];
        const double r = ri + spheres.r[j];
        hit |= dx * dx + dy * dy + dz * dz <= r * r;
      }
      if (hit) return true;
    }
    return false;
  }

  Hit check(const double* q, unsigned what) const {
    Scratch& s = scratch();
    s.resize(spheres, prims.boxes.size() + prims.cylinders.size() + prims.spheres.size());
    spheres.forward(q, s.frames.data());
    const std::size_t slots = spheres.slotLink.size();
    for (std::size_t k = 0; k < slots; ++k) {
      const Frame& f = s.frames[spheres.slotLink[k]];
      s.bound[k].noalias() = f.R * spheres.slotCenter[k];
      s.bound[k] += f.t;
      s.placed[k] = 0;
    }
    if (what & kScene) {
      for (std::size_t k = 0; k < slots; ++k) {
        std::size_t which = 0;
        if (slotHitsSet<0>(prims.boxes, k, s, &which) ||
            slotHitsSet<1>(prims.cylinders, k, s, &which) ||
            slotHitsSet<2>(prims.spheres, k, s, &which)) {
          return {true, false, k, which};
        }
      }
    }
    if (what & kSelf) {
      for (const auto& [a, b] : spheres.selfPairs) {
        if (slotsTouch(a, b, s)) return {true, true, a, b};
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

std::size_t CollisionChecker::selfPairCount() const { return impl_->spheres.selfPairs.size(); }

}  // namespace jitstar
