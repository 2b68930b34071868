#pragma once
// Monte Carlo over a scenario: the same scenario repeated with new seeded
// draws (injected errors, placements, noise), summarised per metric and, for
// estimators, as an efficiency of the whitened errors (each parameter's error
// divided by its Cramér–Rao σ, so that metres and radians do not add).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "runner/run/run_context.h"

namespace testbed::runner {

/// Seed of trial `trial` (0-based) of a Monte Carlo started from `seed`
/// (SplitMix64, so that neighbouring trials are unrelated).
std::uint64_t TrialSeed(std::uint64_t seed, int trial);

/// Suffixes of the summary metrics: <metric>.mean, .p05, .p50, .p95, .max.
const std::vector<std::string>& SummarySuffixes();

/// Accumulates trials and produces the summary metrics.
class MonteCarloSummary {
 public:
  void AddTrial(const std::map<std::string, double>& metrics,
                const std::map<std::string, RunContext::EstimationRecord>& estimations,
                const std::map<std::string, RunContext::RatioSample>& ratios = {});

  /// <metric>.<suffix> for every metric seen in every trial; for steps that
  /// recorded estimates <step>.trials and <step>.efficiency = p / mean over
  /// trials of Σ_i (e_i / σ_CRLB,i)² (1 for an efficient estimator, judged
  /// two-sided: < 1 is a larger error than the bound, > 1 a bound that is not
  /// one) with <step>.efficiency_ci95_low / _high from the spread of the
  /// per-trial sums (normal approximation; with one trial the interval is
  /// the χ²_p one of an efficient estimator); for every recorded ratio
  /// <step>.pooled_<name> and its 95 % interval (delta method on the log of
  /// the ratio of mean squares; from two trials on).
  std::map<std::string, double> Metrics() const;

 private:
  int trials_ = 0;
  std::map<std::string, std::vector<double>> values_;
  // Per trial: Σ_i z_i² of one estimator, and its parameter count.
  struct Whitened {
    std::vector<double> sums;
    long parameters = 0;
  };
  std::map<std::string, Whitened> estimations_;
  std::map<std::string, std::vector<RunContext::RatioSample>> ratios_;
};

}  // namespace testbed::runner
