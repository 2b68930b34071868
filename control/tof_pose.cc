#include "control/tof_pose.h"

#include <cmath>

namespace testbed::control {

Pose6 Table41Sigma() {
  Pose6 s;
  s << 7.8675e-4, 4.9263e-4, 9.8633e-4, 5.8086e-2, 1.0418e-1, 6.14483e-2;
  return s;
}

Pose6 PoseFromRanges(const models::CameraPlatformDesign& design, const std::array<double, 7>& d) {
  const double R = design.sensor_radius_m;
  Pose6 p;
  p[0] = R - 0.5 * (d[0] + d[1]);
  p[1] = 0.25 * ((d[4] + d[5]) - (d[2] + d[3]));
  p[2] = design.p_P_extrusion_sensor.z() - d[6] * std::sin(design.extrusion_elevation_rad);
  p[3] = std::atan((d[2] - d[3]) / design.side_pair_separation_m);
  p[4] = std::atan((d[1] - d[0]) / design.front_pair_separation_m);
  p[5] = std::atan((d[4] - d[5]) / design.yaw_pair_separation_m);
  return p;
}

}  // namespace testbed::control
