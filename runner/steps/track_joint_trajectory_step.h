#pragma once
// Runs a `track_joint_trajectory` step and scores it.

#include "runner/run/run_context.h"
#include "runner/scenario/scenario.h"

namespace testbed::runner {

/// Drives the step's robot along its waypoints and records joint and
/// end-effector tracking errors (RMS and max over every control tick), with
/// the end-effector error measured on the true simulated flange against the
/// nominal model's flange at the reference.
void RunTrackJointTrajectory(const std::string& step_name, const TrackJointTrajectoryStep& step,
                             RunContext& context);

}  // namespace testbed::runner
