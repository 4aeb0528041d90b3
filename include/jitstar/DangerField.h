// Self-collision danger field (SCDF, paper Eq. 14-18 and Alg. 3): links of an arm as
// 3-D segments between consecutive joint origins; the risk of a configuration is a
// sum of kappa / d over pairs of links. It biases sampling (samples with a risk of at
// least lambda are rejected); it never replaces the real self-collision check.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

namespace ompl::base {
class State;
class StateSpace;
}  // namespace ompl::base

namespace jitstar {

class RobotModel;

/** A link as a segment between two points (world frame). */
struct Segment {
  Eigen::Vector3d a;
  Eigen::Vector3d b;
};

/** Closest points of two segments: distance and the parameters s on the first and t
 *  on the second (closest points a1 + s (b1 - a1) and a2 + t (b2 - a2), s, t in [0, 1]). */
struct SegmentClosestPoints {
  double distance{0.0};
  double s{0.0};
  double t{0.0};
};

/** The standard clamped closest-point method (minimise over the unit square, clamping
 *  one parameter and re-solving the other): exact for parallel, crossing, touching and
 *  zero-length segments. */
SegmentClosestPoints closestPoints(const Segment& first, const Segment& second);
double segmentDistance(const Segment& first, const Segment& second);

/** Parameters of the danger field. Defaults are calibrated on the Panda (see
 *  docs/planner.md, "Self-collision danger field"). */
struct DangerFieldParams {
  double kappaLinks{1.8e-3};  ///< kappa of the risk between links of one arm
  double kappaArms{4.5e-4};   ///< kappa of the risk between two arms (sum over all pairs)
  double lambda{0.018};       ///< a risk >= lambda rejects the configuration (paper)
  /** Joint origins closer than this to the previous kept origin are merged into it (m):
   *  zero-length links (the Panda's coincident joint 1/2 origins) and short offsets
   *  (its 0.0825 m and 0.088 m elbow and wrist offsets) are not links of their own.
   *  Across a short link, links i and i + 2 are always about its length apart, which
   *  would add a constant risk floor (about 29 kappa on the Panda). */
  double minLinkLength{0.1};
  /** Throws std::invalid_argument naming a non-positive or non-finite field. */
  void validate() const;
};

/** Links between consecutive points; a point closer than minLinkLength to the last kept
 *  point is skipped. Throws std::invalid_argument for a non-finite point. */
std::vector<Segment> linksFromOrigins(const std::vector<Eigen::Vector3d>& origins,
                                      double minLinkLength);
/** The same into `links` (cleared first; its capacity is reused). */
void linksFromOrigins(const Eigen::Vector3d* origins, std::size_t count, double minLinkLength,
                      std::vector<Segment>& links);

/** Risk between links of one arm: sum over i of kappa / d(link i, link i+2). */
double withinArmRisk(const std::vector<Segment>& links, double kappa);
/** Risk between two arms: sum over all link pairs of kappa / d. */
double betweenArmsRisk(const std::vector<Segment>& first, const std::vector<Segment>& second,
                       double kappa);

/** The largest risks of a configuration and the verdict. */
struct DangerAssessment {
  double maxWithinArm{0.0};    ///< largest within-arm risk over the arms
  double maxBetweenArms{0.0};  ///< largest risk over pairs of arms
  bool acceptable{true};       ///< both risks below lambda
};

/** Assesses a configuration given each arm's links. */
DangerAssessment assessDanger(const std::vector<std::vector<Segment>>& arms,
                              const DangerFieldParams& params);
/** Arm links from the robot's joint origins (base to flange) at q. */
std::vector<std::vector<Segment>> armLinks(const RobotModel& model, const Eigen::VectorXd& q,
                                           double minLinkLength);
DangerAssessment assessDanger(const RobotModel& model, const Eigen::VectorXd& q,
                              const DangerFieldParams& params);

/** How a field treats a robot's self-collision-free configurations. */
struct DangerFieldFit {
  DangerFieldParams params;     ///< the parameters to use
  double rejectedWithin{0.0};   ///< fraction rejected by the within-arm risk (with params)
  double rejectedBetween{0.0};  ///< fraction rejected by the between-arms risk (with params)
  bool refittedWithin{false};   ///< kappaLinks was replaced
  bool refittedBetween{false};  ///< kappaArms was replaced
  std::size_t freeSamples{0};   ///< configurations the fractions are over
};

/** Fits a field to a robot it was not calibrated on. The defaults come from the Panda
 *  (3.5 % of its collision-free configurations rejected within an arm, 1.7 % between
 *  two Pandas 0.8 m apart); on a robot with other proportions they can reject nearly
 *  everything (Baxter's arms, 0.44 m apart at the shoulders, always are "in danger"
 *  under the Panda's kappaArms). Draws `samples` uniform configurations (seeded), keeps
 *  those free of self-collision under the robot's sphere model, and where `params`
 *  reject more than `maxRejected` of them replaces that kappa by the one that rejects
 *  the Panda's fraction. The Panda keeps its calibration. */
DangerFieldFit fitDangerField(const RobotModel& model, const DangerFieldParams& params = {},
                              std::size_t samples = 2000, unsigned seed = 1,
                              double maxRejected = 0.10);

/** A sample filter for JITstar::setSampleFilter: true (keep) when the configuration's
 *  risks are below lambda. The state space must have model.dof() real coordinates. */
std::function<bool(const ompl::base::State*)> makeDangerFieldFilter(
    std::shared_ptr<const RobotModel> model, std::shared_ptr<const ompl::base::StateSpace> space,
    const DangerFieldParams& params = {});

}  // namespace jitstar
