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

namespace {

StepTypeInfo Registered(StepTypeInfo info) {
  info.keys.owner = "step type " + info.type;
  info.keys.common = &StepCommonKeys();
  return info;
}

}  // namespace

const KeyTable& StepCommonKeys() {
  static const KeyTable keys{
      "every step",
      {{"name", "string", "", kRequired, "letters, digits, _ and -",
        "the step's name: its metrics are <name>.<metric>, its series <name>_*.csv"},
       {"type", "string", "", kRequired, "a step type", "what the step does (the tables below)"}}};
  return keys;
}

const std::vector<StepTypeInfo>& StepTypes() {
  // One line per step type.
  static const std::vector<StepTypeInfo> types = {
      Registered(TrackJointTrajectoryStepType()), Registered(PlanJointPathStepType()),
      Registered(ExecuteTrajectoryStepType()),    Registered(CirclePointCalibrationStepType()),
      Registered(IdentifyEccentricityStepType()), Registered(CalibrateGeometryStepType()),
      Registered(CalibrateComplianceStepType()),  Registered(FollowHeadStepType()),
      Registered(SummarizeMetricsStepType()),
  };
  return types;
}

const StepTypeInfo* FindStepType(const std::string& type) {
  for (const StepTypeInfo& info : StepTypes()) {
    if (info.type == type) return &info;
  }
  return nullptr;
}

const MetricDoc* FindMetricDoc(const StepTypeInfo& info, const std::string& metric) {
  for (const MetricDoc& doc : info.metrics) {
    const std::string& m = doc.name;
    if (m == metric) return &doc;
    if (!m.empty() && m.back() == '*' && metric.rfind(m.substr(0, m.size() - 1), 0) == 0)
      return &doc;
  }
  return nullptr;
}

bool StepProducesMetric(const StepTypeInfo& info, const std::string& metric) {
  return FindMetricDoc(info, metric) != nullptr;
}

}  // namespace testbed::runner
