#include "runner/score/circle_point_scores.h"

#include "runner/world/truth.h"
#include "sim/actual_geometry.h"

namespace testbed::runner::score {

CirclePointTruthScore ScoreCirclePoint(const Truth& truth, const std::string& robot,
                                       const std::string& tracker,
                                       const models::KinematicChain& nominal,
                                       const std::vector<Eigen::Vector3d>& nest_nominal_B,
                                       const calib::CircleFitOptions& fit,
                                       const MeasuredCirclePoint& measured,
                                       const calib::CirclePointSummary& summary) {
  CirclePointTruthScore s;
  const sim::ActualGeometry* geometry = truth.Geometry(robot);
  s.injected_rows = calib::Table3Rows(geometry ? geometry->chain : nominal);
  const Eigen::Isometry3d X_SW = truth.TrackerStation(tracker).inverse();
  std::vector<calib::JointSweep> true_sweeps = measured.readings.sweeps;
  for (size_t j = 0; j < true_sweeps.size(); ++j) {
    for (size_t k = 0; k < true_sweeps[j].p_M.size(); ++k)
      true_sweeps[j].p_M[k] = X_SW * measured.sweeps_true_W[j][k];
  }
  std::vector<Eigen::Vector3d> nests_true_M;
  for (const Eigen::Vector3d& p : measured.nests_true_W) nests_true_M.push_back(X_SW * p);
  const Eigen::Isometry3d X_MB_true = calib::FitFrameFromPoints(nest_nominal_B, nests_true_M);
  s.limit_rows = calib::Table3Rows(
      calib::AnalyseCirclePoint(true_sweeps, X_MB_true, nominal, fit).model.chain);
  if (summary.workspace) {
    for (const Eigen::Vector3d& p_W : measured.workspace_true_W)
      s.workspace_true_M.push_back(X_SW * p_W);
    const calib::PosePoints& ws = measured.readings.workspace;
    s.workspace_nominal = ScoreWorkspace(ws.p_M, s.workspace_true_M, summary.workspace->nominal_M);
    s.workspace_cp = ScoreWorkspace(ws.p_M, s.workspace_true_M, summary.workspace->cp_M);
  }
  return s;
}

}  // namespace testbed::runner::score
