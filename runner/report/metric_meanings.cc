#include "runner/report/metric_meanings.h"

#include <map>

#include "runner/steps/step_types.h"

namespace testbed::runner {

const std::vector<std::string>& HeadlineMetrics(const std::string& step_type) {
  // Every name must be in its type's metric table (metric_meanings_test).
  static const std::map<std::string, std::vector<std::string>> headlines = {
      {"calibrate_geometry",
       {"position_rms_before_mm", "position_rms_after_true_mm", "position_rms_after_mm",
        "position_rms_after_predicted_mm", "parameter_error_max_sigma"}},
      {"circle_point_calibration",
       {"distance_error_avg_nominal_mm", "distance_error_avg_cp_mm",
        "workspace_position_rms_nominal_mm", "workspace_position_rms_mm"}},
      {"identify_eccentricity",
       {"distance_error_avg_mm", "workspace_position_rms_cp_mm", "workspace_position_rms_mm"}},
      {"calibrate_compliance",
       {"position_rms_payload_before_mm", "position_rms_payload_after_mm",
        "stiffness_error_max_pct", "parameter_error_max_sigma"}},
      {"plan_joint_path", {"path_length_raw_rad", "path_length_final_rad", "min_clearance_mm"}},
      {"execute_trajectory",
       {"joint_rms_gravity_only_rad", "joint_rms_rad", "goal_error_mm", "min_clearance_mm"}},
      {"follow_head",
       {"position_rms_static_mm", "position_rms_mm", "orientation_rms_static_deg",
        "orientation_rms_deg", "max_contact_force_N", "max_contact_force_after_trip_N", "trips"}},
      {"track_joint_trajectory", {"joint_rms_rad", "ee_max_error_mm"}},
  };
  static const std::vector<std::string> none;
  const auto it = headlines.find(step_type);
  return it == headlines.end() ? none : it->second;
}

std::optional<MetricMeaning> MeaningOf(const std::vector<PageStep>& steps,
                                       const std::string& name) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos) return std::nullopt;
  for (const PageStep& step : steps) {
    if (name.compare(0, dot, step.name) != 0 || step.name.size() != dot) continue;
    const StepTypeInfo* info = FindStepType(step.type);
    if (info == nullptr) return std::nullopt;
    MetricMeaning m;
    m.step = &step;
    m.metric = name.substr(dot + 1);
    const MetricDoc* doc = FindMetricDoc(*info, m.metric);
    // A Monte Carlo summary: <metric>.<suffix>.
    if (const size_t last = m.metric.rfind('.'); doc == nullptr && last != std::string::npos) {
      m.summary = m.metric.substr(last + 1);
      m.metric.resize(last);
      doc = FindMetricDoc(*info, m.metric);
    }
    if (doc == nullptr) return std::nullopt;
    m.unit = doc->unit;
    m.definition = doc->definition;
    return m;
  }
  return std::nullopt;
}

}  // namespace testbed::runner
