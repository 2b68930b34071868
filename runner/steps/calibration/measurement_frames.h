#pragma once
// Frames of a calibration step: the robot at or on its way to each
// measurement pose, the laser tracker's beam from its station to every
// reflector it reads while the reading is taken, and the step's progress
// (pose i/N, the last reading's range or residual) on the frame. Does nothing when
// rendering is off or the step has no `render:` block, and never touches the
// world: rendering cannot change a measurement.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "runner/scenario/scenario.h"

namespace testbed::runner {

class RunContext;

class MeasurementFrames {
 public:
  /// `station_W`: where the beams start (the tracker station as declared;
  /// the true one differs by millimetres, below a pixel). `stills` > 0: the
  /// step poses the robot without stepping the physics, and Still() offers
  /// each of that many poses (settings.frames of them are rendered, spread
  /// evenly); 0: frames come at the settings' fps while the physics steps.
  MeasurementFrames(RunContext& context, const std::optional<RenderSettings>& settings,
                    const Eigen::Vector3d& station_W, int stills);
  /// Stops capturing and clears what this put on the overlay.
  ~MeasurementFrames();
  MeasurementFrames(const MeasurementFrames&) = delete;
  MeasurementFrames& operator=(const MeasurementFrames&) = delete;

  /// True while frames are captured: the only time to compute overlay text.
  bool on() const { return on_; }
  /// Beams from the station to these sites (MuJoCo ids) where they are in
  /// the world's current kinematics; call again to follow a moving robot.
  void AimAt(const std::vector<int>& sites);
  void HideBeams();
  /// The step's status line under the title, e.g. "pose 3/50".
  void SetStatus(const std::string& text);
  /// A still of the current pose, if it is one of the chosen ones.
  void Still();

 private:
  RunContext& context_;
  Eigen::Vector3d station_W_;
  bool on_ = false;
};

/// A measured set as a rendered run shows it: the frames and the set's name
/// ("random design: pose").
struct FramedSet {
  MeasurementFrames* frames;
  std::string what;
};

/// The still of pose `index` of `total` (from 1) of a set posed without
/// stepping the physics, after its readings: beams to `read_sites` (MuJoCo
/// ids) and "<what> i/N" with the last reading's tracker range (`readings_T`,
/// tracker frame; a residual against the nominal model before registration
/// would show the tracker's placement error, centimetres). Nothing when
/// frames are off.
void ShowPoseStill(const FramedSet& set, int index, int total, const std::vector<int>& read_sites,
                   const std::vector<Eigen::Vector3d>& readings_T);

/// "<what> 3/50" and a line "<label> 1.234 <unit>" (`value` < 0: no reading
/// at the pose, no second line).
std::string PoseStatus(const std::string& what, int index, int total, const std::string& label,
                       double value, const std::string& unit);
/// The same with "nominal residual" in mm (a model registered in the
/// tracker frame).
std::string PoseStatus(const std::string& what, int index, int total, double residual_mm);

}  // namespace testbed::runner
