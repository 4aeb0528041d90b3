// A motion validator that proves motions free instead of checking their states at a
// resolution. The planner core knows only this interface; the robot layer's
// RobotMotionValidator implements it (certified mode).
#pragma once

namespace jitstar {

class CertifyingMotionValidator {
 public:
  virtual ~CertifyingMotionValidator() = default;
  /** True when checkMotion proves each straight motion free, between its states too.
   *  JIT* then accepts an edge, a goal connection or a shortcut only through
   *  checkMotion (its sparse state checks still reject early); false: it checks the
   *  states at the space's resolution itself, as without this interface. */
  virtual bool certifiesMotions() const = 0;
};

}  // namespace jitstar
