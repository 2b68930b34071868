#pragma once
// Captures frames of the simulated world while a step runs, numbering them
// consecutively across the whole scenario (DIR/frames/frame_00000.png, …).
// A step that advances simulated time gets frames at a fixed rate of it; a
// step that poses the robot without stepping the physics (a calibration
// teleporting through its measurement poses) gets stills, one per chosen
// pose. PNG encoding runs off this thread.

#include <memory>
#include <string>

#include "runner/scenario/scenario.h"
#include "sim/render/frame_sequence_writer.h"
#include "sim/render/offscreen_renderer.h"
#include "sim/render/overlay.h"
#include "sim/world.h"

namespace testbed::runner {

class FrameRecorder {
 public:
  /// Frames go to `frames_dir`; nothing is created until the first capture.
  explicit FrameRecorder(std::string frames_dir);
  ~FrameRecorder();

  /// Starts capturing with `settings` from the world's current time.
  void Begin(const sim::World& world, const RenderSettings& settings);
  /// Starts a sequence of `stills` poses of which Still() renders
  /// settings.max_frames spread evenly (every one when max_frames is 0 or
  /// at least `stills`).
  void BeginStills(const sim::World& world, const RenderSettings& settings, int stills);
  /// Renders a frame if one is due at the world's current time.
  void MaybeCapture(const sim::World& world, const sim::Overlay& overlay);
  /// The next pose of a BeginStills sequence: renders it if it is one of
  /// the chosen ones. The world's kinematics must be current (mj_forward).
  void Still(const sim::World& world, const sim::Overlay& overlay);
  /// Stops capturing (the step is over).
  void End();
  /// Waits for every PNG to be written; rethrows a writer error.
  void Finish();

  /// True between Begin/BeginStills and End.
  bool active() const { return active_; }
  int frames_captured() const { return frames_captured_; }
  /// The fps of the first step that rendered (the frame rate of a video of
  /// the run); 0 before any.
  double first_fps() const { return first_fps_; }

 private:
  void Start(const sim::World& world, const RenderSettings& settings);
  void Capture(const sim::World& world, const sim::Overlay& overlay);

  std::string frames_dir_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::unique_ptr<sim::FrameSequenceWriter> writer_;
  RenderSettings settings_;
  sim::CameraSpec camera_;
  bool frame_at_first_capture_ = false;  ///< camera_ is auto-framed when the first frame is taken
  bool active_ = false;
  double next_frame_time_s_ = 0.0;
  int frames_in_step_ = 0;
  int frames_captured_ = 0;
  double first_fps_ = 0.0;
  // BeginStills: how many poses the sequence has, and how many were offered.
  /// How many of the stills' poses get a frame.
  long StillsShown() const;
  int stills_total_ = 0;
  int stills_seen_ = 0;
};

/// The font scale (mjtFontScale, percent) for frames `height_px` tall: a
/// line of overlay text stays 1/20 to 1/40 of the frame's height.
int FontScaleForHeight(int height_px);

}  // namespace testbed::runner
