#include "models/description/robot_file_writer.h"

#include <cctype>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "models/description/shortest_decimal.h"

namespace testbed::models {
namespace {

std::string Number(double x) { return ShortestDecimal(x); }

std::string List(const Eigen::VectorXd& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) out += (i ? ", " : "") + Number(v[i]);
  return out + "]";
}

// A name as YAML reads it back: plain where it can be (every bundled name),
// double-quoted otherwise. A description's names are element names
// (element_names.h): printable ASCII, no quotes, but YAML's flow and comment
// characters ([ ] { } , # : …) are allowed, and plain they would change the
// document's structure.
std::string Scalar(const std::string& name) {
  static const char* const kWords[] = {"null",  "Null",  "NULL", "true", "True", "TRUE", "false",
                                       "False", "FALSE", "yes",  "Yes",  "YES",  "no",   "No",
                                       "NO",    "on",    "On",   "ON",   "off",  "Off",  "OFF",
                                       "y",     "Y",     "n",    "N"};
  bool plain =
      !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  for (const char c : name) {
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                      c == '.' || c == '/');
  }
  for (const char* word : kWords) plain = plain && name != word;
  if (plain) return name;
  std::string quoted = "\"";
  for (const char c : name) {
    if (c == '\\' || c == '"') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string Names(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + Scalar(names[i]);
  return out + "]";
}

double Wrap(double angle) {
  return angle > std::numbers::pi     ? angle - 2 * std::numbers::pi
         : angle <= -std::numbers::pi ? angle + 2 * std::numbers::pi
                                      : angle;
}

// Eigen's roll lies in [0, π]; of the two equivalent solutions
// (r, p, y) and (r − π, π − p, y − π) the smaller one reads better
// (−90° rather than 90°, 180°, 180°).
Eigen::Vector3d ReadableRpy(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d a = R.eulerAngles(0, 1, 2);
  const Eigen::Vector3d b(Wrap(a.x() - std::numbers::pi), Wrap(std::numbers::pi - a.y()),
                          Wrap(a.z() - std::numbers::pi));
  return b.lpNorm<1>() < a.lpNorm<1>() ? b : a;
}

// {position_m, rpy_rad} with rpy the angles of R = Rx(r)·Ry(p)·Rz(y), the
// order ReadPose (PoseFromXyzRpy) applies them in.
std::string Pose(const Eigen::Isometry3d& X) {
  const Eigen::Vector3d p = X.translation();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  // An exact pure translation stays one (the reader then builds no rotation).
  if (X.linear() != Eigen::Matrix3d::Identity()) rpy = ReadableRpy(X.linear());
  return "{position_m: " + List(p) + ", rpy_rad: " + List(rpy) + "}";
}

std::string TableRow(const JointGeometry& j) {
  std::string c;
  switch (j.convention) {
    case JointConvention::kDenavitHartenberg:
      c = "dh";
      break;
    case JointConvention::kModifiedDenavitHartenberg:
      c = "mdh";
      break;
    case JointConvention::kHayati:
      c = "hayati";
      break;
  }
  std::string row = "{convention: " + c + ", a_m: " + Number(j.a_m) +
                    ", alpha_rad: " + Number(j.alpha_rad) + ", d_m: " + Number(j.d_m) +
                    ", theta_rad: " + Number(j.theta_offset_rad);
  if (j.convention == JointConvention::kHayati) row += ", beta_rad: " + Number(j.beta_rad);
  return row + "}";
}

std::string Kinematics(const KinematicChain& chain) {
  std::string out = "kinematics:\n  joints:\n";
  const bool table = !chain.joints().empty();
  for (int i = 0; i < chain.num_joints(); ++i) {
    out += "    - ";
    if (table) {
      out += TableRow(chain.joints()[static_cast<size_t>(i)]);
    } else {
      out += "{convention: transforms, before: " + Pose(chain.before_joint(i)) +
             ", after: " + Pose(chain.after_joint(i)) +
             ", theta_rad: " + Number(chain.theta_offset(i)) + "}";
    }
    out += "\n";
  }
  out += "  base: " + Pose(chain.X_WB()) + "\n";
  out += "  tool: " + Pose(chain.X_NT()) + "\n";
  return out;
}

}  // namespace

std::string FormatRobotDescription(const RobotDescription& r,
                                   const RobotFileWriteOptions& options) {
  std::string out;
  for (const std::string& line : options.header_comments) out += "# " + line + "\n";
  out += "name: " + Scalar(r.name) + "\n\n";
  out += Kinematics(r.chain) + "\n";
  out += "limits:\n";
  out += "  q_min_rad: " + List(r.q_min_rad) + "\n";
  out += "  q_max_rad: " + List(r.q_max_rad) + "\n";
  out += "  dq_max_rad_s: " + List(r.dq_max_rad_s) + "\n";
  out += "  ddq_max_rad_s2: " + List(r.ddq_max_rad_s2) + "\n";
  out += "  tau_max_Nm: " + List(r.tau_max_Nm) + "\n\n";
  out += "home_rad: " + List(r.q_home_rad) + "\n\n";
  out += "servo:\n";
  out += "  kp_Nm_per_rad: " + List(r.kp_Nm_per_rad) + "\n";
  out += "  kd_Nms_per_rad: " + List(r.kd_Nms_per_rad) + "\n\n";
  out += "mjcf:\n";
  if (!r.model_files.empty()) out += "  model_files: " + Names(r.model_files) + "\n";
  out += "  base_body: " + Scalar(r.base_body) + "\n";
  out += "  flange_site: " + Scalar(r.flange_site) + "\n";
  out += "  link_bodies: " + Names(r.link_bodies) + "\n";
  out += "  joints: " + Names(r.joint_names) + "\n";
  out += "  actuators: " + Names(r.actuator_names) + "\n";
  if (!r.reflector_sites.empty()) out += "  reflector_sites: " + Names(r.reflector_sites) + "\n";
  if (!r.reflector_positions_m.empty()) {
    out += "  reflector_positions_m: [";
    for (size_t k = 0; k < r.reflector_positions_m.size(); ++k) {
      out += (k ? ", " : "") + List(r.reflector_positions_m[k]);
    }
    out += "]\n";
  }
  if (r.link_radius_m > 0.0) out += "  link_radius_m: " + Number(r.link_radius_m) + "\n";
  if (r.link_masses_kg.size() > 0) out += "  link_masses_kg: " + List(r.link_masses_kg) + "\n";
  if (!r.controller_angles.empty()) {
    out += "\ncontroller_angles:\n";
    for (const auto& [name, c] : r.controller_angles) {
      out += "  " + Scalar(name) + ":\n";
      out += "    sign: " + List(c.sign) + "\n";
      out += "    offset_rad: " + List(c.offset_rad) + "\n";
    }
  }
  return out;
}

}  // namespace testbed::models
