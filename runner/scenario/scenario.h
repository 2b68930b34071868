#pragma once
// A scenario as plain data: parsed, validated, with every default filled in.
// One struct per section (cf. DESIGN.md convention 12).

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "runner/scenario/scenario_error.h"
#include "sim/world_object.h"

namespace testbed::runner {

/// Off-screen capture attached to a motion step.
struct RenderSettings {
  /// Named MJCF camera; empty selects the free camera below.
  std::string camera;
  Eigen::Vector3d lookat_m = Eigen::Vector3d(0.0, 0.0, 0.5);
  double distance_m = 2.5;
  double azimuth_deg = 135.0;
  double elevation_deg = -20.0;
  int width_px = 640;
  int height_px = 480;
  double fps = 30.0;   ///< frames per second of simulated time
  int max_frames = 0;  ///< 0: as many as the step lasts
  bool show_rangefinders = false;
};

enum class Feedforward { kNone, kGravity, kInverseDynamics };

/// `type: track_joint_trajectory`: one robot follows quintic segments through
/// joint waypoints under PD control (plus optional feedforward) in MuJoCo.
struct TrackJointTrajectoryStep {
  std::string robot;
  std::vector<Eigen::VectorXd> waypoints_rad;
  std::vector<double> segment_durations_s;
  Eigen::VectorXd kp_Nm_per_rad;   ///< empty: the robot's default gains
  Eigen::VectorXd kd_Nms_per_rad;  ///< empty: the robot's default gains
  Feedforward feedforward = Feedforward::kGravity;
  double control_rate_hz = 1000.0;
  double settle_s = 0.0;  ///< extra time holding the last waypoint
  std::optional<RenderSettings> render;
};

using StepConfig = std::variant<TrackJointTrajectoryStep>;

struct StepSpec {
  std::string name;
  std::string type;
  StepConfig config;
  SourceLocation where;
};

/// A bound on one metric, `<step>.<metric>`.
struct Expectation {
  std::string metric;
  std::optional<double> min;
  std::optional<double> max;
  SourceLocation where;
};

struct WorldSpec {
  std::string model_path;  ///< absolute, resolved against the scenario file
  double timestep_s = 0.001;
  std::vector<sim::WorldObject> objects;
};

struct Scenario {
  std::string file;  ///< the scenario file as given
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::vector<std::string> robots;
  WorldSpec world;
  std::vector<StepSpec> steps;
  std::vector<Expectation> expectations;
};

}  // namespace testbed::runner
