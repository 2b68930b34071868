#pragma once
// circle_point_calibration against the injected truth: the true Table 3
// (the simulated robot's geometry), the protocol's limit (the same analysis
// of the target's true positions at the kept readings, no tracker noise: it
// differs from the injected table by what the table absorbs of motion that
// is not a fixed geometry, and from the identified one by tracker noise
// alone), and the models' true position errors at the workspace poses.

#include <optional>
#include <string>
#include <vector>

#include "calib/circle_point_pipeline.h"
#include "runner/score/workspace_scores.h"
#include "runner/steps/calibration/circle_point_protocol.h"

namespace testbed::runner {
class Truth;
}

namespace testbed::runner::score {

struct CirclePointTruthScore {
  std::vector<calib::TableRow> injected_rows;  ///< Table3Rows of the true chain
  std::vector<calib::TableRow> limit_rows;     ///< the protocol's limit
  /// At the workspace poses (when measured): the target's true positions in
  /// the true tracker frame, and each model's scores.
  std::vector<Eigen::Vector3d> workspace_true_M;
  std::optional<WorkspaceScore> workspace_nominal, workspace_cp;
};

/// Scores `summary` (estimated from `measured.readings`) for `robot` seen by
/// `tracker`; `nominal` is the robot's nominal chain, `nest_nominal_B` and
/// `fit` the step's.
CirclePointTruthScore ScoreCirclePoint(const Truth& truth, const std::string& robot,
                                       const std::string& tracker,
                                       const models::KinematicChain& nominal,
                                       const std::vector<Eigen::Vector3d>& nest_nominal_B,
                                       const calib::CircleFitOptions& fit,
                                       const MeasuredCirclePoint& measured,
                                       const calib::CirclePointSummary& summary);

}  // namespace testbed::runner::score
