#pragma once
// The per-axis observer of seed 004 §3.3 ("Kalman filter" with hand-chosen
// gains): states x = (pose of the head in the platform frame along/about one
// axis, velocity of the platform along/about it),
//     ẋ = [0 −1; 0 0]·x + [0; 1]·u,   y = x,
//     dx̂/dt = A·x̂ + B·u + diag(kp, kv)·(x − x̂)           (eq. 2.20),
// discretised by forward differences (eq. 2.21–2.22):
//     x̂_{k+1} = x̂_k + h·(A·x̂_k + B·u_k + K·(x_k − x̂_k)).
// The −1 is there because the velocity measured is the platform's, not the
// head's. A pose sample rejected by the median filter drops the kp term for
// that tick (the estimate then integrates the platform velocity only).

#include <string>

namespace testbed::control {

class AxisKalman {
 public:
  struct Options {
    double kp_per_s = 16.0;  ///< pose gain (1/s); thesis: 16 position, 1 orientation
    double kv_per_s = 2.0;   ///< velocity gain (1/s); thesis: 2 position, 1 orientation
    double h_s = 0.004;      ///< sample period (s); 250 Hz in the thesis

    /// Forward Euler is stable for h·k < 2; we require h·k ≤ 1 (no sign flip).
    bool IsValid(std::string* why) const;
  };

  /// Throws std::invalid_argument if the options are invalid.
  explicit AxisKalman(Options options);

  void Reset(double pose, double velocity) {
    pose_ = pose;
    velocity_ = velocity;
  }
  /// One step of eq. 2.22 with the pose sample (ignored if !pose_valid), the
  /// measured platform velocity and the control signal (platform acceleration).
  void Update(double pose_measured, bool pose_valid, double velocity_measured, double u);

  double pose() const { return pose_; }
  double velocity() const { return velocity_; }
  const Options& options() const { return options_; }

 private:
  Options options_;
  double pose_ = 0.0;
  double velocity_ = 0.0;
};

}  // namespace testbed::control
