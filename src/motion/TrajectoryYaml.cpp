// A trajectory as a moveit_msgs/RobotTrajectory in YAML.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "jitstar/Trajectory.h"

namespace jitstar {

namespace {

/** The shortest text that reads back as the same double. */
std::string shortest(double v) {
  if (v == 0.0) return "0";
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

void list(std::ostream& os, const Eigen::MatrixXd& m, Eigen::Index row) {
  os << "[";
  for (Eigen::Index c = 0; c < m.cols(); ++c) os << (c ? ", " : "") << shortest(m(row, c));
  os << "]";
}

/** A YAML double-quoted string. */
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
      out += buffer;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

std::string trajectoryYaml(const Trajectory& t) {
  std::ostringstream os;
  os << "joint_trajectory:\n  joint_names: [";
  for (std::size_t i = 0; i < t.jointNames.size(); ++i) {
    os << (i ? ", " : "") << quoted(t.jointNames[i]);
  }
  os << "]\n  points:\n";
  for (std::size_t k = 0; k < t.time.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    // time_from_start in whole nanoseconds.
    const auto ns = static_cast<long long>(std::llround(t.time[k] * 1e9));
    os << "    - positions: ";
    list(os, t.positions, r);
    os << "\n      velocities: ";
    list(os, t.velocities, r);
    os << "\n      accelerations: ";
    list(os, t.accelerations, r);
    os << "\n      time_from_start: {sec: " << ns / 1000000000LL
       << ", nanosec: " << ns % 1000000000LL << "}\n";
  }
  if (t.time.empty()) os << "    []\n";
  return os.str();
}

}  // namespace jitstar
