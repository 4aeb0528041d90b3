// The collision kernels, each written once for every data type of the vector interface
// (Vector.h): the scalar checker runs them on double, the lane checker on LaneDouble, the
// AVX2 float filter on __m256. The primitive tests (a point's squared distance to a box, a
// cylinder or a sphere centre; a sphere touching a primitive; two spheres touching) and
// the forward kinematics (a frame from its parent and a joint's constant offset, the
// joint's rotation about z or translation, points placed in the world).
//
// Like Vector.h, this header includes nothing with code of its own, so that the AVX2 unit
// can include it (see there).
#pragma once

#include <cstddef>
#include <cstdint>

#include "collision/Vector.h"

namespace jitstar::collision {

/** Primitive type tags: the template argument of the distance kernels and the `type` of a
 *  Candidate (index into Primitives::sets()). */
enum PrimitiveType : std::uint32_t { kBox = 0, kCylinder = 1, kSphere = 2 };
constexpr std::uint32_t kPrimitiveTypes = 3;

/** Squared distance from a point (in the primitive's frame) to a box of half sides. */
template <class T>
inline T boxDistanceSq(T x, T y, T z, T hx, T hy, T hz) {
  using V = VectorOps<T>;
  const T dx = V::max(V::abs(x) - hx, V::zero());
  const T dy = V::max(V::abs(y) - hy, V::zero());
  const T dz = V::max(V::abs(z) - hz, V::zero());
  return V::dot3(dx, dx, dy, dy, dz, dz);
}

/** Squared distance from a point (cylinder frame, axis z) to a solid cylinder. */
template <class T>
inline T cylinderDistanceSq(T x, T y, T z, T halfHeight, T radius) {
  using V = VectorOps<T>;
  const T radial = V::max(V::sqrt(V::dot2(x, x, y, y)) - radius, V::zero());
  const T axial = V::max(V::abs(z) - halfHeight, V::zero());
  return V::dot2(radial, radial, axial, axial);
}

/** Squared length of (dx, dy, dz): the squared distance of two points. */
template <class T>
inline T lengthSq(T dx, T dy, T dz) {
  return VectorOps<T>::dot3(dx, dx, dy, dy, dz, dz);
}

/** Squared distance of a world point to primitive k of a set, by PrimitiveType. The set is
 *  a PrimitiveSet or its float copy (FloatPrimitives): arrays r00..r22 (inverse rotation,
 *  row-major), px, py, pz (centre) and a, b, c (box: half sides; cylinder: half height,
 *  radius; sphere: radius, not used here). */
template <std::uint32_t Type, class T, class Set>
inline T primitiveDistanceSq(const Set& s, std::size_t k, T x, T y, T z) {
  using V = VectorOps<T>;
  const T dx = x - V::broadcast(s.px[k]), dy = y - V::broadcast(s.py[k]),
          dz = z - V::broadcast(s.pz[k]);
  if (Type == kSphere) return lengthSq(dx, dy, dz);
  const T lx =
      V::dot3(V::broadcast(s.r00[k]), dx, V::broadcast(s.r01[k]), dy, V::broadcast(s.r02[k]), dz);
  const T ly =
      V::dot3(V::broadcast(s.r10[k]), dx, V::broadcast(s.r11[k]), dy, V::broadcast(s.r12[k]), dz);
  const T lz =
      V::dot3(V::broadcast(s.r20[k]), dx, V::broadcast(s.r21[k]), dy, V::broadcast(s.r22[k]), dz);
  if (Type == kBox) {
    return boxDistanceSq(lx, ly, lz, V::broadcast(s.a[k]), V::broadcast(s.b[k]),
                         V::broadcast(s.c[k]));
  }
  return cylinderDistanceSq(lx, ly, lz, V::broadcast(s.a[k]), V::broadcast(s.b[k]));
}

/** Sphere (x, y, z, r) touches primitive k: distance <= r (for spheres, centre distance
 *  <= r + radius). For the float filter: not certainly apart (Vector.h, atMost). */
template <std::uint32_t Type, class T, class Set>
inline typename VectorOps<T>::Mask touches(const Set& s, std::size_t k, T x, T y, T z, T r) {
  using V = VectorOps<T>;
  const T d2 = primitiveDistanceSq<Type>(s, k, x, y, z);
  const T rr = Type == kSphere ? r + V::broadcast(s.a[k]) : r;
  return V::atMost(d2, rr * rr);
}

/** Spheres with centres a and b touch when the centre distance is at most r (the sum of
 *  their radii): the self check's test. */
template <class T>
inline typename VectorOps<T>::Mask spheresTouch(T ax, T ay, T az, T bx, T by, T bz, T r) {
  return VectorOps<T>::atMost(lengthSq(ax - bx, ay - by, az - bz), r * r);
}

/** A point certainly outside the box of centre (cx, cy, cz) and half extents (ex, ey, ez)
 *  on some axis: the bounding-box pre-test (NaN is never outside). */
template <class T>
inline typename VectorOps<T>::Mask outsideBox(T x, T y, T z, T cx, T cy, T cz, T ex, T ey, T ez) {
  using V = VectorOps<T>;
  return V::either(V::either(V::above(V::abs(x - cx), ex), V::above(V::abs(y - cy), ey)),
                   V::above(V::abs(z - cz), ez));
}

// Forward kinematics. A frame type F has `Value` (the data type), rot(i, j) (rotation,
// row i, column j) and pos(i) (translation), each readable and writable.

/** f = p * (R0, t0): a joint's frame before its motion, R0 row-major. */
template <class F, class S>
inline void composeFrame(const F& p, const S* R0, const S* t0, F& f) {
  using T = typename F::Value;
  using V = VectorOps<T>;
  const T a0 = V::broadcast(R0[0]), a1 = V::broadcast(R0[1]), a2 = V::broadcast(R0[2]);
  const T a3 = V::broadcast(R0[3]), a4 = V::broadcast(R0[4]), a5 = V::broadcast(R0[5]);
  const T a6 = V::broadcast(R0[6]), a7 = V::broadcast(R0[7]), a8 = V::broadcast(R0[8]);
  const T tx = V::broadcast(t0[0]), ty = V::broadcast(t0[1]), tz = V::broadcast(t0[2]);
  for (int i = 0; i < 3; ++i) {
    const T p0 = p.rot(i, 0), p1 = p.rot(i, 1), p2 = p.rot(i, 2);
    f.rot(i, 0) = V::dot3(p0, a0, p1, a3, p2, a6);
    f.rot(i, 1) = V::dot3(p0, a1, p1, a4, p2, a7);
    f.rot(i, 2) = V::dot3(p0, a2, p1, a5, p2, a8);
    f.pos(i) = V::dot3Add(p0, tx, p1, ty, p2, tz, p.pos(i));
  }
}

/** A revolute joint's motion: the frame turned about its own z axis by the angle of sine
 *  s and cosine c (its first two columns mixed). */
template <class F>
inline void rotateAboutZ(F& f, typename F::Value s, typename F::Value c) {
  using V = VectorOps<typename F::Value>;
  for (int i = 0; i < 3; ++i) {
    const typename F::Value c0 = f.rot(i, 0), c1 = f.rot(i, 1);
    f.rot(i, 0) = V::dot2(c, c0, s, c1);
    f.rot(i, 1) = V::diff2(c, c1, s, c0);
  }
}

/** A prismatic joint's motion: the frame moved by v along `axis` (in its coordinates). */
template <class F, class S>
inline void translateAlong(F& f, typename F::Value v, const S* axis) {
  using T = typename F::Value;
  using V = VectorOps<T>;
  const T ax = v * V::broadcast(axis[0]), ay = v * V::broadcast(axis[1]),
          az = v * V::broadcast(axis[2]);
  for (int i = 0; i < 3; ++i) {
    f.pos(i) = V::dot3Add(f.rot(i, 0), ax, f.rot(i, 1), ay, f.rot(i, 2), az, f.pos(i));
  }
}

/** The world position of the point (lx, ly, lz) of frame f. */
template <class F, class S>
inline void placePoint(const F& f, S lx, S ly, S lz, typename F::Value& x, typename F::Value& y,
                       typename F::Value& z) {
  using T = typename F::Value;
  using V = VectorOps<T>;
  const T px = V::broadcast(lx), py = V::broadcast(ly), pz = V::broadcast(lz);
  x = V::dot3Add(f.rot(0, 0), px, f.rot(0, 1), py, f.rot(0, 2), pz, f.pos(0));
  y = V::dot3Add(f.rot(1, 0), px, f.rot(1, 1), py, f.rot(1, 2), pz, f.pos(1));
  z = V::dot3Add(f.rot(2, 0), px, f.rot(2, 1), py, f.rot(2, 2), pz, f.pos(2));
}

/** Frames 1..n of a chain of joints: frame k + 1 = frames[steps[k].parent] * (R0, t0) *
 *  the joint's motion. frames[0] is not written. A step has parent, prismatic and its
 *  constants; `joint` gives them and the joint values: joint.rotation(step) and
 *  joint.offset(step) (R0 row-major, t0), joint.axis(step), joint.value(k) (a prismatic
 *  joint's coordinate) and joint.sinCos(k, s, c) (a revolute joint's). */
template <class F, class Step, class Joint>
inline void forwardChain(const Step* steps, std::size_t n, F* frames, Joint& joint) {
  for (std::size_t k = 0; k < n; ++k) {
    const Step& st = steps[k];
    F& f = frames[k + 1];
    composeFrame(frames[st.parent], joint.rotation(st), joint.offset(st), f);
    if (st.prismatic) {
      translateAlong(f, joint.value(k), joint.axis(st));
    } else {
      typename F::Value s, c;
      joint.sinCos(k, s, c);
      rotateAboutZ(f, s, c);
    }
  }
}

}  // namespace jitstar::collision
