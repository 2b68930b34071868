#pragma once
// Which viewpoint a frame is rendered from.

#include <array>
#include <string>
#include <variant>

namespace testbed::sim {

/// A camera defined in the MJCF model (<camera name="...">), rendered with the
/// model's pose (it follows its body) and field of view. Rendering with a name
/// the model does not define throws std::invalid_argument that names the
/// camera and lists the model's cameras.
struct NamedCamera {
  std::string name;  ///< MJCF camera name
};

/// A free orbiting camera (MuJoCo's mjCAMERA_FREE), using the model's
/// <visual><global fovy>. Angles follow MuJoCo: azimuth is measured about the
/// world z axis, elevation is negative when looking down.
struct FreeCamera {
  std::array<double, 3> lookat{0.0, 0.0, 0.0};  ///< point looked at, world frame, m
  double distance = 2.0;                        ///< from camera to lookat, m (> 0)
  double azimuth_deg = 90.0;                    ///< degrees
  double elevation_deg = -30.0;                 ///< degrees
};

/// Either a named MJCF camera or a free camera; e.g. `NamedCamera{"overview"}`
/// or `FreeCamera{.lookat = {0, 0, 0.5}, .distance = 3}`.
using CameraSpec = std::variant<NamedCamera, FreeCamera>;

}  // namespace testbed::sim
