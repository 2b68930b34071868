#include "sim/head_motion.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace testbed::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Eigen::Vector3d RandomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v / v.norm();
}

}  // namespace

bool HeadMotionOptions::IsValid(std::string* why) const {
  const bool finite =
      drift_rate.allFinite() && sway_amplitude.allFinite() && jerk_direction.allFinite();
  if (!(duration_s > 0.0) || !finite) {
    *why = "need duration_s > 0 and finite rates and amplitudes";
    return false;
  }
  if (!(sway_min_hz > 0.0 && sway_max_hz >= sway_min_hz)) {
    *why = "need 0 < sway_min_hz <= sway_max_hz";
    return false;
  }
  if (!(shift_rate_per_s >= 0.0) || !(shift_m >= 0.0) || !(shift_rad >= 0.0) ||
      !(shift_min_s > 0.0 && shift_max_s >= shift_min_s)) {
    *why = "need shift rate, magnitudes >= 0 and 0 < shift_min_s <= shift_max_s";
    return false;
  }
  if (!(turn_every_s >= 0.0) || !(turn_start_s >= 0.0) || !(turn_duration_s > 0.0) ||
      !(turn_hold_s >= 0.0) ||
      (turn_every_s > 0.0 && turn_every_s < 2.0 * turn_duration_s + turn_hold_s)) {
    *why =
        "need turn_duration_s > 0, turn_hold_s >= 0 and turn_every_s 0 or at least one "
        "whole turn (2·duration + hold)";
    return false;
  }
  if (!jerk_times_s.empty() &&
      (!(jerk_direction.norm() > 0.0) || !(jerk_distance_m >= 0.0) || !(jerk_duration_s > 0.0) ||
       !(jerk_hold_s >= 0.0) || !(jerk_return_s > 0.0))) {
    *why = "need a non-zero jerk direction, distance >= 0, durations > 0";
    return false;
  }
  for (double t : jerk_times_s) {
    if (!(t >= 0.0 && t <= duration_s)) {
      *why = "jerk times must lie within the motion's duration";
      return false;
    }
  }
  return true;
}

std::vector<std::string> HeadMotionPresetNames() { return {"rest", "turns", "jerk"}; }

bool HeadMotionPreset(const std::string& name, HeadMotionOptions* o) {
  *o = HeadMotionOptions();
  // Common to every preset: the resting subject (see scenarios/yumi_head_rest.yaml
  // for the published figures these are set against).
  o->duration_s = 180.0;
  // Anchored to the "rest" (head rest) scenario of Richter, Robotized
  // Transcranial Magnetic Stimulation (Springer 2013) §2.3.1: mean speed
  // 1.16 mm/s and 1.9 deg/s, maxima 86 mm/s and 28 deg/s, 16.4 mm and 5.4 deg
  // mean displacement after 30 min. Breathing sway at 12-18 breaths/min
  // carries the mean speeds; posture shifts (a random walk: 2/min of 1.5-3 mm
  // and 0.5-1 deg, expected ≈ 17 mm and 5.8 deg after 30 min with the drift)
  // carry the peaks and most of the displacement; a slow drift of 0.3 mm/min
  // and 0.1 deg/min the rest.
  o->drift_rate << Eigen::Vector3d::Constant(0.3e-3 / 60.0 / std::sqrt(3.0)),
      Eigen::Vector3d::Constant(0.1 * kDeg / 60.0 / std::sqrt(3.0));
  o->sway_amplitude << 0.75e-3, 0.3e-3, 0.75e-3, 1.0 * kDeg, 1.3 * kDeg, 1.0 * kDeg;
  o->shift_rate_per_s = 2.0 / 60.0;
  o->shift_m = 3e-3;
  o->shift_rad = 1.0 * kDeg;
  o->shift_min_s = 0.15;
  o->shift_max_s = 0.5;
  if (name == "rest") return true;
  if (name == "turns") {
    o->duration_s = 60.0;
    o->turn_every_s = 8.0;
    o->turn_yaw_rad = 20.0 * kDeg;
    o->turn_pitch_rad = 10.0 * kDeg;
    o->turn_duration_s = 1.5;
    o->turn_hold_s = 2.0;
    return true;
  }
  if (name == "jerk") {
    o->duration_s = 20.0;
    o->jerk_times_s = {8.0};
    o->jerk_direction = Eigen::Vector3d::UnitX();
    o->jerk_distance_m = 0.04;
    o->jerk_duration_s = 0.75;
    return true;
  }
  return false;
}

