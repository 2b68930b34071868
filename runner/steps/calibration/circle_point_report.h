#pragma once
// What circle_point_calibration reports: the series (every reading's
// residual under both models, the pair-error histogram, the workspace
// poses), Table 3 and Table 4 in the seed's layout beside the seed's own
// figures, and the step's metrics. The truth columns and metrics come only
// with a truth score, the measuring counts only with a measured run: for
// readings from a file they are absent, not zero.

#include <string>

#include "calib/circle_point_pipeline.h"
#include "runner/score/circle_point_scores.h"
#include "runner/steps/calibration/circle_point_protocol.h"
#include "runner/steps/circle_point_step.h"

namespace testbed::runner {

class RunContext;

struct CirclePointOutcome {
  const calib::CirclePointReadings& readings;
  const calib::CirclePointSummary& summary;
  const models::KinematicChain& nominal;
  Eigen::Vector3d reflector_nominal_F;
  const MeasuredCirclePoint* measured = nullptr;        ///< null: readings from a file
  const score::CirclePointTruthScore* truth = nullptr;  ///< null: no truth
  double analysis_ms = 0.0;
};

void ReportCirclePoint(RunContext& context, const std::string& step,
                       const CirclePointConfig& config, const CirclePointOutcome& outcome);

}  // namespace testbed::runner
