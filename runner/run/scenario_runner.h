#pragma once
// Runs one validated scenario end to end: world, steps, expectations, report.

#include <cstdint>
#include <optional>
#include <string>

#include "runner/report/report.h"
#include "runner/scenario/scenario.h"

namespace testbed::runner {

struct RunOptions {
  std::string out_dir;                ///< report.json, timings.json, frames/
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  bool render = true;                 ///< false: skip every render block
  std::optional<int> trials;          ///< overrides the scenario's monte_carlo.trials
  bool show_progress = true;          ///< on a terminal only
};

/// Checks what LoadScenario cannot: the model loads and holds every robot the
/// scenario names. Throws std::runtime_error (or MujocoError) with the reason.
void CheckScenarioAgainstModel(const Scenario& scenario);

/// Runs the scenario and writes DIR/report.json (atomically), DIR/timings.json
/// and DIR/frames/. Throws on a run that cannot complete; no report.json is
/// left behind then (a stale one from an earlier run is removed first).
Report RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace testbed::runner
