#include "runner/run/frame_recorder.h"

#include <cmath>
#include <cstdio>

#include "sim/render/auto_framing.h"

namespace testbed::runner {
namespace {

// The free camera of `s`, what it leaves open framed on the world as it is
// and what the overlay draws: the robots (as they sweep about their bases),
// the instruments and the overlay's lines and markers fill the frame.
sim::FreeCamera FramedCamera(const RenderSettings& s, const sim::World& world,
                             const sim::Overlay& overlay) {
  sim::FramingRequest request;
  for (const sim::RobotBinding& robot : world.robots())
    request.swept_bases.push_back(robot.base_body);
  if (s.lookat_m) request.lookat = {s.lookat_m->x(), s.lookat_m->y(), s.lookat_m->z()};
  request.distance = s.distance_m;
  request.azimuth_deg = s.azimuth_deg;
  request.elevation_deg = s.elevation_deg;
  request.aspect = static_cast<double>(s.width_px) / static_cast<double>(s.height_px);
  return sim::FramingCamera(
      world.model(), sim::VisibleBalls(world.model(), world.data(), request.swept_bases, overlay),
      request);
}

}  // namespace

int FontScaleForHeight(int height_px) {
  // MuJoCo's 100 % font is about 16 px tall with its line spacing.
  if (height_px < 300) return mjFONTSCALE_50;
  if (height_px < 600) return mjFONTSCALE_100;
  if (height_px < 900) return mjFONTSCALE_150;
  if (height_px < 1300) return mjFONTSCALE_200;
  return mjFONTSCALE_300;
}

FrameRecorder::FrameRecorder(std::string frames_dir) : frames_dir_(std::move(frames_dir)) {}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::Start(const sim::World& world, const RenderSettings& settings) {
  sim::OffscreenRenderer::Options render;
  render.width = settings.width_px;
  render.height = settings.height_px;
  render.font_scale = FontScaleForHeight(settings.height_px);
  if (settings.quality == RenderSettings::Quality::kFast) {
    render.shadows = false;
    render.reflections = false;
    render.multisamples = 0;
  }
  const bool changed = !renderer_ || renderer_->options().width != render.width ||
                       renderer_->options().height != render.height ||
                       renderer_->options().shadows != render.shadows ||
                       renderer_->options().reflections != render.reflections ||
                       renderer_->options().multisamples != render.multisamples ||
                       renderer_->options().font_scale != render.font_scale;
  if (changed) renderer_ = std::make_unique<sim::OffscreenRenderer>(world.model(), render);
  if (!writer_) {
    sim::FrameSequenceWriter::Options options;
    options.first_index = frames_captured_;
    writer_ = std::make_unique<sim::FrameSequenceWriter>(frames_dir_, options);
  }
  if (first_fps_ == 0.0) first_fps_ = settings.fps;
  settings_ = settings;
  frame_at_first_capture_ = settings.camera.empty();
  if (!frame_at_first_capture_) camera_ = sim::NamedCamera{settings.camera};
  active_ = true;
  frames_in_step_ = 0;
  stills_total_ = 0;
  stills_seen_ = 0;
}

void FrameRecorder::Begin(const sim::World& world, const RenderSettings& settings) {
  Start(world, settings);
  next_frame_time_s_ = world.time_s();
}

void FrameRecorder::BeginStills(const sim::World& world, const RenderSettings& settings,
                                int stills) {
  if (stills <= 0) return;  // nothing to show
  Start(world, settings);
  stills_total_ = stills;
}

void FrameRecorder::Capture(const sim::World& world, const sim::Overlay& overlay) {
  // The simulated time goes in the top-right corner of every frame; a still
  // (a pose the robot was placed at, no time passing) says which pose it is.
  sim::Overlay frame = overlay;
  char corner[48];
  if (stills_total_ > 0) {
    std::snprintf(corner, sizeof(corner), "still %d of %ld", frames_in_step_ + 1, StillsShown());
  } else {
    std::snprintf(corner, sizeof(corner), "t = %.3f s", world.time_s());
  }
  frame.text.top_right = corner;
  // The render block's show_rangefinders flag draws MuJoCo's rangefinder
  // rays whatever overlay the step passes.
  if (settings_.show_rangefinders) frame.show_rangefinder_rays = true;
  if (frame_at_first_capture_) {
    camera_ = FramedCamera(settings_, world, overlay);
    frame_at_first_capture_ = false;
  }
  sim::Image image;
  renderer_->Render(world.data(), camera_, frame, &image);
  writer_->Push(std::move(image));
  ++frames_in_step_;
  ++frames_captured_;
}

void FrameRecorder::MaybeCapture(const sim::World& world, const sim::Overlay& overlay) {
  if (!active_ || stills_total_ > 0) return;
  if (settings_.max_frames > 0 && frames_in_step_ >= settings_.max_frames) return;
  // Half a physics step of slack so that frame times that land on a step
  // boundary are not lost to rounding.
  if (world.time_s() + 0.5 * world.timestep_s() < next_frame_time_s_) return;
  Capture(world, overlay);
  next_frame_time_s_ += 1.0 / settings_.fps;
}

long FrameRecorder::StillsShown() const {
  return settings_.max_frames > 0 && settings_.max_frames < stills_total_ ? settings_.max_frames
                                                                          : stills_total_;
}

void FrameRecorder::Still(const sim::World& world, const sim::Overlay& overlay) {
  if (!active_ || stills_seen_ >= stills_total_) return;
  const int i = stills_seen_++;
  const long frames = StillsShown();
  // Pose i is chosen when it starts a new one of `frames` equal shares.
  const long share = static_cast<long>(i) * frames / stills_total_;
  const bool first_of_share = i == 0 || share != static_cast<long>(i - 1) * frames / stills_total_;
  if (first_of_share) Capture(world, overlay);
}

void FrameRecorder::End() {
  active_ = false;
  stills_total_ = 0;
}

void FrameRecorder::Finish() {
  active_ = false;
  if (writer_) writer_->Finish();
}

}  // namespace testbed::runner
