#pragma once
// Time-of-flight range sensors of the camera platform (seed 004 §2.6–2.7,
// §3.1): ST VL6180X modules read one after the other through an I²C
// multiplexer. Each sensor wraps a MuJoCo rangefinder (which measures along
// its site's +z, returns −1 on no hit and ignores its own body's geoms) and
// adds what the real sensor does: its own sampling schedule and ranging
// latency, range limits (no target beyond them), 1 mm resolution, Gaussian
// noise, occasional gross outliers, and disconnection (a nudged wire, §5.1).
// MuJoCo's own sensor noise is not seedable, so all randomness here comes
// from a std::mt19937_64 seeded from the run's RNG.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace testbed::sim {

struct Vl6180xOptions {
  double min_range_m = 0.0;          ///< readings are clipped up to this
  double max_range_m = 0.150;        ///< beyond (or no hit): "range overflow", no target
  double resolution_m = 0.001;       ///< the result register counts millimetres
  double noise_sigma_m = 0.001;      ///< Gaussian noise before quantisation
  double outlier_probability = 0.0;  ///< per sample
  double outlier_min_m = 0.010;      ///< gross error magnitude, uniform in [min, max],
  double outlier_max_m = 0.050;      ///< random sign
  double update_rate_hz = 50.0;      ///< samples per second
  double phase_s = 0.0;              ///< time of the first sample
  double latency_s = 0.008;  ///< ranging time: sample available this long after it was taken
  /// From this time on the sensor no longer answers (I²C error).
  double disconnect_time_s = std::numeric_limits<double>::infinity();

  bool IsValid(std::string* why) const;
};

/// Timing of VL6180X single-shot ranging, polled one sensor after the other
/// on one I²C bus through a multiplexer, as seed 004 §3.1 does it (start a
/// measurement, poll its status register, read the result, clear the
/// interrupt, then the next sensor). Figures from ST's datasheet DocID026171
/// (Rev 6) §2.11.2: pre-calibration 3.2 ms before every measurement; the range
/// convergence time depends on the target (Table 7: 4.35 ms for a 3 %
/// reflective target at 50 mm, shorter for brighter ones; 1.0 ms is assumed
/// for skin or styrofoam at 30–60 mm); readout averaging 1.3 ms +
/// 0.0645 ms × READOUT__AVERAGING_SAMPLE_PERIOD (default 48) = 4.4 ms.
/// The bus time per sensor is our estimate for a Raspberry Pi's default
/// 100 kHz I²C clock (9 bits per byte): multiplexer select (2 bytes), start
/// (4), two status polls on average (5 each), result read (5), interrupt clear
/// (4): 25 bytes ≈ 2.3 ms; the thesis does not state its clock.
struct Vl6180xTiming {
  double pre_calibration_s = 3.2e-3;
  double convergence_s = 1.0e-3;
  double readout_averaging_s = 4.4e-3;
  double bus_overhead_s = 2.3e-3;  ///< I²C traffic per sensor and measurement

  /// Time one sensor occupies the bus: ranging plus bus traffic.
  double SlotTime() const {
    return pre_calibration_s + convergence_s + readout_averaging_s + bus_overhead_s;
  }
  bool IsValid(std::string* why) const;
};

/// The sampling schedule of `count` sensors polled in turn (order: slot i
/// belongs to sensor poll_order[i]): each samples once per count·SlotTime();
/// its range is that of the target in the middle of its convergence, and it
/// is published when its slot ends. Sets update_rate_hz, phase_s and
/// latency_s of `options` (one per sensor); throws std::invalid_argument on
/// an invalid timing or an order that is not a permutation of 0…count−1.
void ApplyPollingSchedule(const Vl6180xTiming& timing, const std::vector<int>& poll_order,
                          std::vector<Vl6180xOptions>* options);

enum class TofStatus { kOk, kNoTarget, kDisconnected };

/// What the driver reports for one sensor: the newest completed sample.
struct TofReading {
  double range_m = 0.0;
  TofStatus status = TofStatus::kDisconnected;
  double stamp_s = -1.0;  ///< when the published sample was taken; < 0 none yet
};

class Vl6180xArray {
 public:
  /// `sensor_names`: MuJoCo rangefinder sensors; one Options per sensor.
  /// Throws std::invalid_argument on an unknown or non-rangefinder sensor or
  /// invalid options.
  Vl6180xArray(const mjModel* model, const std::vector<std::string>& sensor_names,
               std::vector<Vl6180xOptions> options, std::uint64_t seed);

  int size() const { return static_cast<int>(sensors_.size()); }
  /// Advances every sensor's schedule to `time_s`, sampling MuJoCo's current
  /// sensordata (call after each physics step).
  void Update(const mjData* data, double time_s);
  const TofReading& reading(int i) const { return sensors_[static_cast<size_t>(i)].published; }
  /// MuJoCo's noise-free range (m, −1 on no hit): the truth, for scoring.
  double TrueRange(const mjData* data, int i) const;
  const Vl6180xOptions& options(int i) const { return sensors_[static_cast<size_t>(i)].options; }

 private:
  struct Sensor {
    Vl6180xOptions options;
    int adr = -1;  // into mjData::sensordata
    double next_sample_s = 0.0;
    bool pending = false;
    TofReading pending_reading;
    double pending_release_s = 0.0;
    TofReading published;
  };
  TofReading Sample(const Sensor& sensor, double truth, double time_s);

  std::vector<Sensor> sensors_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace testbed::sim
