#include "runner/steps/step_types.h"

#include "runner/steps/calibrate_compliance_step.h"
#include "runner/steps/calibrate_geometry_step.h"
#include "runner/steps/summarize_metrics_step.h"
#include "runner/steps/circle_point_step.h"
#include "runner/steps/track_joint_trajectory_step.h"
#include "runner/steps/plan_joint_path_step.h"
#include "runner/steps/execute_trajectory_step.h"
#include "runner/steps/follow_head_step.h"

namespace testbed::runner {

const std::vector<StepTypeInfo>& StepTypes() {
  // One line per step type.
  static const std::vector<StepTypeInfo> types = {
      TrackJointTrajectoryStepType(), CirclePointCalibrationStepType(),
      IdentifyEccentricityStepType(), CalibrateGeometryStepType(),
      SummarizeMetricsStepType(),     PlanJointPathStepType(),
      ExecuteTrajectoryStepType(),    FollowHeadStepType(),
      CalibrateComplianceStepType(),
  };
  return types;
}

const StepTypeInfo* FindStepType(const std::string& type) {
  for (const StepTypeInfo& info : StepTypes()) {
    if (info.type == type) return &info;
  }
  return nullptr;
}

bool StepProducesMetric(const StepTypeInfo& info, const std::string& metric) {
  for (const std::string& m : info.metrics) {
    if (m == metric) return true;
    if (!m.empty() && m.back() == '*' && metric.rfind(m.substr(0, m.size() - 1), 0) == 0)
      return true;
  }
  return false;
}

}  // namespace testbed::runner
