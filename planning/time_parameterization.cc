#include "planning/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace testbed::planning {
namespace {

// Walks a polyline by increasing arc length without rescanning it.
class PolylineCursor {
 public:
  explicit PolylineCursor(const JointPath& path) : path_(path) {}
  Eigen::VectorXd At(double s) {
    if (s <= 0.0) return path_.front();
    while (k_ + 1 < path_.size()) {
      const double len = (path_[k_ + 1] - path_[k_]).norm();
      if (s <= acc_ + len && len > 0.0) {
        return path_[k_] + ((s - acc_) / len) * (path_[k_ + 1] - path_[k_]);
      }
      acc_ += len;
      ++k_;
    }
    return path_.back();
  }

 private:
  const JointPath& path_;
  size_t k_ = 0;
  double acc_ = 0.0;
};

// Feasible interval of s̈ at ṡ² = x for one grid point; empty if lo > hi.
void AccelerationInterval(const Eigen::VectorXd& d1, const Eigen::VectorXd& d2,
                          const Eigen::VectorXd& a_max, double x, double* lo, double* hi) {
  *lo = -std::numeric_limits<double>::infinity();
  *hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < d1.size(); ++i) {
    const double c = d2[i] * x;
    if (std::abs(d1[i]) < 1e-9) {
      if (std::abs(c) > a_max[i]) {
        *lo = 1.0;
        *hi = -1.0;
        return;
      }
      continue;
    }
    double l = (-a_max[i] - c) / d1[i];
    double h = (a_max[i] - c) / d1[i];
    if (l > h) std::swap(l, h);
    *lo = std::max(*lo, l);
    *hi = std::min(*hi, h);
  }
}

}  // namespace

void DifferentiateSamples(const std::vector<Eigen::VectorXd>& q, double dt_s,
                          std::vector<Eigen::VectorXd>* dq, std::vector<Eigen::VectorXd>* ddq) {
  auto gradient = [dt_s](const std::vector<Eigen::VectorXd>& f, std::vector<Eigen::VectorXd>* out) {
    const size_t n = f.size();
    out->assign(n, Eigen::VectorXd::Zero(n > 0 ? f[0].size() : 0));
    if (n < 2) return;
    (*out)[0] = (f[1] - f[0]) / dt_s;
    (*out)[n - 1] = (f[n - 1] - f[n - 2]) / dt_s;
    for (size_t k = 1; k + 1 < n; ++k) (*out)[k] = (f[k + 1] - f[k - 1]) / (2.0 * dt_s);
  };
  gradient(q, dq);
  if (ddq != nullptr) gradient(*dq, ddq);
}

bool TimeParameterizationOptions::IsValid(std::string* why) const {
  if (!(dt_s > 0.0) || !(grid_step_rad > 0.0) ||
      !(planning_margin > 0.0 && planning_margin <= 1.0)) {
    *why = "dt_s and grid_step_rad must be positive and planning_margin in (0, 1]";
    return false;
  }
  return true;
}

