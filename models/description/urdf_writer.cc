#include "models/description/urdf_writer.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "models/description/shortest_decimal.h"

namespace testbed::models {
namespace {

std::string Number(double x) { return ShortestDecimal(x); }

std::string Triple(const Eigen::Vector3d& v) {
  return Number(v.x()) + " " + Number(v.y()) + " " + Number(v.z());
}

// URDF's rpy: R = Rz(yaw)·Ry(pitch)·Rx(roll), fixed axes x, y, z.
Eigen::Vector3d UrdfRpy(const Eigen::Matrix3d& R) {
  if (R == Eigen::Matrix3d::Identity()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
  return {ypr[2], ypr[1], ypr[0]};
}

std::string Origin(const Eigen::Isometry3d& X) {
  return "<origin xyz=\"" + Triple(X.translation()) + "\" rpy=\"" + Triple(UrdfRpy(X.linear())) +
         "\"/>";
}

// "--" may not appear inside an XML comment.
std::string CommentSafe(std::string line) {
  for (size_t at = line.find("--"); at != std::string::npos; at = line.find("--", at)) {
    line.replace(at, 2, "- -");
  }
  return line;
}

void CheckNames(const RobotDescription& robot) {
  const auto n = static_cast<size_t>(robot.num_joints());
  if (robot.base_body.empty() || robot.link_bodies.size() != n || robot.joint_names.size() != n) {
    throw std::invalid_argument("FormatUrdf: robot '" + robot.name +
                                "' needs base_body and one link body and joint name per joint");
  }
}

}  // namespace

std::string UrdfFlangeLink(const RobotDescription& robot) { return robot.name + "_flange"; }

std::string FormatUrdf(const RobotDescription& robot, const UrdfWriteOptions& options) {
  CheckNames(robot);
  const KinematicChain& chain = robot.chain;
  const int n = chain.num_joints();
  std::string out = "<?xml version=\"1.0\"?>\n";
  if (!options.header_comments.empty()) {
    out += "<!--\n";
    for (const std::string& line : options.header_comments) out += "  " + CommentSafe(line) + "\n";
    out += "-->\n";
  }
  out += "<robot name=\"" + robot.name + "\">\n";
  out +=
      "  <!-- For MuJoCo's URDF compiler: links without inertias (kinematics only) and the\n"
      "       flange kept as a body. Other readers ignore this element. -->\n"
      "  <mujoco>\n"
      "    <compiler boundmass=\"1e-6\" boundinertia=\"1e-9\" fusestatic=\"false\" "
      "discardvisual=\"false\"/>\n"
      "  </mujoco>\n";
  out += "  <link name=\"" + robot.base_body + "\"/>\n";
  std::string parent = robot.base_body;
  Eigen::Isometry3d pending = chain.X_WB();  // from the parent link to the next joint
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const Eigen::Isometry3d origin =
        pending * chain.before_joint(i) *
        Eigen::AngleAxisd(chain.theta_offset(i), Eigen::Vector3d::UnitZ());
    out += "  <link name=\"" + robot.link_bodies[k] + "\"/>\n";
    out += "  <joint name=\"" + robot.joint_names[k] + "\" type=\"revolute\">\n";
    out += "    <parent link=\"" + parent + "\"/>\n";
    out += "    <child link=\"" + robot.link_bodies[k] + "\"/>\n";
    out += "    " + Origin(origin) + "\n";
    out += "    <axis xyz=\"0 0 1\"/>\n";
    out += "    <limit lower=\"" + Number(robot.q_min_rad[i]) + "\" upper=\"" +
           Number(robot.q_max_rad[i]) + "\" velocity=\"" + Number(robot.dq_max_rad_s[i]) +
           "\" effort=\"" + Number(robot.tau_max_Nm[i]) + "\"/>\n";
    out += "  </joint>\n";
    parent = robot.link_bodies[k];
    pending = chain.after_joint(i);
  }
  const std::string flange = UrdfFlangeLink(robot);
  out += "  <link name=\"" + flange + "\"/>\n";
  out += "  <joint name=\"" + flange + "_joint\" type=\"fixed\">\n";
  out += "    <parent link=\"" + parent + "\"/>\n";
  out += "    <child link=\"" + flange + "\"/>\n";
  out += "    " + Origin(pending * chain.X_NT()) + "\n";
  out += "  </joint>\n";
  out += "</robot>\n";
  return out;
}

}  // namespace testbed::models
