#pragma once
// Nominal design of the robot-held camera platform of seed 004 (§2.7, §3.2):
// a semicircle band around the head with an extrusion that carries it from
// the YuMi's right flange, and the seven VL6180X time-of-flight sensors in
// its recesses. The controller only knows these design numbers (like a CAD
// drawing); models/tools/write_frames.py writes the same numbers into the
// MJCF (tests/sim/camera_platform_model_test.cc proves they agree).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

namespace testbed::models {

/// One ToF sensor recess: the ray starts at p_PS and runs along ray_P (unit),
/// both in the platform frame P.
struct TofMount {
  std::string site;  ///< MJCF site (and rangefinder sensor) name
  Eigen::Vector3d p_PS = Eigen::Vector3d::Zero();
  Eigen::Vector3d ray_P = Eigen::Vector3d::UnitZ();
};

/// Platform frame P: origin at the centre of the semicircle, z_P normal to the
/// semicircle plane, the arc runs through +x_P from −y_P to +y_P. Sensors
/// (seed 004 §2.7 and figure 2.4):
///   0, 1  front pair at (R, 0, ±s_front/2), rays −x_P      → x and ψ (about y)
///   2, 3  side pair at (0, R, ±s_side/2), rays −y_P        → y and θ (about x)
///   4, 5  side pair at (±s_yaw/2, −R, 0), rays +y_P        → y and φ (about z)
///   6     extrusion sensor at p_extrusion, ray tilted by α below the plane
///         towards −x_P                                      → z = z_6 − a·sin α
/// Sensor 0, 2, 4 play the thesis's "a" and 1, 3, 5 its "b" (eq. 2.37).
struct CameraPlatformDesign {
  /// Platform frame in the flange frame (the arm's tool frame X_NT = X_FP).
  Eigen::Isometry3d X_FP = Eigen::Isometry3d::Identity();
  double sensor_radius_m = 0.135;        ///< R: distance of the in-plane recesses from the centre
  double front_pair_separation_m = 0.0;  ///< s_front (vertical, along z_P)
  double side_pair_separation_m = 0.0;   ///< s_side (vertical, along z_P)
  double yaw_pair_separation_m = 0.0;    ///< s_yaw (along x_P)
  double extrusion_elevation_rad = 0.0;  ///< α: ray angle below the semicircle plane
  Eigen::Vector3d p_P_extrusion_sensor = Eigen::Vector3d::Zero();
  double band_height_m = 0.047;  ///< §3.2: height of the semicircle (47 mm)
  double mass_kg = 0.0;          ///< platform with sensors and wiring
  std::array<TofMount, 7> sensors;
};

/// The platform on the YuMi's right arm (flange_r); sensor sites yumi_r_tof0..6.
const CameraPlatformDesign& YumiCameraPlatform();

}  // namespace testbed::models
