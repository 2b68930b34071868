#include "control/discrete_pd.h"

#include <cmath>
#include <stdexcept>

namespace testbed::control {

PdGains PolePlacementGains(double pole_rad_s, double N, double gain_factor) {
  if (!(pole_rad_s > 0.0)) {
    throw std::invalid_argument("PolePlacementGains: the pole magnitude c must be positive, got " +
                                std::to_string(pole_rad_s));
  }
  PdGains g;
  g.K = gain_factor * pole_rad_s * pole_rad_s;
  g.Td_s = 2.0 / pole_rad_s;
  g.N = N;
  return g;
}

bool DiscretePd3::Options::IsValid(std::string* why) const {
  if (!(h_s > 0.0)) {
    *why = "h_s must be positive";
    return false;
  }
  if (!(gains.K >= 0.0) || !(gains.Td_s >= 0.0) || !(gains.N > 0.0)) {
    *why = "need K >= 0, Td >= 0, N > 0";
    return false;
  }
  return true;
}

DiscretePd3::DiscretePd3(Options options) : options_(options) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("DiscretePd3: " + why);
  const PdGains& g = options_.gains;
  const double denom = g.Td_s + g.N * options_.h_s;
  ad_ = g.Td_s / denom;
  bd_ = g.K * g.Td_s * g.N / denom;
}

void DiscretePd3::Reset() {
  d_.setZero();
  e_prev_.setZero();
  first_ = true;
}

Eigen::Vector3d DiscretePd3::Update(const Eigen::Vector3d& e) {
  if (first_) {
    e_prev_ = e;
    first_ = false;
  }
  d_ = ad_ * d_ + bd_ * (e - e_prev_);
  e_prev_ = e;
  return options_.gains.K * e + d_;
}

}  // namespace testbed::control
