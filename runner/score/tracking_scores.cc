#include "runner/score/tracking_scores.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace testbed::runner::score {

double EstimateLag(const std::vector<Eigen::Vector3d>& target,
                   const std::vector<Eigen::Vector3d>& actual, double h, double max_lag_s) {
  const size_t n = std::min(target.size(), actual.size());
  const int max_shift =
      std::min<int>(static_cast<int>(std::lround(max_lag_s / h)), static_cast<int>(n) / 2);
  double best_cost = std::numeric_limits<double>::infinity();
  int best_shift = 0;
  for (int s = 0; s <= max_shift; ++s) {
    const size_t shift = static_cast<size_t>(s);
    double cost = 0;
    for (size_t i = 0; i + shift < n; ++i) cost += (target[i] - actual[i + shift]).squaredNorm();
    cost /= static_cast<double>(n - shift);
    if (cost < best_cost) {
      best_cost = cost;
      best_shift = s;
    }
  }
  return best_shift * h;
}

FastErrorStats FastErrors(const std::vector<Eigen::Vector3d>& e_position,
                          const std::vector<Eigen::Vector3d>& e_rotation, double h,
                          double half_window_s) {
  const size_t n = std::min(e_position.size(), e_rotation.size());
  const size_t half = static_cast<size_t>(std::lround(half_window_s / h));
  FastErrorStats stats;
  double sum_p2 = 0, sum_r2 = 0;
  long count = 0;
  for (size_t i = half; i + half < n; ++i) {
    Eigen::Vector3d avg_p = Eigen::Vector3d::Zero(), avg_r = Eigen::Vector3d::Zero();
    for (size_t j = i - half; j <= i + half; ++j) {
      avg_p += e_position[j];
      avg_r += e_rotation[j];
    }
    avg_p /= static_cast<double>(2 * half + 1);
    avg_r /= static_cast<double>(2 * half + 1);
    stats.max_position = std::max(stats.max_position, (e_position[i] - avg_p).norm());
    sum_p2 += (e_position[i] - avg_p).squaredNorm();
    sum_r2 += (e_rotation[i] - avg_r).squaredNorm();
    ++count;
  }
  const double samples = static_cast<double>(std::max(count, 1L));
  stats.rms_position = std::sqrt(sum_p2 / samples);
  stats.rms_orientation = std::sqrt(sum_r2 / samples);
  return stats;
}

double PeakAcceleration(const std::vector<Eigen::Vector3d>& velocity, double h,
                        double difference_s) {
  const size_t k = static_cast<size_t>(std::max(1L, std::lround(difference_s / h)));
  double peak = 0;
  for (size_t i = k; i < velocity.size(); ++i) {
    peak = std::max(peak, (velocity[i] - velocity[i - k]).norm() / (static_cast<double>(k) * h));
  }
  return peak;
}

int Reversals(const std::vector<double>& x, double band) {
  int state = 0;
  int count = 0;
  for (double v : x) {
    const int s = v > band ? 1 : (v < -band ? -1 : 0);
    if (s != 0 && state != 0 && s != state) ++count;
    if (s != 0) state = s;
  }
  return count;
}

}  // namespace testbed::runner::score
