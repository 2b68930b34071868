#include "runner/steps/render_settings_parse.h"

#include <cmath>
#include <cstdio>

#include "runner/steps/step_docs.h"

namespace testbed::runner {

RenderSettings ParseRenderSettings(const YamlValue& value, std::optional<double> step_duration_s) {
  MapReader r(value, &RenderKeys());
  RenderSettings s;
  if (auto camera = r.Optional("camera")) {
    if (camera->node().IsScalar() && camera->AsString() == "auto") {
      // The free camera, auto-framed at its default angles.
    } else if (camera->node().IsScalar()) {
      s.camera = camera->AsString();
      s.camera_where = camera->where();
      s.camera_key_path = camera->key_path();
    } else {
      MapReader c(*camera);
      if (auto lookat = c.Optional("lookat_m")) s.lookat_m = Eigen::Vector3d(lookat->AsVector(3));
      if (c.Optional("distance_m")) s.distance_m = c.Number("distance_m", 1.0, Range::Positive());
      s.azimuth_deg = c.Number("azimuth_deg", s.azimuth_deg, Range::Between(-360, 360));
      s.elevation_deg = c.Number("elevation_deg", s.elevation_deg, Range::Between(-90, 90));
      c.Finish();
    }
  }
  // 16 px keeps GL happy; 3840×2160 bounds memory per frame (~25 MB RGB).
  s.width_px = static_cast<int>(r.Integer("width_px", s.width_px, Range::Between(16, 3840)));
  s.height_px = static_cast<int>(r.Integer("height_px", s.height_px, Range::Between(16, 2160)));
  s.fps = r.Number("fps", s.fps, Range::Between(1, 1000));
  s.max_frames = static_cast<int>(r.Integer("frames", s.max_frames, Range::Between(0, 100000)));
  if (step_duration_s) {
    // The half-step slack of FrameRecorder is far below this 1e-9.
    const int reachable = static_cast<int>(std::floor(*step_duration_s * s.fps + 1e-9)) + 1;
    if (s.max_frames > reachable) {
      // Files from before this check gave what the step had: they keep
      // running, with a warning, and render the frames that exist.
      const YamlValue frames = *r.Optional("frames");
      std::fprintf(stderr,
                   "warning: %s: %s: asks for %d frames, but the step lasts %g s: at %g fps it "
                   "gives at most %d, and renders those (raise fps or lower frames)\n",
                   frames.where().ToString().c_str(), frames.key_path().c_str(), s.max_frames,
                   *step_duration_s, s.fps, reachable);
      s.max_frames = reachable;
    }
  }
  s.show_rangefinders = r.Bool("show_rangefinders", s.show_rangefinders);
  const std::string quality = r.String("quality", "report");
  if (quality != "report" && quality != "fast")
    r.Required("quality").Fail("expected 'report' or 'fast', got '" + quality + "'");
  s.quality = quality == "fast" ? RenderSettings::Quality::kFast : RenderSettings::Quality::kReport;
  r.Finish();
  return s;
}

void CheckRenderCamera(const RenderSettings& settings, const mjModel& model) {
  if (settings.camera.empty() || mj_name2id(&model, mjOBJ_CAMERA, settings.camera.c_str()) >= 0)
    return;
  std::string cameras;
  for (int i = 0; i < model.ncam; ++i) {
    const char* name = mj_id2name(&model, mjOBJ_CAMERA, i);
    if (name != nullptr) cameras += std::string(cameras.empty() ? "" : ", ") + name;
  }
  throw ScenarioError(settings.camera_where, settings.camera_key_path,
                      "the model has no camera '" + settings.camera +
                          "' (its cameras: " + (cameras.empty() ? "none" : cameras) + ")");
}

}  // namespace testbed::runner