TimeParameterizationResult TimeParameterize(const JointPath& path, const Eigen::VectorXd& dq_max,
                                            const Eigen::VectorXd& ddq_max,
                                            const TimeParameterizationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("TimeParameterize: " + why);
  if (path.empty()) throw std::invalid_argument("TimeParameterize: empty path");
  const Eigen::Index n = path.front().size();
  if (dq_max.size() != n || ddq_max.size() != n || (dq_max.array() <= 0).any() ||
      (ddq_max.array() <= 0).any()) {
    throw std::invalid_argument("TimeParameterize: limits must be positive, one per joint");
  }
  TimeParameterizationResult result;
  result.trajectory.dt_s = options.dt_s;
  const double length = PathLength(path);
  if (length < 1e-12) {
    result.trajectory.q = {path.front(), path.back()};
    return result;
  }
  const Eigen::VectorXd v_lim = options.planning_margin * dq_max;
  const Eigen::VectorXd a_lim = options.planning_margin * ddq_max;

  // Uniform arc-length grid and path derivatives q'(s), q''(s).
  const int N = std::max(2, static_cast<int>(std::ceil(length / options.grid_step_rad)));
  const double h = length / N;
  std::vector<Eigen::VectorXd> P(static_cast<size_t>(N) + 1);
  {
    PolylineCursor cursor(path);
    for (int k = 0; k <= N; ++k) P[static_cast<size_t>(k)] = cursor.At(k * h);
  }
  std::vector<Eigen::VectorXd> d1(P.size()), d2(P.size());
  for (int k = 0; k <= N; ++k) {
    const size_t km = static_cast<size_t>(std::max(0, k - 1));
    const size_t kp = static_cast<size_t>(std::min(N, k + 1));
    const size_t kk = static_cast<size_t>(k);
    d1[kk] = (P[kp] - P[km]) / (static_cast<double>(kp - km) * h);
    if (k == 0 || k == N) {
      d2[kk] = Eigen::VectorXd::Zero(n);
    } else {
      d2[kk] = (P[kp] - 2.0 * P[kk] + P[km]) / (h * h);
    }
  }

  // Maximum ṡ² at each grid point (velocity limits, then bisection on the
  // acceleration feasibility).
  std::vector<double> x_max(P.size());
  for (size_t k = 0; k < P.size(); ++k) {
    double x_v = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (std::abs(d1[k][i]) > 1e-12)
        x_v = std::min(x_v, std::pow(v_lim[i] / std::abs(d1[k][i]), 2));
    }
    double lo, hi;
    AccelerationInterval(d1[k], d2[k], a_lim, x_v, &lo, &hi);
    if (lo <= hi) {
      x_max[k] = x_v;
      continue;
    }
    double a = 0.0, b = x_v;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (a + b);
      AccelerationInterval(d1[k], d2[k], a_lim, m, &lo, &hi);
      (lo <= hi ? a : b) = m;
    }
    x_max[k] = a;
  }

  // Forward (max acceleration) and backward (max deceleration) passes.
  std::vector<double> x(P.size(), 0.0);
  for (size_t k = 0; k + 1 < P.size(); ++k) {
    double lo, hi;
    AccelerationInterval(d1[k], d2[k], a_lim, x[k], &lo, &hi);
    const double next = lo <= hi ? x[k] + 2.0 * h * hi : x[k];
    x[k + 1] = std::clamp(next, 0.0, x_max[k + 1]);
  }
  x.back() = 0.0;
  for (size_t k = P.size() - 1; k > 0; --k) {
    double lo, hi;
    AccelerationInterval(d1[k], d2[k], a_lim, x[k], &lo, &hi);
    const double prev = lo <= hi ? x[k] - 2.0 * h * lo : x[k];
    x[k - 1] = std::min(x[k - 1], std::max(prev, 0.0));
  }

  // Times of the grid points (constant s̈ on each interval).
  std::vector<double> t(P.size(), 0.0);
  for (size_t k = 0; k + 1 < P.size(); ++k) {
    const double v_sum = std::sqrt(x[k]) + std::sqrt(x[k + 1]);
    double dt;
    if (v_sum > 1e-9) {
      dt = 2.0 * h / v_sum;
    } else {
      // Rest to rest over one grid step at the smallest joint acceleration.
      const double a = (a_lim.array() / d1[k].cwiseAbs().array().max(1e-12)).minCoeff();
      dt = 2.0 * std::sqrt(h / a);
    }
    t[k + 1] = t[k] + dt;
  }
  const double T = t.back();

  // Sample every dt (slowed by `scale` ≥ 1), verify, slow down if needed.
  double scale = 1.0;
  for (int round = 0; round < 30; ++round) {
    std::vector<Eigen::VectorXd>& q = result.trajectory.q;
    q.clear();
    PolylineCursor cursor(path);
    size_t k = 0;
    for (long j = 0;; ++j) {
      const double tj = static_cast<double>(j) * options.dt_s / scale;
      if (tj >= T) {
        q.push_back(path.back());
        break;
      }
      while (k + 2 < t.size() && t[k + 1] <= tj) ++k;
      const double tau = tj - t[k];
      const double sdot = std::sqrt(x[k]);
      double sddot = (x[k + 1] - x[k]) / (2.0 * h);
      if (sdot + std::sqrt(x[k + 1]) <= 1e-9) {
        sddot = 2.0 * h / std::pow(t[k + 1] - t[k], 2) * 2.0;  // rest-to-rest stand-in
        const double half = 0.5 * (t[k + 1] - t[k]);
        const double s_loc = tau <= half ? 0.5 * sddot * tau * tau
                                         : h - 0.5 * sddot * std::pow(t[k + 1] - t[k] - tau, 2);
        q.push_back(cursor.At(k * h + std::clamp(s_loc, 0.0, h)));
        continue;
      }
      const double s_loc = std::clamp(sdot * tau + 0.5 * sddot * tau * tau, 0.0, h);
      q.push_back(cursor.At(static_cast<double>(k) * h + s_loc));
    }
    std::vector<Eigen::VectorXd> dq, ddq;
    DifferentiateSamples(q, options.dt_s, &dq, &ddq);
    double rv = 0.0, ra = 0.0;
    for (size_t j = 0; j < q.size(); ++j) {
      rv = std::max(rv, (dq[j].cwiseAbs().array() / dq_max.array()).maxCoeff());
      ra = std::max(ra, (ddq[j].cwiseAbs().array() / ddq_max.array()).maxCoeff());
    }
    result.max_velocity_ratio = rv;
    result.max_acceleration_ratio = ra;
    if (rv <= 1.0 && ra <= 1.0) return result;
    scale *= std::max(rv, std::sqrt(ra)) * 1.02;
    ++result.slowdowns;
  }
  throw std::runtime_error("TimeParameterize: could not meet the limits after 30 slow-downs");
}

}  // namespace testbed::planning
