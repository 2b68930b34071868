#pragma once
// Static objects a scenario adds to the scene (obstacles, tables, targets).

#include <array>
#include <string>

#include <Eigen/Core>

namespace testbed::sim {

enum class ObjectShape { kSphere, kBox, kCapsule, kCylinder };

/// A static collision object in the world frame. Units: m, rad.
struct WorldObject {
  std::string name;
  ObjectShape shape = ObjectShape::kSphere;
  /// MuJoCo geom size: sphere {r}, box {half x, half y, half z},
  /// capsule / cylinder {r, half length}; unused entries are 0.
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /// Orientation as roll, pitch, yaw about fixed x, y, z (R = Rz·Ry·Rx).
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
  std::array<double, 4> rgba = {0.8, 0.3, 0.3, 1.0};
};

/// Parses "sphere", "box", "capsule", "cylinder"; false if unknown.
bool ParseObjectShape(const std::string& text, ObjectShape* shape);
/// The inverse of ParseObjectShape.
const char* ObjectShapeName(ObjectShape shape);
/// Number of meaningful size entries for a shape (1, 3, 2, 2).
int ObjectSizeCount(ObjectShape shape);

/// MJCF text of a static geom for the object (world contact class).
std::string ObjectToMjcf(const WorldObject& object);

}  // namespace testbed::sim
