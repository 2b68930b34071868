#include "runner/score/workspace_scores.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runner/run/run_context.h"

namespace testbed::runner::score {

WorkspaceScore ScoreWorkspace(const std::vector<Eigen::Vector3d>& readings,
                              const std::vector<Eigen::Vector3d>& truth,
                              const std::vector<Eigen::Vector3d>& model) {
  if (readings.size() != truth.size() || readings.size() != model.size() || readings.size() < 2) {
    throw std::invalid_argument("workspace score: " + std::to_string(readings.size()) +
                                " readings, " + std::to_string(truth.size()) + " true and " +
                                std::to_string(model.size()) +
                                " model positions (equal counts, at least 2)");
  }
  WorkspaceScore s;
  s.pairs = calib::PairwiseDistanceErrors(readings, model);
  double ss = 0.0;
  for (size_t k = 0; k < model.size(); ++k) {
    const double e = (model[k] - truth[k]).norm();
    ss += e * e;
    s.position_max_m = std::max(s.position_max_m, e);
  }
  s.position_rms_m = std::sqrt(ss / static_cast<double>(model.size()));
  return s;
}

std::vector<std::string> WorkspaceMetricNames(const std::string& tag) {
  return {"workspace_pair_error_avg" + tag + "_mm", "workspace_pair_error_max" + tag + "_mm",
          "workspace_position_rms" + tag + "_mm", "workspace_position_max" + tag + "_mm"};
}

void RecordWorkspaceScore(RunContext& context, const std::string& step, const std::string& tag,
                          const WorkspaceScore& score) {
  const std::vector<std::string> names = WorkspaceMetricNames(tag);
  const double values[4] = {score.pairs.average_m, score.pairs.max_m, score.position_rms_m,
                            score.position_max_m};
  for (size_t k = 0; k < names.size(); ++k) context.SetMetric(step, names[k], values[k] * 1e3);
}

void RecordWorkspacePairErrors(RunContext& context, const std::string& step, const std::string& tag,
                               const calib::DistanceErrors& pairs) {
  const std::vector<std::string> names = WorkspaceMetricNames(tag);
  context.SetMetric(step, names[0], pairs.average_m * 1e3);
  context.SetMetric(step, names[1], pairs.max_m * 1e3);
}

}  // namespace testbed::runner::score
