#include "sim/joint_eccentricity.h"
#include "mujoco_adapter/mujoco_pose.h"

#include <cmath>
#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::sim {

double PeriodicError::Evaluate(double theta_rad) const {
  double e = offset;
  for (const Term& t : terms) e += t.At(theta_rad);
  return e;
}

const char* MotionErrorName(int k) {
  static const char* const names[kNumMotionErrors] = {"dx", "dy", "dz", "ex", "ey"};
  return names[k];
}

Eigen::Isometry3d MotionErrorTransform(double dx, double dy, double dz, double ex, double ey) {
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.translation() = Eigen::Vector3d(dx, dy, dz);
  E.linear() = (Eigen::AngleAxisd(ex, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(ey, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return E;
}

JointEccentricity::JointEccentricity(const World& world, const RobotBinding& robot,
                                     const models::KinematicChain& actual,
                                     std::vector<JointMotionErrors> errors,
                                     double direction_threshold_rad_s, std::uint64_t scatter_seed)
    : robot_(&robot),
      errors_(std::move(errors)),
      threshold_(direction_threshold_rad_s),
      rng_(scatter_seed) {
  const int n = robot.num_joints();
  if (static_cast<int>(errors_.size()) != n || actual.num_joints() != n) {
    throw std::invalid_argument("joint eccentricity: " + std::to_string(errors_.size()) +
                                " joints of errors and " + std::to_string(actual.num_joints()) +
                                " in the chain for the " + robot.description->name + "'s " +
                                std::to_string(n));
  }
  const mjModel* m = world.model();
  for (int i = 0; i < n; ++i) {
    const int joint =
        mj_name2id(m, mjOBJ_JOINT, robot.description->joint_names[static_cast<size_t>(i)].c_str());
    body_.push_back(m->jnt_bodyid[joint]);
    X_PJ_.push_back((i == 0 ? Eigen::Isometry3d::Identity() : actual.after_joint(i - 1)) *
                    actual.before_joint(i));
    theta0_.push_back(actual.theta_offset(i));
    const Eigen::Isometry3d expected = X_PJ_.back() * models::RotZ(theta0_.back());
    const Eigen::Isometry3d have =
        PoseFromPosQuat(m->body_pos + 3 * body_.back(), m->body_quat + 4 * body_.back());
    if ((expected.translation() - have.translation()).norm() > 1e-9 ||
        (expected.linear() - have.linear()).norm() > 1e-9) {
      throw std::invalid_argument(
          "joint eccentricity: link " + std::to_string(i + 1) + " of the " +
          robot.description->name +
          " is not where the given chain puts it (apply geometry errors first)");
    }
  }
  direction_.assign(static_cast<size_t>(n), 0);
  moving_.assign(static_cast<size_t>(n), false);
  scatter_rad_.assign(static_cast<size_t>(n), 0.0);
  for (const JointMotionErrors& joint : errors_) {
    std::array<PreparedError, kNumMotionErrors> prepared;
    for (int k = 0; k < kNumMotionErrors; ++k) {
      const PeriodicError& e = joint.errors[static_cast<size_t>(k)];
      prepared[static_cast<size_t>(k)].offset = e.offset;
      for (const PeriodicError::Term& t : e.terms) {
        if (t.period_rad == kTwoPi) {
          prepared[static_cast<size_t>(k)].unit_period.push_back(
              {t.amplitude * std::cos(t.phase_rad), t.amplitude * std::sin(t.phase_rad)});
        } else {
          prepared[static_cast<size_t>(k)].other.push_back(t);
        }
      }
    }
    prepared_.push_back(prepared);
  }
}

double JointEccentricity::PreparedError::Evaluate(double theta, double sin_theta,
                                                  double cos_theta) const {
  double e = offset;
  for (const auto& [a_cos, a_sin] : unit_period) e += a_cos * sin_theta + a_sin * cos_theta;
  for (const PeriodicError::Term& t : other) e += t.At(theta);
  return e;
}

void JointEccentricity::Apply(World& world) {
  mjModel* m = world.mutable_model();
  const mjData* d = world.data();
  for (size_t i = 0; i < body_.size(); ++i) {
    const double q = d->qpos[robot_->qpos_address[i]];
    const double dq = d->qvel[robot_->dof_address[i]];
    if (dq > threshold_) direction_[i] = 1;
    if (dq < -threshold_) direction_[i] = -1;
    const JointMotionErrors& e = errors_[i];
    const bool moving = std::abs(dq) > threshold_;
    if (moving && !moving_[i] && e.rest_scatter_rad > 0.0) {
      scatter_rad_[i] = std::normal_distribution<double>(0.0, e.rest_scatter_rad)(rng_);
    }
    moving_[i] = moving;
    const std::array<PreparedError, kNumMotionErrors>& f = prepared_[i];
    const double s = std::sin(q), c = std::cos(q);
    const Eigen::Isometry3d E = MotionErrorTransform(
        f[kDeltaX].Evaluate(q, s, c), f[kDeltaY].Evaluate(q, s, c), f[kDeltaZ].Evaluate(q, s, c),
        f[kEpsilonX].Evaluate(q, s, c), f[kEpsilonY].Evaluate(q, s, c));
    const double lag = -0.5 * e.backlash_rad * direction_[i] + scatter_rad_[i];
    const Eigen::Isometry3d P = X_PJ_[i] * E * models::RotZ(theta0_[i] + lag);
    const Eigen::Quaterniond quat(P.linear());
    const int b = body_[i];
    for (int k = 0; k < 3; ++k) m->body_pos[3 * b + k] = P.translation()[k];
    m->body_quat[4 * b] = quat.w();
    m->body_quat[4 * b + 1] = quat.x();
    m->body_quat[4 * b + 2] = quat.y();
    m->body_quat[4 * b + 3] = quat.z();
  }
}

void JointEccentricity::Install(World& world, std::shared_ptr<JointEccentricity> self) {
  world.AddKinematicsHook([self](World& w) { self->Apply(w); });
}

}  // namespace testbed::sim
