#pragma once
// Captures frames of the simulated world at a fixed rate of simulated time
// while a step runs, numbering them consecutively across the whole scenario
// (DIR/frames/frame_00000.png, …). PNG encoding runs off this thread.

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
  /// Renders a frame if one is due at the world's current time.
  void MaybeCapture(const sim::World& world, const sim::Overlay& overlay);
  /// Stops capturing (the step is over).
  void End();
  /// Waits for every PNG to be written; rethrows a writer error.
  void Finish();

  int frames_captured() const { return frames_captured_; }

 private:
  std::string frames_dir_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::unique_ptr<sim::FrameSequenceWriter> writer_;
  RenderSettings settings_;
  sim::CameraSpec camera_;
  bool active_ = false;
  double next_frame_time_s_ = 0.0;
  int frames_in_step_ = 0;
  int frames_captured_ = 0;
};

}  // namespace testbed::runner
