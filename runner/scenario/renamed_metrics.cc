#include "runner/scenario/renamed_metrics.h"

namespace testbed::runner {
namespace {

struct Renamed {
  const char* step_type;
  const char* old_name;
  const char* new_name;
};

// Oldest first; an entry is never removed.
constexpr Renamed kRenamed[] = {
    // 2026-12-18: the predicted design ratios named as the design issue names them.
    {"calibrate_geometry", "rms_ratio_random_vs_optimal_predicted",
     "predicted_rms_ratio_random_vs_optimal"},
    {"calibrate_geometry", "rms_ratio_test_pose_vs_optimal_predicted",
     "predicted_rms_ratio_test_pose_vs_optimal"},
};

}  // namespace

std::string CurrentMetricName(const std::string& step_type, const std::string& name) {
  for (const Renamed& r : kRenamed) {
    if (step_type != r.step_type) continue;
    const std::string old_name = r.old_name;
    if (name == old_name) return r.new_name;
    // With a summary suffix (.mean, .p95, …).
    if (name.size() > old_name.size() && name.compare(0, old_name.size(), old_name) == 0 &&
        name[old_name.size()] == '.') {
      return r.new_name + name.substr(old_name.size());
    }
  }
  return "";
}

}  // namespace testbed::runner
