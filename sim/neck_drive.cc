#include "sim/neck_drive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mujoco_adapter/mujoco_pose.h"

namespace testbed::sim {
namespace {

bool FinitePositive(double x) { return std::isfinite(x) && x > 0.0; }
bool FiniteNonNegative(double x) { return std::isfinite(x) && x >= 0.0; }

// The drive's wrench is explicit (held over a step, outside MuJoCo's implicit
// damping), so its spring and damper see MuJoCo's semi-implicit Euler, stable
// for h·ω < 2 (spring) and h·c/m < 2 (damper); a quarter of those limits
// also keeps the discrete response close to the continuous one.
constexpr double kMaxStepTimesRate = 0.5;

void CheckStable(double h, double stiffness, double damping, double inertia, const char* what) {
  const double rate = std::max(std::sqrt(stiffness / inertia), damping / inertia);
  if (h * rate > kMaxStepTimesRate) {
    throw std::invalid_argument(std::string("NeckDrive: ") + what + " too stiff for timestep " +
                                std::to_string(h) +
                                " s (h·max(ω, c/m) = " + std::to_string(h * rate) + " > " +
                                std::to_string(kMaxStepTimesRate) + ")");
  }
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

bool NeckOptions::IsValid(std::string* why) const {
  if (!FinitePositive(translational_stiffness_N_m) ||
      !FinitePositive(rotational_stiffness_N_m_rad)) {
    *why = "need finite stiffnesses > 0 (translational " +
           std::to_string(translational_stiffness_N_m) + " N/m, rotational " +
           std::to_string(rotational_stiffness_N_m_rad) + " N·m/rad)";
    return false;
  }
  if (!FiniteNonNegative(translational_damping_N_s_m) ||
      !FiniteNonNegative(rotational_damping_N_m_s_rad)) {
    *why = "need finite dampings >= 0 (translational " +
           std::to_string(translational_damping_N_s_m) + " N·s/m, rotational " +
           std::to_string(rotational_damping_N_m_s_rad) + " N·m·s/rad)";
    return false;
  }
  return true;
}

NeckDrive::NeckDrive(const mjModel* model, const std::string& body, const NeckOptions& options)
    : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("NeckOptions: " + why);
  body_ = mj_name2id(model, mjOBJ_BODY, body.c_str());
  if (body_ < 0) throw std::invalid_argument("NeckDrive: no body '" + body + "' in the model");
  const int joint = model->body_jntadr[body_];
  if (model->body_jntnum[body_] < 1 || model->jnt_type[joint] != mjJNT_FREE) {
    throw std::invalid_argument("NeckDrive: body '" + body + "' has no free joint");
  }
  mass_ = model->body_mass[body_];
  if (!(mass_ > mjMINVAL))
    throw std::invalid_argument("NeckDrive: body '" + body + "' has no mass");
  qpos_ = model->jnt_qposadr[joint];
  dof_ = model->jnt_dofadr[joint];

  // Inertia about the centre of mass in H's axes: the principal moments
  // rotated by the inertial frame's orientation.
  const mjtNum* ip = model->body_ipos + 3 * body_;
  const mjtNum* iq = model->body_iquat + 4 * body_;
  const mjtNum* diag = model->body_inertia + 3 * body_;
  p_HoHcm_H_ = Eigen::Vector3d(ip[0], ip[1], ip[2]);
  const Eigen::Matrix3d R_HI = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).toRotationMatrix();
  I_Hcm_H_ = R_HI * Eigen::Vector3d(diag[0], diag[1], diag[2]).asDiagonal() * R_HI.transpose();

