// Spheres that cover a link's collision geometry (RobotGeometry.h), for the sphere-only
// collision checker: every point of the geometry's surface is inside one of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "jitstar/Robot.h"
#include "jitstar/RobotGeometry.h"

namespace jitstar {

/** The version of the covering algorithm; cached coverings of another version are not
 *  used. */
constexpr int kSpherizeAlgorithmVersion = 1;

struct SpherizeOptions {
  /** The most spheres a link's non-sphere geometry gets (at least 1). */
  std::size_t maxSpheresPerLink{kDefaultMaxSpheresPerLink};
  /** The over-approximation (metres) at which a link stops getting more spheres: each
   *  link gets the fewest spheres, up to maxSpheresPerLink, whose estimated
   *  over-approximation is at most this and at most relativeTolerance times the link's
   *  size (its bounding box's diagonal); short of that, the count whose covering is
   *  tightest (more spheres only when they are a millimetre tighter). */
  double tolerance{0.025};
  double relativeTolerance{0.2};
  /** Seeds the surface samples of the measurements (the covering is deterministic). */
  std::uint64_t seed{1};
  /** Computes the volume ratio (Monte-Carlo; the command's report). */
  bool measureVolume{false};
};

/** The covering of one link. */
struct SpherizedLink {
  std::string link;
  /** Link frame. The link's own <sphere>s first, as they are, then the covering. */
  std::vector<LinkSphere> spheres;
  std::size_t keptSpheres{0};  ///< the link's own spheres (at the front of `spheres`)
  /** The largest distance from the union's surface to the geometry's surface, estimated
   *  from points on the union's boundary and a dense sample of the surface (metres). */
  double overApproximation{0.0};
  /** The union's volume (Monte-Carlo) over the geometry's: the solid's volume when every
   *  mesh of the link is closed (boxes and cylinders are), else its convex hull's
   *  (volumeBasis "mesh" or "hull"); 0 and "" unless measureVolume. */
  double volumeRatio{0.0};
  std::string volumeBasis;
  std::size_t triangles{0};  ///< the surface pieces the covering assigns to spheres
};

/** Covers a link's geometry (all elements of one link): each sphere is the smallest ball
 *  around a cluster of surface pieces (triangles, split to at most 1/16 of the link's
 *  size; a cylinder's side as wedges that contain its arcs), and a ball holding a
 *  piece's corners holds the whole piece, so the whole surface is covered exactly, not
 *  only at samples (the clusterings, the choice and the centre refinement: docs/cli.md,
 *  "jitstar spherize"). An open or non-manifold mesh is covered as the surface it is. Spheres
 *  of the geometry are kept as they are. Deterministic for equal input and options. */
SpherizedLink spherizeLink(const std::vector<LinkGeometry>& linkGeometry,
                           const SpherizeOptions& options = {});

/** spherizeLink for each link of the geometry (loadCollisionGeometry's order). */
std::vector<SpherizedLink> spherize(const std::vector<LinkGeometry>& geometry,
                                    const SpherizeOptions& options = {});

/** The URDF text with the collision elements of each covered link that has no <sphere>
 *  replaced by the covering's spheres (<collision><origin xyz/><geometry><sphere
 *  radius/></geometry></collision>, at the place of its first replaced element, numbers
 *  to 17 digits); the rest of the document as it was (re-serialised). Loading the result
 *  gives the same collision spheres as loading the input with spherisation. */
std::string spherizedUrdf(const std::string& urdfText, const std::vector<SpherizedLink>& links);

/** Points spread evenly over the geometry's surface by area (link frame), with every mesh
 *  vertex; deterministic for a seed. For tests and measurements. */
std::vector<Eigen::Vector3d> sampleSurface(const std::vector<LinkGeometry>& linkGeometry,
                                           std::size_t count, std::uint64_t seed);

}  // namespace jitstar
