#include "sim/vl6180x.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::sim {

bool Vl6180xOptions::IsValid(std::string* why) const {
  if (!(min_range_m >= 0.0 && max_range_m > min_range_m)) {
    *why = "need 0 <= min_range_m < max_range_m";
    return false;
  }
  if (!(resolution_m > 0.0) || !(noise_sigma_m >= 0.0)) {
    *why = "need resolution_m > 0 and noise_sigma_m >= 0";
    return false;
  }
  if (!(outlier_probability >= 0.0 && outlier_probability <= 1.0) ||
      !(outlier_min_m >= 0.0 && outlier_max_m >= outlier_min_m)) {
    *why = "need outlier_probability in [0, 1] and 0 <= outlier_min_m <= outlier_max_m";
    return false;
  }
  if (!(update_rate_hz > 0.0) || !(latency_s >= 0.0) || !(latency_s < 1.0 / update_rate_hz) ||
      !(phase_s >= 0.0)) {
    *why = "need update_rate_hz > 0, 0 <= latency_s < 1/update_rate_hz, phase_s >= 0";
    return false;
  }
  return true;
}

bool Vl6180xTiming::IsValid(std::string* why) const {
  if (!(pre_calibration_s >= 0.0) || !(convergence_s >= 0.0) || !(readout_averaging_s >= 0.0) ||
      !(bus_overhead_s >= 0.0) || !(SlotTime() > 0.0) || !std::isfinite(SlotTime())) {
    *why = "timing phases must be finite and >= 0 with a positive sum";
    return false;
  }
  return true;
}

void ApplyPollingSchedule(const Vl6180xTiming& timing, const std::vector<int>& poll_order,
                          std::vector<Vl6180xOptions>* options) {
  std::string why;
  if (!timing.IsValid(&why)) throw std::invalid_argument("VL6180X timing: " + why);
  const size_t n = options->size();
  std::vector<char> seen(n, 0);
  if (poll_order.size() != n) throw std::invalid_argument("poll order must list every sensor once");
  for (int s : poll_order) {
    if (s < 0 || static_cast<size_t>(s) >= n || seen[static_cast<size_t>(s)]) {
      throw std::invalid_argument("poll order must list every sensor once");
    }
    seen[static_cast<size_t>(s)] = 1;
  }
  const double slot = timing.SlotTime();
  // The range is taken mid-convergence, after the pre-calibration.
  const double sample_offset = timing.pre_calibration_s + 0.5 * timing.convergence_s;
  for (size_t k = 0; k < n; ++k) {
    Vl6180xOptions& o = (*options)[static_cast<size_t>(poll_order[k])];
    o.update_rate_hz = 1.0 / (static_cast<double>(n) * slot);
    o.phase_s = static_cast<double>(k) * slot + sample_offset;
    o.latency_s = slot - sample_offset;
  }
}

Vl6180xArray::Vl6180xArray(const mjModel* model, const std::vector<std::string>& sensor_names,
                           std::vector<Vl6180xOptions> options, std::uint64_t seed)
    : rng_(seed) {
  if (options.size() != sensor_names.size()) {
    throw std::invalid_argument("Vl6180xArray: one Options per sensor needed");
  }
  for (size_t i = 0; i < sensor_names.size(); ++i) {
    const int id = mj_name2id(model, mjOBJ_SENSOR, sensor_names[i].c_str());
    if (id < 0) throw std::invalid_argument("no sensor '" + sensor_names[i] + "' in the model");
    if (model->sensor_type[id] != mjSENS_RANGEFINDER) {
      throw std::invalid_argument("sensor '" + sensor_names[i] + "' is not a rangefinder");
    }
    std::string why;
    if (!options[i].IsValid(&why)) {
      throw std::invalid_argument("sensor '" + sensor_names[i] + "': " + why);
    }
    Sensor s;
    s.options = options[i];
    s.adr = model->sensor_adr[id];
    s.next_sample_s = options[i].phase_s;
    sensors_.push_back(s);
  }
}

double Vl6180xArray::TrueRange(const mjData* data, int i) const {
  return data->sensordata[sensors_[static_cast<size_t>(i)].adr];
}

TofReading Vl6180xArray::Sample(const Sensor& sensor, double truth, double time_s) {
  const Vl6180xOptions& o = sensor.options;
  TofReading r;
  r.stamp_s = time_s;
  // Draw every random number on every sample, so that the stream (and thus
  // every other sensor's noise) does not depend on what this one sees.
  const double noise = o.noise_sigma_m * normal_(rng_);
  const bool outlier = uniform_(rng_) < o.outlier_probability;
  const double magnitude = o.outlier_min_m + (o.outlier_max_m - o.outlier_min_m) * uniform_(rng_);
  const double sign = uniform_(rng_) < 0.5 ? -1.0 : 1.0;
  if (truth < 0.0 || truth > o.max_range_m) {
    r.status = TofStatus::kNoTarget;
    r.range_m = o.max_range_m;
    return r;
  }
  double value = truth + noise + (outlier ? sign * magnitude : 0.0);
  value = std::clamp(value, o.min_range_m, o.max_range_m);
  r.range_m = std::round(value / o.resolution_m) * o.resolution_m;
  r.status = TofStatus::kOk;
  return r;
}

void Vl6180xArray::Update(const mjData* data, double time_s) {
  // Half a microsecond of slack against rounding of the physics clock.
  constexpr double kSlack = 5e-7;
  for (size_t i = 0; i < sensors_.size(); ++i) {
    Sensor& s = sensors_[i];
    if (time_s + kSlack >= s.options.disconnect_time_s) {
      s.published.status = TofStatus::kDisconnected;
      s.pending = false;
      continue;
    }
    if (s.pending && time_s + kSlack >= s.pending_release_s) {
      s.published = s.pending_reading;
      s.pending = false;
    }
    if (time_s + kSlack >= s.next_sample_s) {
      s.pending_reading = Sample(s, data->sensordata[s.adr], time_s);
      s.pending_release_s = time_s + s.options.latency_s;
      s.pending = true;
      s.next_sample_s += 1.0 / s.options.update_rate_hz;
      if (s.options.latency_s <= 0.0) {
        s.published = s.pending_reading;
        s.pending = false;
      }
    }
  }
}

}  // namespace testbed::sim
