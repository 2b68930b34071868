#include "runner/run/monte_carlo.h"

#include <algorithm>
#include <cmath>

namespace testbed::runner {
namespace {

// Linear interpolation between order statistics (type 7, as R and numpy).
double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

std::uint64_t TrialSeed(std::uint64_t seed, int trial) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(trial + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

const std::vector<std::string>& SummarySuffixes() {
  static const std::vector<std::string> suffixes = {"mean", "p05", "p50", "p95", "max"};
  return suffixes;
}

void MonteCarloSummary::AddTrial(
    const std::map<std::string, double>& metrics,
    const std::map<std::string, RunContext::EstimationRecord>& estimations) {
  ++trials_;
  for (const auto& [name, value] : metrics) values_[name].push_back(value);
  for (const auto& [step, record] : estimations) {
    Moments& m = estimations_[step];
    if (m.count == 0) {
      m.sum_squared_error = Eigen::VectorXd::Zero(record.errors.size());
      m.sum_crlb = Eigen::VectorXd::Zero(record.errors.size());
    }
    m.sum_squared_error += record.errors.cwiseAbs2();
    m.sum_crlb += record.crlb_variances;
    ++m.count;
  }
}

std::map<std::string, double> MonteCarloSummary::Metrics() const {
  std::map<std::string, double> out;
  for (const auto& [name, v] : values_) {
    if (static_cast<int>(v.size()) != trials_) continue;  // not produced by every trial
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    out[name + ".mean"] = mean;
    out[name + ".p05"] = Percentile(v, 0.05);
    out[name + ".p50"] = Percentile(v, 0.50);
    out[name + ".p95"] = Percentile(v, 0.95);
    out[name + ".max"] = *std::max_element(v.begin(), v.end());
  }
  for (const auto& [step, m] : estimations_) {
    // An efficient (unbiased, CRLB-attaining) estimator gives 1.
    out[step + ".efficiency"] = m.sum_crlb.sum() / m.sum_squared_error.sum();
    out[step + ".trials"] = m.count;
  }
  return out;
}

}  // namespace testbed::runner
