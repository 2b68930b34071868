#pragma once
// The series of a joint-space tracking run (track_joint_trajectory,
// execute_trajectory): per control tick the planned and the measured joint
// positions, their difference and the end-effector error, plus columns of
// the step's own (other feedforward modes, clearance).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "runner/report/series.h"

namespace testbed::runner {

class RunContext;

/// Series `<step>_tracking`: time_s, q_planned<i>_rad, q<i>_rad,
/// error<i>_rad (planned − measured), ee_error_mm, then `extra` columns;
/// with plots of the end-effector error (beside it the `extra` columns
/// named in `ee_compared`), the joint errors and the planned vs measured
/// paths.
Series& AddJointTrackingSeries(RunContext& context, const std::string& step, int joints,
                               const std::vector<std::string>& extra = {},
                               const std::vector<std::string>& ee_compared = {});

/// Appends one tick (`ee_error_m` in metres, `extra` in the columns' units).
/// `row` is scratch space reused across ticks.
void AppendJointTracking(Series& series, double time_s, const Eigen::VectorXd& q_planned,
                         const Eigen::VectorXd& q, double ee_error_m,
                         const std::vector<double>& extra, std::vector<double>* row);

}  // namespace testbed::runner
