// Kinematic robot models (URDF or DH tables): the state coordinates, forward kinematics,
// Jacobians and manipulability of one or more arms, and the collision spheres per link.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jitstar {

/** Thrown for a malformed or inconsistent robot description; what() names the fault. */
class RobotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Largest robot, SRDF, DH, scene or request file the loaders read (64 MiB; the real
 *  descriptions are below 1 MiB). Only regular files are read: a directory, device or FIFO
 *  is an error naming the file. */
constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t{64} << 20;

/** The largest joint limit a robot description may give, in magnitude (radians for a
 *  revolute joint, metres for a prismatic one): a limit that is not finite, beyond this
 *  bound, or a lower limit above the upper one is an error naming the joint. */
constexpr double kMaxJointLimit = 1e4;

/** The most spheres spherisation gives one link by default (SpherizeOptions). */
constexpr std::size_t kDefaultMaxSpheresPerLink = 8;

/** How RobotModel::fromUrdf treats collision geometry the sphere checker cannot check. */
struct UrdfLoadOptions {
  /** A link whose collision geometry is a mesh, box or cylinder and has no <sphere> is
   *  spherised (Spherize.h): spheres covering its surface become its collision model,
   *  cached in the user's cache folder (SphereCache: $JITSTAR_CACHE_DIR/spheres, else
   *  $XDG_CACHE_HOME/jitstar/spheres or ~/.cache/jitstar/spheres) by a hash of the
   *  geometry, so the next load reads them; warnings() names the links. With this set the
   *  link is kept without collision geometry instead, and a warning names it. A link
   *  with both spheres and other geometry keeps its spheres as its model either way, and
   *  a warning names its unchecked geometry. */
  bool allowUnspherized{false};
  /** Without an SRDF: the self-collision pairs to skip are found as MoveIt's Setup
   *  Assistant finds them, on the collision spheres (SelfCollisionPairs.h, its default
   *  options), and applied with the arm groups and a virtual joint from frame "world" as
   *  an SRDF would be (the SRDF `jitstar srdf` writes). The SRDF is cached in the user's
   *  cache folder ($JITSTAR_CACHE_DIR, else $XDG_CACHE_HOME/jitstar, else
   *  ~/.cache/jitstar; subfolder srdf/), named by a hash of the URDF, its sphere model and
   *  the options; a warning says that it was generated or read from the cache, and where,
   *  and another one when the cache cannot be written. */
  bool autoSelfCollisionPairs{false};
  /** Package folders for `package://` mesh names (GeometryOptions::packagePath). */
  std::vector<std::string> packagePath;
  /** The most spheres a spherised link gets (SpherizeOptions::maxSpheresPerLink). */
  std::size_t maxSpheresPerLink{kDefaultMaxSpheresPerLink};
  /** Reads and writes the sphere cache (off: every load spherises again). */
  bool sphereCache{true};
};

/** One arm: the kinematic chain from baseLink to tipLink (the end effector). */
struct ArmSpec {
  std::string baseLink;
  std::string tipLink;
};

/** A collision sphere fixed to a link, centre in the link frame. */
struct LinkSphere {
  Eigen::Vector3d center;
  double radius{0.0};
};

/** A kinematic tree: links joined by fixed, revolute, continuous or prismatic joints.
 *  The state coordinates are the movable joints of the arms, arm by arm in chain order;
 *  movable joints on no arm stay at a fixed value (0 unless set). Several robots (each
 *  with a base pose) can form one model and one state space. */
class RobotModel {
 public:
  enum class JointType { Fixed, Revolute, Prismatic };

