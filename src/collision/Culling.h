// Conservative bounds of the collision checker's pre-tests.
#pragma once

namespace jitstar::collision {

/** Every bound used only to cull candidates before an exact test (a primitive's bounding
 *  box, a slot's bounding sphere, the reach of a slot from its root link) is widened by
 *  this much, relatively and absolutely (padForCulling), so that rounding never culls a
 *  true contact. The exact tests are not padded: verdicts do not depend on it. */
constexpr double kCullPadding = 1e-9;

inline double padForCulling(double bound) { return bound * (1.0 + kCullPadding) + kCullPadding; }

}  // namespace jitstar::collision
