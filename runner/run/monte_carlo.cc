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

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// Unbiased (n − 1) sample covariance of two equally long series.
double SampleCovariance(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = Mean(a), mb = Mean(b);
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - ma) * (b[i] - mb);
  return sum / static_cast<double>(a.size() - 1);
}

}  // namespace

std::uint64_t TrialSeed(std::uint64_t seed, int trial) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(trial + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

const std::vector<std::string>& SummarySuffixes() {
  static const std::vector<std::string> suffixes = {"mean", "min", "p05", "p50", "p95", "max"};
  return suffixes;
}

void MonteCarloSummary::AddTrial(
    const std::map<std::string, double>& metrics,
    const std::map<std::string, RunContext::EstimationRecord>& estimations,
    const std::map<std::string, RunContext::RatioSample>& ratios) {
  ++trials_;
  for (const auto& [name, value] : metrics) values_[name].push_back(value);
  for (const auto& [step, record] : estimations) {
    Whitened& w = estimations_[step];
    w.parameters = record.errors.size();
    w.sums.push_back((record.errors.array().square() / record.crlb_variances.array()).sum());
  }
  for (const auto& [name, sample] : ratios) ratios_[name].push_back(sample);
}

std::map<std::string, double> MonteCarloSummary::Metrics() const {
  constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % normal quantile
  std::map<std::string, double> out;
  for (const auto& [name, v] : values_) {
    if (static_cast<int>(v.size()) != trials_) continue;  // not produced by every trial
    out[name + ".mean"] = Mean(v);
    out[name + ".min"] = *std::min_element(v.begin(), v.end());
    out[name + ".p05"] = Percentile(v, 0.05);
    out[name + ".p50"] = Percentile(v, 0.50);
    out[name + ".p95"] = Percentile(v, 0.95);
    out[name + ".max"] = *std::max_element(v.begin(), v.end());
  }
  for (const auto& [step, w] : estimations_) {
    const double n = static_cast<double>(w.sums.size());
    const double p = static_cast<double>(w.parameters);
    const double mean = Mean(w.sums);
    // Spread of the mean of the per-trial sums; one trial: that of χ²_p.
    const double se =
        w.sums.size() > 1 ? std::sqrt(SampleCovariance(w.sums, w.sums) / n) : std::sqrt(2.0 * p);
    out[step + ".efficiency"] = p / mean;
    out[step + ".efficiency_ci95_low"] = p / (mean + kZ95 * se);
    out[step + ".efficiency_ci95_high"] = p / std::max(mean - kZ95 * se, 1e-3 * mean);
    out[step + ".trials"] = n;
  }
  for (const auto& [name, samples] : ratios_) {
    if (static_cast<int>(samples.size()) != trials_) continue;
    std::vector<double> a, b;
    for (const RunContext::RatioSample& s : samples) {
      a.push_back(s.numerator_ms);
      b.push_back(s.denominator_ms);
    }
    const double ma = Mean(a), mb = Mean(b);
    const double ratio = std::sqrt(ma / mb);
    out[name] = ratio;
    if (samples.size() < 2) continue;
    // Delta method: var(log(ā / b̄)) ≈ (s_a²/ā² + s_b²/b̄² − 2 s_ab/(ā b̄)) / n;
    // the ratio of RMS is the square root, so half the log.
    const double n = static_cast<double>(samples.size());
    const double var_log =
        (SampleCovariance(a, a) / (ma * ma) + SampleCovariance(b, b) / (mb * mb) -
         2.0 * SampleCovariance(a, b) / (ma * mb)) /
        n;
    const double half_width = 0.5 * kZ95 * std::sqrt(std::max(var_log, 0.0));
    out[name + "_ci95_low"] = ratio * std::exp(-half_width);
    out[name + "_ci95_high"] = ratio * std::exp(half_width);
  }
  return out;
}

}  // namespace testbed::runner