  /** A link and the joint that attaches it to its parent (parent < own index). */
  struct Link {
    std::string name;
    std::string jointName;  ///< empty for a root link
    int parent{-1};         ///< -1: attached to the world at `origin`
    Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< joint frame in parent
    JointType type{JointType::Fixed};
    Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};  ///< unit, in the joint frame
    int coordinate{-1};             ///< index into q, -1 when not a state coordinate
    double fixedValue{0.0};         ///< joint value used when coordinate == -1
    double lower{0.0}, upper{0.0};  ///< joint limits (movable joints)
    double velocity{0.0};           ///< velocity limit (URDF <limit velocity>); 0: none
    /** A URDF <mimic> joint: never a state coordinate, its value is mimicMultiplier *
     *  (the value of joint mimicJoint) + mimicOffset. Empty: an ordinary joint. */
    std::string mimicJoint;
    double mimicMultiplier{1.0}, mimicOffset{0.0};
    std::vector<LinkSphere> spheres;
  };

  /** Loads a URDF (urdfdom) and optionally its SRDF (disabled collision pairs, virtual
   *  joint). arms empty: one arm per distinct chain of movable joints from the root to a
   *  leaf, ordered by first joint name; the tip is the last joint's child followed along
   *  single fixed children (Panda: panda_link0 -> panda_hand; Baxter: left_arm_mount ->
   *  left_gripper_base, then right). Collision spheres are the URDF's <sphere>s; every
   *  <collision> element must load (a sphere radius or origin that is not a finite number
   *  is an error naming the link, where urdfdom would only drop the element), and a link
   *  with only non-sphere collision geometry is spherised (see UrdfLoadOptions). SRDF
   *  <disable_collisions> pairs naming links the URDF lacks are skipped with a warning, and
   *  an SRDF that disables every pair of links with collision spheres warns that no self
   *  collisions are checked. Joint limits must be finite, within kMaxJointLimit, lower <=
   *  upper. A continuous joint is bounded to [-pi, pi] (a warning names it: a motion
   *  across +-pi goes the long way round). A <mimic> joint follows its master when the
   *  master is not planned (a finger held at its request value); a mimic of a planned
   *  joint is an error naming both. SRDF <group>s are kept for selectGroup. */
  static RobotModel fromUrdf(const std::string& urdfPath, const std::string& srdfPath = "",
                             std::vector<ArmSpec> arms = {}, const UrdfLoadOptions& options = {});
  /** A serial arm from a DH table in YAML or JSON:
   *  {convention: modified|standard, joints: [{a, d, alpha, theta?, type?, lower, upper,
   *  name?}], flange?: {a, d, alpha, theta}}. Joints revolute unless type: prismatic. */
  static RobotModel fromDh(const std::string& path);

  /** Presets from the shared data directory (sharedDataDirectory, DataFiles.h: env
   *  JITSTAR_DATA_DIR, else an installed jitstar's share/jitstar/data, else the build's
   *  ../shared/data): Panda (7 DOF), two Pandas facing each other `separation`
   *  apart along x (14 DOF, joint names prefixed left_/right_; groups left_panda_arm,
   *  right_panda_arm and dual_arm, both arms), Baxter (14 DOF). */
  static RobotModel panda();
  static RobotModel twoPandas(double separation = 0.8);
  static RobotModel baxter();
  /** The shared data directory the presets read. */
  static std::string dataDirectory();
  /** The preset names the CLI and benchmark specs accept: panda, baxter, two-pandas. */
  static const std::vector<std::string>& presetNames();
  static bool isPreset(const std::string& name);
  /** The preset of that name (two-pandas: twoPandas() at its default separation); throws
   *  RobotError listing the names for another. */
  static RobotModel preset(const std::string& name);

  /** Several models side by side, each with a base pose and a name prefix for its links
   *  and joints; one state space (coordinates of model 0 first). Disabled pairs and arms
   *  are kept per model; links of different models are all checked against each other. */
  static RobotModel combine(const std::vector<RobotModel>& models,
                            const std::vector<Eigen::Isometry3d>& basePoses,
                            const std::vector<std::string>& prefixes);

  std::size_t dof() const { return jointNames_.size(); }
  std::size_t numArms() const { return arms_.size(); }
  const std::string& name() const { return name_; }
  const std::vector<std::string>& jointNames() const { return jointNames_; }  ///< q order
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /** Velocity limits per coordinate (q order): the URDF's <limit velocity=...> as given
   *  (rad/s or m/s), 0 where the description gives none (DH tables). */
  Eigen::VectorXd velocityLimits() const;
  const ArmSpec& arm(std::size_t arm) const;
  /** Indices into q of the arm's joints, base to tip. */
  std::vector<std::size_t> armJoints(std::size_t arm) const;
  /** True when every coordinate is finite and within [lower, upper]. */
  bool withinLimits(const Eigen::VectorXd& q) const;

  Eigen::Isometry3d endEffectorPose(std::size_t arm, const Eigen::VectorXd& q) const;
  /** Geometric Jacobian of the arm's tip, world frame; rows: linear then angular
   *  velocity; columns: the arm's joints (armJoints order). */
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(std::size_t arm,
                                                    const Eigen::VectorXd& q) const;
  /** Smallest singular value of jacobian(arm, q) (JacobiSVD). */
  double sigmaMin(std::size_t arm, const Eigen::VectorXd& q) const;
  /** Points base -> flange in the world frame: the arm's base link origin, the origin of
   *  each arm joint in chain order, and the tip origin (numJoints + 2 points; consecutive
   *  points may coincide). Consecutive points bound the link segments. */
  std::vector<Eigen::Vector3d> armJointOrigins(std::size_t arm, const Eigen::VectorXd& q) const;

  // ---- Links and collision geometry ----
  const std::vector<Link>& links() const { return links_; }
  /** Index of a link by name; throws RobotError when unknown. */
  std::size_t linkIndex(const std::string& name) const;
  /** World poses of all links (links() order). */
  std::vector<Eigen::Isometry3d> linkPoses(const Eigen::VectorXd& q) const;
  void linkPoses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const;
  /** Link pairs (i < j) excluded from self-collision checks: joined by a joint (adjacent)
   *  or disabled in the SRDF. */
  const std::vector<std::pair<std::size_t, std::size_t>>& disabledCollisionPairs() const {
    return disabled_;
  }
  bool collisionDisabled(std::size_t a, std::size_t b) const;
  /** Sets the value of a joint that is not a state coordinate (e.g. a finger); the joints
   *  that mimic it follow. Returns false when the joint is fixed in the model; throws for
   *  unknown or state joints and for a mimic joint (its value follows its master). */
  bool setFixedJointValue(const std::string& jointName, double value);
  /** The SRDF groups (fromUrdf with an SRDF), by name. */
  std::vector<std::string> groupNames() const;
  /** Plans the joints of the SRDF group `group` only: its chains become the arms (a
   *  <chain>'s base and tip; <joint>s and <link>s: each run of consecutive movable joints
   *  from the parent link of its first joint to the child of its last, extended to the
   *  deepest listed link below it and along single fixed children; <group> members
   *  joined). The other joints keep fixed values (0 unless set). Throws RobotError for an
   *  unknown group (listing the groups) or a group that makes no arm. */
  void selectGroup(const std::string& group);
  /** True when the name is a joint of the model (state coordinate or not). */
  bool hasJoint(const std::string& jointName) const;

  /** Names of the model's world frame, the frame scene objects may be given in: the root
   *  links placed at the world origin (a URDF's root link, a DH table's `base`) and the
   *  parent frame of the SRDF's virtual joint (`world` for the Panda and Baxter SRDFs;
   *  its transform is taken as the identity, as in the MotionBenchMaker scenes). */
  const std::vector<std::string>& worldFrames() const { return worldFrames_; }
  bool isWorldFrame(const std::string& frame) const;
  /** What loading skipped or tolerated (unknown SRDF pairs, links allowed without
   *  collision spheres), one message each; callers show them to the user. */
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct ArmChain {
    ArmSpec spec;
    std::size_t tip{0};
    std::size_t base{0};
    std::vector<std::size_t> jointLinks;  ///< links whose joint is an arm joint, base->tip
    std::vector<std::size_t> path;        ///< links from the root to the tip, ascending
  };
  friend class RobotBuilder;
  friend class ArmKinematics;

  void checkState(const Eigen::VectorXd& q) const;
  /** Sets every mimic joint's value from its master's. */
  void followMimics();
  const ArmChain& chain(std::size_t arm) const;

  std::string name_;
  std::vector<Link> links_;
  std::vector<ArmChain> arms_;
  std::vector<std::string> jointNames_;
  Eigen::VectorXd lower_, upper_;
  std::vector<std::pair<std::size_t, std::size_t>> disabled_;
  std::vector<unsigned char> disabledMatrix_;  ///< links x links
  std::vector<std::string> worldFrames_;
  std::vector<std::string> warnings_;
  /** SRDF groups: the arms each makes, or why it makes none (an error message). */
  struct Group {
    std::vector<ArmSpec> arms;
    std::string error;
  };
  std::vector<std::pair<std::string, Group>> groups_;
  std::vector<std::pair<std::string, std::string>> namedDisabled_;  ///< SRDF pairs, by name
};

}  // namespace jitstar
