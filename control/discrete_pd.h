#pragma once
// Discrete PD controller of seed 004 §2.3 with pole placement of §3.3.
//   P(t_k) = K·e(t_k)                                              (eq. 2.13)
//   D(t_k) = Td/(Td + N·h)·D(t_{k−1}) + K·Td·N/(Td + N·h)·(e(t_k) − e(t_{k−1}))   (eq. 2.16)
//   u = P + D.
// For the double integrator P(s) = −1/s² (eq. 3.1) a double closed-loop pole
// at s = −c needs k = −c², Td = 2/c (§3.3); with e = y − y_r (the sign that
// makes u the platform's acceleration) the gain is K = c². For orientation
// the 2 of eq. 2.10 is folded into the gain: K = 2c².

#include <Eigen/Core>
#include <string>

namespace testbed::control {

/// Gains of one PD loop.
struct PdGains {
  double K = 1.0;     ///< proportional gain (1/s² for acceleration output)
  double Td_s = 1.0;  ///< derivative time (s)
  double N = 10.0;    ///< derivative filter: high-frequency gain limit
};

/// k = c², Td = 2/c for a double pole at −c (rad/s), times `gain_factor`
/// (1 for position, 2 for the quaternion-log orientation error).
PdGains PolePlacementGains(double pole_rad_s, double N, double gain_factor = 1.0);

/// A 3-channel PD with the filtered derivative of eq. 2.16.
class DiscretePd3 {
 public:
  struct Options {
    PdGains gains;
    double h_s = 0.004;
    bool IsValid(std::string* why) const;
  };
  /// Throws std::invalid_argument if the options are invalid.
  explicit DiscretePd3(Options options);

  /// Control signal for the error e(t_k); the first call after Reset() uses
  /// e(t_{k−1}) = e(t_k) (no derivative kick).
  Eigen::Vector3d Update(const Eigen::Vector3d& e);
  void Reset();
  const Options& options() const { return options_; }

 private:
  Options options_;
  double ad_ = 0.0;  // Td/(Td + N h)
  double bd_ = 0.0;  // K Td N/(Td + N h)
  Eigen::Vector3d d_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_prev_ = Eigen::Vector3d::Zero();
  bool first_ = true;
};

}  // namespace testbed::control
