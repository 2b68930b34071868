#pragma once
// A scenario as plain data: parsed, validated, with every default filled in.
// One struct per section (cf. DESIGN.md convention 12).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "models/kinematics/robot_description.h"
#include "runner/scenario/scenario_error.h"
#include "runner/steps/step.h"
#include "runner/world/world_feature.h"
#include "sim/world_object.h"

namespace testbed::runner {

/// Off-screen capture attached to a motion step.
struct RenderSettings {
  /// Named MJCF camera; empty selects the free camera below.
  std::string camera;
  /// Where the camera was named, to report a name the model lacks.
  SourceLocation camera_where;
  std::string camera_key_path;
  /// The free camera; what is not given is auto-framed at the first frame
  /// (sim/render/auto_framing.h: the robots, instruments and overlay fill
  /// the frame).
  std::optional<Eigen::Vector3d> lookat_m;
  std::optional<double> distance_m;
  double azimuth_deg = 135.0;
  double elevation_deg = -20.0;
  int width_px = 640;
  int height_px = 480;
  double fps = 30.0;   ///< frames per second of simulated time
  int max_frames = 0;  ///< 0: as many as the step lasts
  bool show_rangefinders = false;
  /// `report`: the model's own look (shadows, floor reflection, its
  /// anti-aliasing samples); `fast`: none of them, for previews and CI.
  enum class Quality { kReport, kFast };
  Quality quality = Quality::kReport;
};

enum class Feedforward { kNone, kGravity, kInverseDynamics };

struct StepSpec {
  std::string name;
  std::string type;
  std::shared_ptr<const Step> step;  ///< parsed and validated, ready to run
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
  /// Where `world.model` was given (the file alone when it was left out), so
  /// that a model MuJoCo cannot load is reported at the key that named it.
  SourceLocation model_where;
  double timestep_s = 0.001;
  /// `world.integrator` as MuJoCo's mjtIntegrator (sim/integrators.h); −1:
  /// the model file's.
  int integrator = -1;
  std::vector<sim::WorldObject> objects;
  /// `errors:` and `sensors:` entries, applied in this order before the steps.
  std::vector<WorldFeatureEntry> errors;
  std::vector<WorldFeatureEntry> sensors;
  std::vector<std::string> sensor_names;
};

/// One axis of a study grid: a scalar of the scenario, by key path (as
/// `--set` addresses it), and the values it takes (YAML texts).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// |new − old| ≤ atol + rtol·|old| counts as unchanged (`testbed compare`).
struct MetricTolerance {
  double rtol = 0.0;
  double atol = 0.0;
};

struct Scenario {
  std::string file;  ///< the scenario file as given
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  int monte_carlo_trials = 1;  ///< `monte_carlo: {trials: N}`
  /// `sweep: {key.path: [v1, v2, …], …}`: the grid a study runs, first key
  /// outermost. Empty: one point, the scenario itself.
  std::vector<SweepAxis> sweep;
  std::vector<std::string> robots;
  /// Descriptions the scenario loads in place of the bundled ones
  /// (`robots: [{name, description: file}]`), by robot name.
  std::map<std::string, std::shared_ptr<const models::RobotDescription>> loaded_descriptions;
  /// `robots: [{name, simulated_as: file}]`: the description the simulated
  /// arm is (it must fit the model), by robot name.
  std::map<std::string, std::shared_ptr<const models::RobotDescription>> simulated_descriptions;
  /// Where each robot is listed, for messages about it.
  std::map<std::string, SourceLocation> robot_where;
  WorldSpec world;
  std::vector<StepSpec> steps;
  std::vector<Expectation> expectations;
  /// `tolerances: {metric: {rtol, atol}}`: how much a metric may move before
  /// `testbed compare` calls it changed (carried in report.json).
  std::map<std::string, MetricTolerance> tolerances;
  /// The whole scenario as read, defaults filled in (`testbed dump`): it
  /// validates, and dumps to the same bytes again.
  std::string resolved_document;

  /// What the estimators and controllers of this scenario know of robot
  /// `robot`: its loaded description, else the bundled one. The simulated
  /// arm is whichever of the two the model fits
  /// (runner/world/simulated_robot.h). Throws std::invalid_argument for a
  /// robot the catalog does not know.
  const models::RobotDescription& Robot(std::string_view robot) const;
  /// The robot as its MJCF is built: its `simulated_as` file, else the
  /// bundled description of that name, else (a robot of the user's own, a
  /// name the catalog does not know) its description file. What the error
  /// tables and joint counts refer to, and what the world binds.
  const models::RobotDescription& ModelRobot(std::string_view robot) const;
  /// ModelRobot of each listed robot the catalog does not know, for the
  /// world to bind.
  std::vector<const models::RobotDescription*> OwnRobots() const;
};

}  // namespace testbed::runner
