#include "runner/run/study.h"

#include <algorithm>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "runner/run/monte_carlo.h"
#include "runner/scenario/scenario_loader.h"

namespace testbed::runner {

std::uint64_t Study::TrialSeedOf(int point, int trial) const {
  const std::uint64_t seed = points[static_cast<size_t>(point)].seed;
  return monte_carlo ? TrialSeed(seed, trial) : seed;
}

SweepAxis ParseSweepOption(const std::string& option) {
  const std::string label = "--sweep " + option;
  const size_t eq = option.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == option.size()) {
    throw std::invalid_argument(label +
                                ": expected key.path=v1,v2,… (e.g. --sweep "
                                "steps.calibration.poses=20,50,100)");
  }
  SweepAxis axis;
  axis.key = option.substr(0, eq);
  if (option[eq + 1] == '[') {
    // A YAML list of values, each any YAML.
    YAML::Node list;
    try {
      list = YAML::Load(option.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw std::invalid_argument(label + ": the list of values is not valid YAML: " + e.msg);
    }
    if (!list.IsSequence() || list.size() == 0) {
      throw std::invalid_argument(label + ": expected a non-empty YAML list of values");
    }
    for (const YAML::Node& v : list) axis.values.push_back(SweepValueText(v));
    return axis;
  }
  size_t start = eq + 1;
  while (true) {
    const size_t comma = option.find(',', start);
    const std::string text = option.substr(start, comma - start);
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw std::invalid_argument(label + ": value '" + text + "' is not valid YAML: " + e.msg);
    }
    if (text.empty() || !value.IsScalar()) {
      throw std::invalid_argument(label + ": value '" + text +
                                  "' is not a single value (values are separated by commas)");
    }
    axis.values.push_back(text);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return axis;
}

Study PlanStudy(const StudyRequest& request) {
  Study study;
  study.request = request;
  study.base = LoadScenario(request.file, request.overrides);
  study.axes = study.base.sweep;
  for (const std::string& option : request.sweeps) {
    SweepAxis axis = ParseSweepOption(option);
    bool replaced = false;
    for (SweepAxis& a : study.axes) {
      if (a.key == axis.key) {
        a.values = axis.values;
        replaced = true;
      }
    }
    if (!replaced) study.axes.push_back(std::move(axis));
  }
  study.trials = request.trials.value_or(study.base.monte_carlo_trials);
  study.monte_carlo = study.base.monte_carlo_trials > 1 || study.trials > 1;

  size_t grid = 1;
  std::string sizes;
  for (const SweepAxis& a : study.axes) {
    grid = std::min(grid * a.values.size(), kMaxStudyPoints + 1);
    if (!sizes.empty()) sizes += " x ";
    sizes += std::to_string(a.values.size());
  }
  if (grid > kMaxStudyPoints) {
    throw std::invalid_argument("sweep: the grid has more than " + std::to_string(kMaxStudyPoints) +
                                " points (" + sizes +
                                " values); split the study into several runs");
  }

  // Odometer over the axes, the last one fastest.
  std::vector<size_t> index(study.axes.size(), 0);
  while (true) {
    StudyPoint point;
    std::vector<std::string> options;
    for (size_t a = 0; a < study.axes.size(); ++a) {
      point.values.push_back(study.axes[a].values[index[a]]);
      options.push_back(study.axes[a].key + "=" + point.values.back());
    }
    point.scenario =
        study.axes.empty() ? study.base : LoadScenario(request.file, request.overrides, options);
    point.seed = request.seed.value_or(point.scenario.seed);
    study.points.push_back(std::move(point));
    size_t a = study.axes.size();
    while (a > 0 && ++index[a - 1] == study.axes[a - 1].values.size()) index[--a] = 0;
    if (a == 0) break;
  }
  return study;
}

}  // namespace testbed::runner
