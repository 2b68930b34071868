#include "runner/world/laser_tracker_sensor.h"

#include <cmath>
#include <random>

#include "models/kinematics/elementary_transforms.h"
#include "runner/run/run_context.h"
#include "runner/world/feature_docs.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct LaserTrackerConfig {
  std::string name;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero();
  double placement_sigma_m = 0.02;
  double placement_sigma_rad = 1.0 * kDeg;
  sim::LaserTrackerOptions noise;
  /// σ of each systematic error, drawn once per run (the phases uniformly).
  sim::TrackerSystematics systematic_sigma;
  bool systematic = false;
};

// One instrument's systematic errors, drawn from the configured σ.
sim::TrackerSystematics DrawSystematics(const sim::TrackerSystematics& sigma,
                                        std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> phase(-3.14159265358979323846, 3.14159265358979323846);
  sim::TrackerSystematics e;
  e.distance_offset_m = sigma.distance_offset_m * unit(rng);
  e.scale_ppm = sigma.scale_ppm * unit(rng);
  e.azimuth_error_rad = sigma.azimuth_error_rad * unit(rng);
  e.azimuth_phase_rad = phase(rng);
  e.elevation_error_rad = sigma.elevation_error_rad * unit(rng);
  e.elevation_phase_rad = phase(rng);
  return e;
}

class LaserTrackerFeature : public WorldFeature {
 public:
  explicit LaserTrackerFeature(LaserTrackerConfig config) : config_(std::move(config)) {}

  void Apply(RunContext& context, std::mt19937_64& rng, Truth& truth) const override {
    std::normal_distribution<double> unit(0.0, 1.0);
    auto draw3 = [&](double sigma) -> Eigen::Vector3d {
      const double x = unit(rng), y = unit(rng), z = unit(rng);
      return Eigen::Vector3d(x, y, z) * sigma;
    };
    TrackerSensor sensor;
    sensor.name = config_.name;
    sensor.X_WS_declared = models::PoseFromXyzRpy(config_.position_m, config_.rpy_rad);
    const Eigen::Vector3d dp = draw3(config_.placement_sigma_m);
    const Eigen::Vector3d dr = draw3(config_.placement_sigma_rad);
    const Eigen::Isometry3d X_WS_true = sensor.X_WS_declared * models::PoseFromXyzRpy(dp, dr);
    // Drawn after the station, from the same stream: a file without
    // systematics keeps its draws.
    const sim::TrackerSystematics systematics = config_.systematic
                                                    ? DrawSystematics(config_.systematic_sigma, rng)
                                                    : sim::TrackerSystematics{};
    sensor.tracker =
        std::make_shared<sim::LaserTracker>(X_WS_true, config_.noise, rng(), systematics);
    truth.SetTrackerStation(config_.name, X_WS_true);
    context.Publish("sensor:" + config_.name, sensor);
  }

 private:
  LaserTrackerConfig config_;
};

// `systematic:` — each σ with the source of its magnitude: a systematic
// error without a cited magnitude is a guess the results would inherit.
void ParseSystematics(const YamlValue& value, LaserTrackerConfig* c) {
  MapReader m(value);
  const YamlValue source = m.Required("source");
  if (source.AsString().empty()) source.Fail("name where the magnitudes come from");
  sim::TrackerSystematics& s = c->systematic_sigma;
  s.distance_offset_m = 1e-6 * m.Number("distance_offset_um", 0.0, Range::Between(0, 1000));
  s.scale_ppm = m.Number("scale_ppm", 0.0, Range::Between(0, 100));
  s.azimuth_error_rad = 1e-6 * m.Number("azimuth_error_urad", 0.0, Range::Between(0, 1000));
  s.elevation_error_rad = 1e-6 * m.Number("elevation_error_urad", 0.0, Range::Between(0, 1000));
  m.Finish();
  if (s.distance_offset_m == 0.0 && s.scale_ppm == 0.0 && s.azimuth_error_rad == 0.0 &&
      s.elevation_error_rad == 0.0) {
    value.Fail(
        "switches the tracker's systematic errors on without a magnitude (give "
        "distance_offset_um, scale_ppm, azimuth_error_urad or elevation_error_urad)");
  }
  c->systematic = true;
}