  const double h = model->opt.timestep;
  const double i_min = std::min({diag[0], diag[1], diag[2]});
  CheckStable(h, options.translational_stiffness_N_m, options.translational_damping_N_s_m, mass_,
              "translational neck");
  CheckStable(h, options.rotational_stiffness_N_m_rad, options.rotational_damping_N_m_s_rad, i_min,
              "rotational neck");
}

void NeckDrive::Teleport(const mjModel* /*model*/, mjData* data,
                         const Eigen::Isometry3d& X_WH) const {
  const Eigen::Quaterniond q(X_WH.linear());
  mjtNum* qpos = data->qpos + qpos_;
  for (int k = 0; k < 3; ++k) qpos[k] = X_WH.translation()[k];
  qpos[3] = q.w();
  qpos[4] = q.x();
  qpos[5] = q.y();
  qpos[6] = q.z();
  for (int k = 0; k < 6; ++k) data->qvel[dof_ + k] = 0.0;
}

void NeckDrive::Release(mjData* data) const {
  for (int k = 0; k < 6; ++k) data->xfrc_applied[6 * body_ + k] = 0.0;
}

Eigen::Isometry3d NeckDrive::Pose(const mjData* data) const {
  return PoseFromPosQuat(data->qpos + qpos_, data->qpos + qpos_ + 3);
}

void NeckDrive::Apply(const mjModel* model, mjData* data, const Eigen::Isometry3d& X_WH_target,
                      const Vector6d& twist_target, const Vector6d& accel_target) {
  // Current state. The free joint's linear velocity is H's origin's, in the
  // world; its angular velocity is in H's axes (MuJoCo's convention).
  const Eigen::Isometry3d X_WH = Pose(data);
  const Eigen::Matrix3d& R_WH = X_WH.linear();
  const Eigen::Map<const Eigen::Vector3d> v_WHo(data->qvel + dof_);
  const Eigen::Map<const Eigen::Vector3d> w_WH_H(data->qvel + dof_ + 3);
  const Eigen::Vector3d w_WH = R_WH * w_WH_H;
  const Eigen::Vector3d p_HoHcm = R_WH * p_HoHcm_H_;
  const Eigen::Vector3d p_WHcm = X_WH.translation() + p_HoHcm;
  const Eigen::Vector3d v_WHcm = v_WHo + w_WH.cross(p_HoHcm);

  // Target motion of the same point (the centre of mass, where the wrench acts).
  const Eigen::Matrix3d& R_target = X_WH_target.linear();
  const Eigen::Vector3d w_target = twist_target.tail<3>();
  const Eigen::Vector3d alpha_target = accel_target.tail<3>();
  const Eigen::Vector3d r_target = R_target * p_HoHcm_H_;
  const Eigen::Vector3d p_target = X_WH_target.translation() + r_target;
  const Eigen::Vector3d v_target = twist_target.head<3>() + w_target.cross(r_target);
  const Eigen::Vector3d a_target = accel_target.head<3>() + alpha_target.cross(r_target) +
                                   w_target.cross(w_target.cross(r_target));

  const NeckOptions& o = options_;
  neck_force_ = o.translational_stiffness_N_m * (p_target - p_WHcm) +
                o.translational_damping_N_s_m * (v_target - v_WHcm);
  neck_torque_ = o.rotational_stiffness_N_m_rad * RotationVector(R_target * R_WH.transpose()) +
                 o.rotational_damping_N_m_s_rad * (w_target - w_WH);

  // Feedforward (Newton–Euler about the centre of mass) and the weight.
  const Eigen::Matrix3d I_W = R_WH * I_Hcm_H_ * R_WH.transpose();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  if (!(model->opt.disableflags & mjDSBL_GRAVITY))
    g = Eigen::Map<const Eigen::Vector3d>(model->opt.gravity);
  const Eigen::Vector3d force = neck_force_ + mass_ * (a_target - g);
  const Eigen::Vector3d torque = neck_torque_ + I_W * alpha_target + w_WH.cross(I_W * w_WH);

  mjtNum* xfrc = data->xfrc_applied + 6 * body_;
  for (int k = 0; k < 3; ++k) {
    xfrc[k] = force[k];
    xfrc[3 + k] = torque[k];
  }
}

}  // namespace testbed::sim
