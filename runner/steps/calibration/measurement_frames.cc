#include "runner/steps/calibration/measurement_frames.h"

#include <array>
#include <cstdio>

#include "runner/run/run_context.h"

namespace testbed::runner {
namespace {

// The tracker's beam: a thin red line, in pixels so it stays visible at any
// distance.
constexpr std::array<float, 4> kBeamRgba = {1.0f, 0.15f, 0.1f, 1.0f};
constexpr double kBeamWidthPx = 2.0;
// The station: the model has no geom for the tracker.
constexpr std::array<float, 4> kStationRgba = {0.9f, 0.9f, 0.2f, 1.0f};
constexpr double kStationRadiusM = 0.06;

}  // namespace

MeasurementFrames::MeasurementFrames(RunContext& context,
                                     const std::optional<RenderSettings>& settings,
                                     const Eigen::Vector3d& station_W, int stills)
    : context_(context), station_W_(station_W) {
  FrameRecorder* recorder = context.recorder();
  if (recorder == nullptr || !settings) return;
  if (stills > 0) {
    recorder->BeginStills(context.world(), *settings, stills);
  } else {
    recorder->Begin(context.world(), *settings);
  }
  on_ = recorder->active();
  if (on_) {
    context.overlay().markers.push_back(
        {{station_W.x(), station_W.y(), station_W.z()}, kStationRadiusM, kStationRgba});
  }
}

MeasurementFrames::~MeasurementFrames() {
  if (!on_) return;
  context_.recorder()->End();
  HideBeams();
  context_.overlay().markers.clear();
  context_.SetStatusText("");
}

void MeasurementFrames::AimAt(const std::vector<int>& sites) {
  if (!on_) return;
  std::vector<sim::Polyline>& lines = context_.overlay().polylines;
  lines.clear();
  const mjData* d = context_.world().data();
  for (const int site : sites) {
    sim::Polyline beam;
    beam.points = {
        {station_W_.x(), station_W_.y(), station_W_.z()},
        {d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]}};
    beam.rgba = kBeamRgba;
    beam.width = kBeamWidthPx;
    lines.push_back(std::move(beam));
  }
}

void MeasurementFrames::HideBeams() {
  if (on_) context_.overlay().polylines.clear();
}

void MeasurementFrames::SetStatus(const std::string& text) {
  if (on_) context_.SetStatusText(text);
}

void MeasurementFrames::Still() {
  if (on_) context_.recorder()->Still(context_.world(), context_.overlay());
}

void ShowPoseStill(const FramedSet& set, int index, int total, const std::vector<int>& read_sites,
                   const std::vector<Eigen::Vector3d>& readings_T) {
  if (!set.frames->on()) return;
  const double range_m = readings_T.empty() ? -1.0 : readings_T.back().norm();
  set.frames->AimAt(read_sites);
  set.frames->SetStatus(PoseStatus(set.what, index, total, "tracker range", range_m, "m"));
  set.frames->Still();
}

std::string PoseStatus(const std::string& what, int index, int total, const std::string& label,
                       double value, const std::string& unit) {
  char text[200];
  if (value < 0.0) {
    std::snprintf(text, sizeof(text), "%s %d/%d", what.c_str(), index, total);
  } else {
    std::snprintf(text, sizeof(text), "%s %d/%d\n%s %.3f %s", what.c_str(), index, total,
                  label.c_str(), value, unit.c_str());
  }
  return text;
}

std::string PoseStatus(const std::string& what, int index, int total, double residual_mm) {
  return PoseStatus(what, index, total, "nominal residual", residual_mm, "mm");
}

}  // namespace testbed::runner