std::unique_ptr<WorldFeature> Parse(MapReader& r, const Scenario&) {
  LaserTrackerConfig c;
  c.name = r.Required("name").AsString();
  c.position_m = r.Required("position_m").AsVector(3);
  c.rpy_rad = r.Vector("rpy_deg", Eigen::Vector3d::Zero()) * kDeg;
  c.placement_sigma_m = r.Number("placement_sigma_m", c.placement_sigma_m, Range::Between(0, 1));
  c.placement_sigma_rad =
      r.Number("placement_sigma_deg", c.placement_sigma_rad / kDeg, Range::Between(0, 45)) * kDeg;
  sim::LaserTrackerOptions& n = c.noise;
  n.distance_sigma_m = r.Number("distance_sigma_m", n.distance_sigma_m, Range::Between(0, 0.01));
  n.distance_sigma_ppm =
      r.Number("distance_sigma_ppm", n.distance_sigma_ppm, Range::Between(0, 1000));
  n.azimuth_sigma_rad =
      r.Number("azimuth_sigma_urad", n.azimuth_sigma_rad * 1e6, Range::Between(0, 1e4)) * 1e-6;
  n.elevation_sigma_rad =
      r.Number("elevation_sigma_urad", n.elevation_sigma_rad * 1e6, Range::Between(0, 1e4)) * 1e-6;
  // Every estimator weights readings by their covariance (and the Monte
  // Carlo σ and the CRLB divide by it): a zero in distance or in either
  // angle makes it singular. A noiseless tracker is no instrument.
  if (n.distance_sigma_m == 0.0 && n.distance_sigma_ppm == 0.0) {
    r.self().Fail("tracker '" + c.name +
                  "' has no distance noise (distance_sigma_m and distance_sigma_ppm both 0): "
                  "readings are weighted by their covariance, which must not be singular");
  }
  if (n.azimuth_sigma_rad == 0.0 || n.elevation_sigma_rad == 0.0) {
    r.self().Fail("tracker '" + c.name +
                  "' has no angle noise (azimuth_sigma_urad or elevation_sigma_urad is 0): "
                  "readings are weighted by their covariance, which must not be singular");
  }
  if (auto reflector = r.Optional("reflector")) {
    const std::string text = reflector->AsString();
    if (text == "static")
      n.reflector = sim::ReflectorType::kStaticReflector;
    else if (text == "active")
      n.reflector = sim::ReflectorType::kActiveTarget;
    else
      reflector->Fail("expected 'static' or 'active', got '" + text + "'");
  }
  // The default in degrees as the shortest decimal (30, not the
  // 29.999999999999996 the division leaves), for the resolved document.
  const double acceptance_deg = std::round(n.acceptance_half_angle_rad / kDeg * 1e9) / 1e9;
  n.acceptance_half_angle_rad =
      r.Number("acceptance_half_angle_deg", acceptance_deg, Range::Between(1, 90)) * kDeg;
  n.max_range_m = r.Number("max_range_m", n.max_range_m, Range::Between(0.1, 100));
  if (auto systematic = r.Optional("systematic")) ParseSystematics(*systematic, &c);
  return std::make_unique<LaserTrackerFeature>(std::move(c));
}

}  // namespace

WorldFeatureType LaserTrackerSensorType() {
  return {"laser_tracker",
          "a virtual laser tracker (seed 002's API tracker by default)",
          &Parse,
          {"", LaserTrackerSensorKeys()}};
}

const TrackerSensor& FindTrackerSensor(const RunContext& context, const std::string& name) {
  return context.Artifact<TrackerSensor>("sensor:" + name, "a laser tracker named '" + name + "'");
}

}  // namespace testbed::runner
