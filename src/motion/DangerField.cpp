// Self-collision danger field on link segments (paper Eq. 17, Alg. 3).
#include "jitstar/DangerField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace jitstar {

namespace {
/** kappa / d, infinite for touching links. */
double term(double kappa, double distance) {
  return distance > 0.0 ? kappa / distance : std::numeric_limits<double>::infinity();
}

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("danger field: ") + name +
                                " must be positive and finite, got " + std::to_string(value));
}
}  // namespace

void DangerFieldParams::validate() const {
  requirePositive(kappaLinks, "kappa_links");
  requirePositive(kappaArms, "kappa_arms");
  requirePositive(lambda, "lambda");
  if (!(minLinkLength >= 0.0) || !std::isfinite(minLinkLength))
    throw std::invalid_argument("danger field: min link length must be >= 0 and finite");
}

std::vector<Segment> linksFromOrigins(const std::vector<Eigen::Vector3d>& origins,
                                      double minLinkLength) {
  std::vector<Segment> links;
  linksFromOrigins(origins.data(), origins.size(), minLinkLength, links);
  return links;
}

void linksFromOrigins(const Eigen::Vector3d* origins, std::size_t count, double minLinkLength,
                      std::vector<Segment>& links) {
  links.clear();
  if (count == 0) return;
  Eigen::Vector3d last = origins[0];
  for (std::size_t i = 1; i < count; ++i) {
    if (!origins[i].allFinite())
      throw std::invalid_argument("danger field: joint origin " + std::to_string(i) +
                                  " is not finite");
    if ((origins[i] - last).norm() <= minLinkLength) continue;
    links.push_back({last, origins[i]});
    last = origins[i];
  }
}

double withinArmRisk(const std::vector<Segment>& links, double kappa) {
  double risk = 0.0;
  for (std::size_t i = 0; i + 2 < links.size(); ++i)
    risk += term(kappa, segmentDistance(links[i], links[i + 2]));
  return risk;
}

double betweenArmsRisk(const std::vector<Segment>& first, const std::vector<Segment>& second,
                       double kappa) {
  double risk = 0.0;
  for (const auto& a : first)
    for (const auto& b : second) risk += term(kappa, segmentDistance(a, b));
  return risk;
}

DangerAssessment assessDanger(const std::vector<std::vector<Segment>>& arms,
                              const DangerFieldParams& params) {
  DangerAssessment result;
  for (const auto& links : arms)
    result.maxWithinArm = std::max(result.maxWithinArm, withinArmRisk(links, params.kappaLinks));
  for (std::size_t i = 0; i < arms.size(); ++i)
    for (std::size_t j = i + 1; j < arms.size(); ++j)
      result.maxBetweenArms =
          std::max(result.maxBetweenArms, betweenArmsRisk(arms[i], arms[j], params.kappaArms));
  result.acceptable = result.maxWithinArm < params.lambda && result.maxBetweenArms < params.lambda;
  return result;
}

}  // namespace jitstar
