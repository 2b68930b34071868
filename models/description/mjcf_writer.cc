#include "models/description/mjcf_writer.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "models/description/shortest_decimal.h"

namespace testbed::models {
namespace {

constexpr double kDefaultRadius_m = 0.045;
constexpr double kDensity_kg_m3 = 2000.0;
constexpr double kCoincident_m = 1e-6;

std::string Number(double x) { return ShortestDecimal(x); }

std::string Triple(const Eigen::Vector3d& v) {
  return Number(v.x()) + " " + Number(v.y()) + " " + Number(v.z());
}

// pos="…" quat="…" (MuJoCo's w x y z) of X.
std::string Placement(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return "pos=\"" + Triple(X.translation()) + "\" quat=\"" + Number(q.w()) + " " + Number(q.x()) +
         " " + Number(q.y()) + " " + Number(q.z()) + "\"";
}

std::string CommentSafe(std::string line) {
  for (size_t at = line.find("--"); at != std::string::npos; at = line.find("--", at)) {
    line.replace(at, 2, "- -");
  }
  return line;
}

double CapsuleVolume(double r, double length) {
  return std::numbers::pi * r * r * length + 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

void Check(const RobotDescription& robot) {
  const auto n = static_cast<size_t>(robot.num_joints());
  if (robot.base_body.empty() || robot.flange_site.empty() || robot.link_bodies.size() != n ||
      robot.joint_names.size() != n || robot.actuator_names.size() != n) {
    throw std::invalid_argument("FormatMjcf: robot '" + robot.name +
                                "' needs base_body, flange_site and one link body, joint and "
                                "actuator name per joint");
  }
  if (!robot.reflector_positions_m.empty() &&
      robot.reflector_positions_m.size() != robot.reflector_sites.size()) {
    throw std::invalid_argument("FormatMjcf: robot '" + robot.name + "' gives " +
                                std::to_string(robot.reflector_positions_m.size()) +
                                " reflector positions for " +
                                std::to_string(robot.reflector_sites.size()) + " reflector sites");
  }
}

}  // namespace

double GeneratedLinkRadius(const RobotDescription& robot) {
  return robot.link_radius_m > 0.0 ? robot.link_radius_m : kDefaultRadius_m;
}

std::string FormatMjcf(const RobotDescription& robot, const MjcfWriteOptions& options) {
  Check(robot);
  const KinematicChain& chain = robot.chain;
  const int n = chain.num_joints();
  const double r = GeneratedLinkRadius(robot);
  const std::string& cls = robot.name;

  // Each link's frame (the joint frame after its rotation) to the next
  // joint's origin, or to the flange for the last link.
  std::vector<Eigen::Isometry3d> to_next(static_cast<size_t>(n));
  double reach = 0.0;
  for (int i = 0; i < n; ++i) {
    to_next[static_cast<size_t>(i)] =
        i + 1 < n ? chain.after_joint(i) * chain.before_joint(i + 1) *
                        Eigen::AngleAxisd(chain.theta_offset(i + 1), Eigen::Vector3d::UnitZ())
                  : chain.after_joint(i) * chain.X_NT();
    reach += to_next[static_cast<size_t>(i)].translation().norm();
  }
  reach += (chain.X_WB() * chain.before_joint(0)).translation().norm();

  std::string out;
  if (!options.header_comments.empty()) {
    out += "<!--\n";
    for (const std::string& line : options.header_comments) out += "  " + CommentSafe(line) + "\n";
    out += "-->\n";
  }
  out += "<mujoco model=\"" + robot.name + "\">\n";
  out += "  <compiler angle=\"radian\"/>\n";
  out += "  <option timestep=\"0.001\" integrator=\"implicit\" gravity=\"0 0 -9.81\"/>\n";
  out += "  <visual>\n    <global offwidth=\"1920\" offheight=\"1080\"/>\n  </visual>\n";
  out += "  <default>\n";
  out +=
      "    <!-- The project's contact convention: world geoms contype=1 conaffinity=3, robot\n"
      "         geoms contype=2 conaffinity=1 (robot-robot contacts off; the planner checks "
      "them). -->\n";
  out += "    <geom contype=\"1\" conaffinity=\"3\"/>\n";
  out += "    <default class=\"" + cls + "\">\n";
  out +=
      "      <joint type=\"hinge\" axis=\"0 0 1\" limited=\"true\" damping=\"1\" "
      "armature=\"0.1\"/>\n";
  out +=
      "      <geom type=\"capsule\" contype=\"2\" conaffinity=\"1\" condim=\"3\" "
      "rgba=\"0.74 0.78 0.86 1\"/>\n";
  out += "      <site type=\"sphere\" size=\"0.0075\" rgba=\"0.85 0.85 0.2 1\"/>\n";
  out += "    </default>\n";
  out += "  </default>\n";
  out += "  <worldbody>\n";
  // The floor a plate's height below the base, so that the first link's
  // capsule (which may start at the base's origin) clears it.
  const double plate = r + 0.01;
  out += "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " + Number(-plate) +
         "\" size=\"3 3 0.05\" rgba=\"0.30 0.33 0.36 1\"/>\n";
  out +=
      "    <light name=\"key_light\" directional=\"true\" pos=\"2 -1 4\" dir=\"-0.4 0.2 -1\"/>\n";
  // The camera: 2.5 reaches away, 25° up, looking at the middle of the reach.
  const Eigen::Vector3d target(0.0, 0.0, 0.4 * reach);
  const double az = -60.0 * std::numbers::pi / 180.0, el = 25.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d eye =
      target +
      2.5 * reach *
          Eigen::Vector3d(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  const Eigen::Vector3d forward = (target - eye).normalized();
  const Eigen::Vector3d x_axis = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y_axis = (-forward).cross(x_axis);
  out += "    <camera name=\"" + robot.name + "_view\" mode=\"fixed\" pos=\"" + Triple(eye) +
         "\" xyaxes=\"" + Triple(x_axis) + " " + Triple(y_axis) + "\" fovy=\"45\"/>\n";
  out += "    <body name=\"" + robot.base_body + "\" pos=\"0 0 0\">\n";
  const Eigen::Vector3d first = (chain.X_WB() * chain.before_joint(0)).translation();
  // The base: a cylinder from the floor to the first joint (at least 2 r).
  const double base_top = std::max(first.z(), 2.0 * r);
  const double base_height = base_top + plate;
  out += "      <geom class=\"" + cls + "\" type=\"cylinder\" size=\"" + Number(1.5 * r) + " " +
         Number(0.5 * base_height) + "\" pos=\"0 0 " + Number(0.5 * base_top - 0.5 * plate) +
         "\" mass=\"" + Number(kDensity_kg_m3 * std::numbers::pi * 2.25 * r * r * base_height) +
         "\"/>\n";
  std::string indent = "      ";
  Eigen::Isometry3d pending = chain.X_WB();  // parent frame → this joint's frame
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const Eigen::Isometry3d joint_frame =
        pending * chain.before_joint(i) *
        Eigen::AngleAxisd(chain.theta_offset(i), Eigen::Vector3d::UnitZ());
    out += indent + "<body name=\"" + robot.link_bodies[k] + "\" " + Placement(joint_frame) + ">\n";
    indent += "  ";
    out += indent + "<joint name=\"" + robot.joint_names[k] + "\" class=\"" + cls + "\" range=\"" +
           Number(robot.q_min_rad[i]) + " " + Number(robot.q_max_rad[i]) + "\"/>\n";
    const Eigen::Vector3d end = to_next[k].translation();
    const double length = end.norm();
    const double mass = robot.link_masses_kg.size() == n
                            ? robot.link_masses_kg[i]
                            : kDensity_kg_m3 * CapsuleVolume(r, length);
    if (length > kCoincident_m) {
      out += indent + "<geom class=\"" + cls + "\" fromto=\"0 0 0 " + Triple(end) + "\" size=\"" +
             Number(r) + "\" mass=\"" + Number(mass) + "\"/>\n";
    } else {
      out += indent + "<geom class=\"" + cls + "\" type=\"sphere\" size=\"" + Number(r) +
             "\" mass=\"" + Number(mass) + "\"/>\n";
    }
    pending = chain.after_joint(i);
  }
  // The flange (tool frame) and the reflectors in the last link.
  const Eigen::Isometry3d flange = pending * chain.X_NT();
  out += indent + "<site name=\"" + robot.flange_site + "\" " + Placement(flange) +
         " type=\"sphere\" size=\"0.008\" rgba=\"0.9 0.1 0.1 0.6\" group=\"3\"/>\n";
  for (size_t k = 0; k < robot.reflector_positions_m.size(); ++k) {
    out += indent + "<site name=\"" + robot.reflector_sites[k] + "\" class=\"" + cls + "\" pos=\"" +
           Triple(flange * robot.reflector_positions_m[k]) + "\"/>\n";
  }
  for (int i = n - 1; i >= 0; --i) {
    indent.resize(indent.size() - 2);
    out += indent + "</body>\n";
  }
  out += "    </body>\n";
  out += "  </worldbody>\n";
  out += "  <actuator>\n";
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    out += "    <motor name=\"" + robot.actuator_names[k] + "\" joint=\"" + robot.joint_names[k] +
           "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"" + Number(-robot.tau_max_Nm[i]) + " " +
           Number(robot.tau_max_Nm[i]) + "\"/>\n";
  }
  out += "  </actuator>\n";
  out += "</mujoco>\n";
  return out;
}

}  // namespace testbed::models
