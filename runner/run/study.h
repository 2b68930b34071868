#pragma once
// A study: a scenario run on every point of a sweep grid (the scenario's
// `sweep:` block and `--sweep` options), each point Monte Carlo trials of it.
//
// Every point runs the same trial seeds (common random numbers): trial k of
// every point draws the same injected errors, placements and noise where the
// swept value does not change what is drawn, so that differences between
// points are the swept value's and not the draws'.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runner/scenario/scenario.h"

namespace testbed::runner {

/// How a study was asked for; a partial result (--shard) records it so that
/// `testbed merge` rebuilds exactly the same study.
struct StudyRequest {
  std::string file;                    ///< the scenario file
  std::vector<std::string> overrides;  ///< --set key.path=value
  std::vector<std::string> sweeps;     ///< --sweep key.path=v1,v2,…
  std::optional<std::uint64_t> seed;   ///< --seed
  std::optional<int> trials;           ///< --trials
};

struct StudyPoint {
  std::vector<std::string> values;  ///< one per axis, YAML texts
  Scenario scenario;                ///< the scenario with those values applied
  std::uint64_t seed = 0;           ///< the run seed of this point
};

struct Study {
  StudyRequest request;
  Scenario base;                   ///< the scenario without sweep values applied
  std::vector<SweepAxis> axes;     ///< the block's axes, --sweep replacing or adding
  std::vector<StudyPoint> points;  ///< the grid, first axis outermost
  int trials = 1;
  /// Monte Carlo summaries (<metric>.mean, …) rather than one run's values:
  /// the scenario declares monte_carlo trials > 1, or trials > 1.
  bool monte_carlo = false;

  int jobs() const { return static_cast<int>(points.size()) * trials; }
  /// The seed of trial `trial` of point `point`: the point's seed itself for
  /// a single run, else TrialSeed(point seed, trial).
  std::uint64_t TrialSeedOf(int point, int trial) const;
};

/// Parses "key.path=v1,v2,…" (YAML scalars, no commas inside one) or
/// "key.path=[v1, v2, …]" (a YAML list: any values, e.g. positions
/// [[0.4, 0.2, 0.5], [0.4, -0.2, 0.5]]). Throws std::invalid_argument naming
/// the option.
SweepAxis ParseSweepOption(const std::string& option);

/// The largest sweep grid a study takes: every point is a scenario load
/// before anything runs, and points × trials (≤ 100,000) must stay an int
/// job count. Larger studies split into several (or shard a Monte Carlo).
constexpr size_t kMaxStudyPoints = 10000;

/// Loads the scenario and every point of its grid (so that a bad value
/// anywhere is reported before anything runs). Throws ScenarioError or
/// std::invalid_argument with one message (a grid over kMaxStudyPoints is
/// refused before any point is loaded).
Study PlanStudy(const StudyRequest& request);

}  // namespace testbed::runner