HeadMotion::HeadMotion(const HeadMotionOptions& options, std::uint64_t seed) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("HeadMotion: " + why);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Draw every component's numbers in a fixed order, whatever is enabled.
  for (int a = 0; a < 6; ++a) drift_[a] = (u(rng) < 0.5 ? -1.0 : 1.0) * options_.drift_rate[a];
  for (int a = 0; a < 6; ++a) sway_phase_[a] = 2.0 * kPi * u(rng);
  sway_hz_ = options_.sway_min_hz + (options_.sway_max_hz - options_.sway_min_hz) * u(rng);

  std::mt19937_64 shift_rng(rng());
  if (options_.shift_rate_per_s > 0.0) {
    std::exponential_distribution<double> gap(options_.shift_rate_per_s);
    for (double t = gap(shift_rng); t < options_.duration_s; t += gap(shift_rng)) {
      Move m;
      m.start_s = t;
      m.duration_s =
          options_.shift_min_s + (options_.shift_max_s - options_.shift_min_s) * u(shift_rng);
      m.delta.head<3>() = (0.5 + 0.5 * u(shift_rng)) * options_.shift_m * RandomUnit(shift_rng);
      m.delta.tail<3>() = (0.5 + 0.5 * u(shift_rng)) * options_.shift_rad * RandomUnit(shift_rng);
      moves_.push_back(m);
    }
  }
  std::mt19937_64 turn_rng(rng());
  if (options_.turn_every_s > 0.0) {
    int k = 0;
    for (double t = options_.turn_start_s;
         t + 2.0 * options_.turn_duration_s + options_.turn_hold_s <= options_.duration_s;
         t += options_.turn_every_s, ++k) {
      const bool yaw = k % 2 == 0;
      const double amplitude = (0.5 + 0.5 * u(turn_rng)) *
                               (yaw ? options_.turn_yaw_rad : options_.turn_pitch_rad) *
                               (u(turn_rng) < 0.5 ? -1.0 : 1.0);
      Offset6 d = Offset6::Zero();
      d[yaw ? 5 : 4] = amplitude;
      moves_.push_back({t, options_.turn_duration_s, d});
      moves_.push_back(
          {t + options_.turn_duration_s + options_.turn_hold_s, options_.turn_duration_s, -d});
    }
  }
  for (double t : options_.jerk_times_s) {
    Offset6 d = Offset6::Zero();
    d.head<3>() = options_.jerk_distance_m * options_.jerk_direction.normalized();
    moves_.push_back({t, options_.jerk_duration_s, d});
    moves_.push_back(
        {t + options_.jerk_duration_s + options_.jerk_hold_s, options_.jerk_return_s, -d});
  }
  std::stable_sort(moves_.begin(), moves_.end(),
                   [](const Move& a, const Move& b) { return a.start_s < b.start_s; });
}

HeadMotion::Offset6 HeadMotion::OffsetAt(double t_s) const {
  const double t = std::clamp(t_s, 0.0, options_.duration_s);
  Offset6 o = t * drift_;
  for (int a = 0; a < 6; ++a) {
    // Starts at zero offset: sin(ωt + φ) − sin φ.
    o[a] += options_.sway_amplitude[a] *
            (std::sin(2.0 * kPi * sway_hz_ * t + sway_phase_[a]) - std::sin(sway_phase_[a]));
  }
  for (const Move& m : moves_) {
    if (m.start_s > t) break;
    o += QuinticBlend((t - m.start_s) / m.duration_s) * m.delta;
  }
  return o;
}

}  // namespace testbed::sim
