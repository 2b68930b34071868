#pragma once
// A MuJoCo mocap body that sim-side code moves along a script (the head of
// the camera-platform scenarios). Mocap poses take effect at the next
// mj_forward / mj_step.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <string>

namespace testbed::sim {

class MocapBody {
 public:
  /// Throws std::invalid_argument if `name` is not a mocap body of `model`.
  MocapBody(const mjModel* model, const std::string& name);

  int body_id() const { return body_; }
  void SetPose(mjData* data, const Eigen::Isometry3d& X_WB) const;
  /// The commanded mocap pose.
  Eigen::Isometry3d Pose(const mjData* data) const;

 private:
  int body_ = -1;
  int mocap_ = -1;
};

}  // namespace testbed::sim
