#include "sim/world_object.h"

#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>

namespace testbed::sim {
namespace {

std::string Join(const double* v, int n) {
  std::string out;
  char buf[64];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%s%.17g", i ? " " : "", v[i]);
    out += buf;
  }
  return out;
}

}  // namespace

bool ParseObjectShape(const std::string& text, ObjectShape* shape) {
  static const std::pair<const char*, ObjectShape> kShapes[] = {
      {"sphere", ObjectShape::kSphere},
      {"box", ObjectShape::kBox},
      {"capsule", ObjectShape::kCapsule},
      {"cylinder", ObjectShape::kCylinder}};
  for (const auto& [name, value] : kShapes) {
    if (text == name) {
      *shape = value;
      return true;
    }
  }
  return false;
}

const char* ObjectShapeName(ObjectShape shape) {
  switch (shape) {
    case ObjectShape::kSphere:
      return "sphere";
    case ObjectShape::kBox:
      return "box";
    case ObjectShape::kCapsule:
      return "capsule";
    case ObjectShape::kCylinder:
      return "cylinder";
  }
  return "?";
}

int ObjectSizeCount(ObjectShape shape) {
  switch (shape) {
    case ObjectShape::kSphere:
      return 1;
    case ObjectShape::kBox:
      return 3;
    case ObjectShape::kCapsule:
    case ObjectShape::kCylinder:
      return 2;
  }
  return 0;
}

std::string ObjectToMjcf(const WorldObject& o) {
  const Eigen::Quaterniond quat(Eigen::AngleAxisd(o.rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(o.rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(o.rpy_rad.x(), Eigen::Vector3d::UnitX()));
  const double q[4] = {quat.w(), quat.x(), quat.y(), quat.z()};
  // Contact classes of the whole project: world geoms contype 1, conaffinity 3.
  std::ostringstream os;
  os << "<geom name=\"" << o.name << "\" type=\"" << ObjectShapeName(o.shape) << "\" size=\""
     << Join(o.size_m.data(), ObjectSizeCount(o.shape)) << "\" pos=\""
     << Join(o.position_m.data(), 3) << "\" quat=\"" << Join(q, 4) << "\" rgba=\""
     << Join(o.rgba.data(), 4) << "\" contype=\"1\" conaffinity=\"3\"/>";
  return os.str();
}

}  // namespace testbed::sim
