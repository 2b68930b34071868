#include "models/kinematics/camera_platform.h"

#include <cmath>

namespace testbed::models {
namespace {

constexpr double kPi = 3.14159265358979323846;

CameraPlatformDesign MakeYumiPlatform() {
  CameraPlatformDesign d;
  // The flange sits on top of the extrusion, 0.157 m above the semicircle
  // plane and 0.10 m in front of its centre, its z axis pointing down into
  // the platform: X_PF = Tr(0.10, 0, 0.157)·Rx(π).
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity();
  X_PF.translation() = Eigen::Vector3d(0.10, 0.0, 0.157);
  X_PF.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  d.X_FP = X_PF.inverse();
  d.sensor_radius_m = 0.135;
  // Separations chosen so that per-sensor noise reproduces seed 004 Table 4.1
  // through the formulas of §2.7 (see sim/vl6180x.h): the pairs fit inside
  // the 47 mm band (vertical pairs) or along the arc (the yaw pair).
  d.front_pair_separation_m = 0.0151;
  d.side_pair_separation_m = 0.0240;
  d.yaw_pair_separation_m = 0.0227;
  d.extrusion_elevation_rad = kPi / 4;
  d.p_P_extrusion_sensor = Eigen::Vector3d(0.068, 0.0, 0.135);
  d.mass_kg = 0.30;
  const double R = d.sensor_radius_m;
  const double sf = d.front_pair_separation_m / 2;
  const double ss = d.side_pair_separation_m / 2;
  const double sy = d.yaw_pair_separation_m / 2;
  const double ca = std::cos(d.extrusion_elevation_rad);
  const double sa = std::sin(d.extrusion_elevation_rad);
  d.sensors = {{
      {"yumi_r_tof0", {R, 0, sf}, -Eigen::Vector3d::UnitX()},
      {"yumi_r_tof1", {R, 0, -sf}, -Eigen::Vector3d::UnitX()},
      {"yumi_r_tof2", {0, R, ss}, -Eigen::Vector3d::UnitY()},
      {"yumi_r_tof3", {0, R, -ss}, -Eigen::Vector3d::UnitY()},
      {"yumi_r_tof4", {sy, -R, 0}, Eigen::Vector3d::UnitY()},
      {"yumi_r_tof5", {-sy, -R, 0}, Eigen::Vector3d::UnitY()},
      {"yumi_r_tof6", d.p_P_extrusion_sensor, Eigen::Vector3d(-ca, 0, -sa)},
  }};
  return d;
}

}  // namespace

const CameraPlatformDesign& YumiCameraPlatform() {
  static const CameraPlatformDesign d = MakeYumiPlatform();
  return d;
}

}  // namespace testbed::models
