#include "runner/run/frame_recorder.h"

#include <cmath>

namespace testbed::runner {
namespace {

sim::CameraSpec ToCameraSpec(const RenderSettings& s) {
  if (!s.camera.empty()) return sim::NamedCamera{s.camera};
  sim::FreeCamera free;
  free.lookat = {s.lookat_m.x(), s.lookat_m.y(), s.lookat_m.z()};
  free.distance = s.distance_m;
  free.azimuth_deg = s.azimuth_deg;
  free.elevation_deg = s.elevation_deg;
  return free;
}

}  // namespace

FrameRecorder::FrameRecorder(std::string frames_dir) : frames_dir_(std::move(frames_dir)) {}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::Begin(const sim::World& world, const RenderSettings& settings) {
  sim::OffscreenRenderer::Options render;
  render.width = settings.width_px;
  render.height = settings.height_px;
  if (settings.quality == RenderSettings::Quality::kFast) {
    render.shadows = false;
    render.reflections = false;
    render.multisamples = 0;
  }
  const bool changed = !renderer_ || renderer_->options().width != render.width ||
                       renderer_->options().height != render.height ||
                       renderer_->options().shadows != render.shadows ||
                       renderer_->options().reflections != render.reflections ||
                       renderer_->options().multisamples != render.multisamples;
  if (changed) renderer_ = std::make_unique<sim::OffscreenRenderer>(world.model(), render);
  if (!writer_) {
    sim::FrameSequenceWriter::Options options;
    options.first_index = frames_captured_;
    writer_ = std::make_unique<sim::FrameSequenceWriter>(frames_dir_, options);
  }
  settings_ = settings;
  camera_ = ToCameraSpec(settings);
  active_ = true;
  frames_in_step_ = 0;
  next_frame_time_s_ = world.time_s();
}

void FrameRecorder::MaybeCapture(const sim::World& world, const sim::Overlay& overlay) {
  if (!active_) return;
  if (settings_.max_frames > 0 && frames_in_step_ >= settings_.max_frames) return;
  // Half a physics step of slack so that frame times that land on a step
  // boundary are not lost to rounding.
  if (world.time_s() + 0.5 * world.timestep_s() < next_frame_time_s_) return;
  sim::Image image;
  if (settings_.show_rangefinders && !overlay.show_rangefinder_rays) {
    // The render block's show_rangefinders flag draws MuJoCo's rangefinder
    // rays whatever overlay the step passes.
    sim::Overlay with_rays = overlay;
    with_rays.show_rangefinder_rays = true;
    renderer_->Render(world.data(), camera_, with_rays, &image);
  } else {
    renderer_->Render(world.data(), camera_, overlay, &image);
  }
  writer_->Push(std::move(image));
  ++frames_in_step_;
  ++frames_captured_;
  next_frame_time_s_ += 1.0 / settings_.fps;
}

void FrameRecorder::End() { active_ = false; }

void FrameRecorder::Finish() {
  active_ = false;
  if (writer_) writer_->Finish();
}

}  // namespace testbed::runner
