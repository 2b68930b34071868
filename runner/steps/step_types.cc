#include "runner/steps/step_types.h"

#include "runner/steps/track_joint_trajectory_parse.h"

namespace testbed::runner {

const std::vector<StepTypeInfo>& StepTypes() {
  static const std::vector<StepTypeInfo> types = {
      {"track_joint_trajectory",
       "one robot follows joint waypoints under PD (+ feedforward) control",
       TrackJointTrajectoryMetrics(), &ParseTrackJointTrajectory},
  };
  return types;
}

const StepTypeInfo* FindStepType(const std::string& type) {
  for (const StepTypeInfo& info : StepTypes()) {
    if (info.type == type) return &info;
  }
  return nullptr;
}

}  // namespace testbed::runner
