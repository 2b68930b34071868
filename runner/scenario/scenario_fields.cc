#include "runner/scenario/scenario_fields.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>

namespace testbed::runner {

std::string ResolvePath(const YamlValue& value) {
  const std::filesystem::path p(value.AsString());
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(value.source().base_directory) / p).lexically_normal().string();
}

std::string ReadScenarioRobot(MapReader& reader, const Scenario& scenario, const std::string& key) {
  const YamlValue value = reader.Required(key);
  const std::string robot = value.AsString();
  if (std::find(scenario.robots.begin(), scenario.robots.end(), robot) == scenario.robots.end()) {
    value.Fail("robot '" + robot + "' is not listed under the scenario's 'robots'");
  }
  return robot;
}

std::string ReadSensorName(MapReader& reader, const Scenario& scenario, const std::string& key) {
  const YamlValue value = reader.Required(key);
  const std::string name = value.AsString();
  const auto& names = scenario.world.sensor_names;
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    value.Fail("no sensor named '" + name + "' under world.sensors");
  }
  return name;
}

namespace {

Eigen::Matrix3d ReadInertia(const YamlValue& v) {
  const std::vector<YamlValue> items = v.AsSequence();
  if (items.size() != 3 && items.size() != 6) {
    v.Fail("expected [ixx, iyy, izz] or [ixx, iyy, izz, ixy, ixz, iyz] (kg·m², about the COM)");
  }
  const Eigen::VectorXd i = v.AsVector(static_cast<int>(items.size()));
  Eigen::Matrix3d I = i.head<3>().asDiagonal();
  if (i.size() == 6) {
    I(0, 1) = I(1, 0) = i[3];
    I(0, 2) = I(2, 0) = i[4];
    I(1, 2) = I(2, 1) = i[5];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d l = eig.eigenvalues();
  // Principal moments of a real body: non-negative, each at most the sum of
  // the other two.
  if (l.minCoeff() < 0.0 || l[2] > l[0] + l[1] + 1e-12) {
    v.Fail(
        "expected a physical inertia tensor (positive semi-definite, principal moments "
        "satisfying the triangle inequality)");
  }
  return I;
}

}  // namespace

void ReadTrackerMeasurement(MapReader& r, const Scenario& scenario, std::string* robot,
                            std::string* tracker, int* reflectors) {
  *robot = ReadScenarioRobot(r, scenario);
  const models::RobotDescription& d = scenario.Robot(*robot);
  if (d.reflector_sites.empty())
    r.Required("robot").Fail("the " + *robot + " carries no tracker reflectors");
  *tracker = ReadSensorName(r, scenario, "tracker");
  *reflectors = static_cast<int>(r.Integer(
      "reflectors", *reflectors, Range::Between(1, static_cast<double>(d.reflector_sites.size()))));
}

models::Payload ReadPayload(const YamlValue& value) {
  MapReader p(value);
  models::Payload payload;
  payload.mass_kg = p.Required("mass_kg").AsNumber(Range::Between(0, 1000));
  payload.com_F_m = p.Vector("com_m", Eigen::Vector3d::Zero(), Range::Between(-2, 2));
  if (auto inertia = p.Optional("inertia_kgm2")) payload.inertia_F_kgm2 = ReadInertia(*inertia);
  p.Finish();
  return payload;
}

}  // namespace testbed::runner
