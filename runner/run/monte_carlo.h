#pragma once
// Monte Carlo over a scenario: the same scenario repeated with new seeded
// draws (injected errors, placements, noise), summarised per metric and, for
// estimators, as efficiency = trace(CRLB) / empirical MSE.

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
                const std::map<std::string, RunContext::EstimationRecord>& estimations);

  /// <metric>.<suffix> for every metric seen in every trial, plus
  /// <step>.efficiency and <step>.trials for steps that recorded estimates.
  std::map<std::string, double> Metrics() const;

 private:
  int trials_ = 0;
  std::map<std::string, std::vector<double>> values_;
  struct Moments {
    Eigen::VectorXd sum_squared_error;
    Eigen::VectorXd sum_crlb;
    int count = 0;
  };
  std::map<std::string, Moments> estimations_;
};

}  // namespace testbed::runner
