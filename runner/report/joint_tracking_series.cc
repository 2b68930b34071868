#include "runner/report/joint_tracking_series.h"

#include "runner/run/run_context.h"

namespace testbed::runner {

Series& AddJointTrackingSeries(RunContext& context, const std::string& step, int joints,
                               const std::vector<std::string>& extra,
                               const std::vector<std::string>& ee_compared) {
  std::vector<std::string> columns = {"time_s"};
  const std::vector<std::string> planned = NumberedColumns("q_planned", joints, "rad");
  const std::vector<std::string> measured = NumberedColumns("q", joints, "rad");
  const std::vector<std::string> errors = NumberedColumns("error", joints, "rad");
  for (const auto* group : {&planned, &measured, &errors})
    columns.insert(columns.end(), group->begin(), group->end());
  columns.push_back("ee_error_mm");
  columns.insert(columns.end(), extra.begin(), extra.end());
  Series& series = context.AddSeries(step, "tracking", columns);

  std::vector<std::string> ee = {"ee_error_mm"};
  ee.insert(ee.end(), ee_compared.begin(), ee_compared.end());
  series.Plot({"End-effector error (mm) over time (s)", "time_s", ee});
  series.Plot({"Joint tracking error, planned - measured (rad)", "time_s", errors});
  std::vector<std::string> paths = planned;
  paths.insert(paths.end(), measured.begin(), measured.end());
  series.Plot({"Joint paths, planned and measured (rad)", "time_s", paths});
  return series;
}

void AppendJointTracking(Series& series, double time_s, const Eigen::VectorXd& q_planned,
                         const Eigen::VectorXd& q, double ee_error_m,
                         const std::vector<double>& extra, std::vector<double>* row) {
  if (!series.enabled()) return;
  row->assign(1, time_s);
  row->insert(row->end(), q_planned.data(), q_planned.data() + q_planned.size());
  row->insert(row->end(), q.data(), q.data() + q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) row->push_back(q_planned[i] - q[i]);
  row->push_back(1e3 * ee_error_m);
  row->insert(row->end(), extra.begin(), extra.end());
  series.Append(*row);
}

}  // namespace testbed::runner
