#pragma once
// How a calibrated model does where the robot will be used: at fresh
// multi-joint poses it was not fitted on. Two scores per model: the seed's
// pair-distance criterion against the tracker readings (what a user can
// check in the cell), and the absolute position error against the
// noise-free truth in the tracker frame (what the model is for).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/circle_point.h"

namespace testbed::runner {
class RunContext;
}

namespace testbed::runner::score {

struct WorkspaceScore {
  calib::DistanceErrors pairs;  ///< vs the readings, all pairs
  double position_rms_m = 0.0;  ///< vs the truth
  double position_max_m = 0.0;
};

/// Scores model positions against readings (pairs) and true positions; all
/// three lists index the same poses. Throws std::invalid_argument on a size
/// mismatch or fewer than two poses.
WorkspaceScore ScoreWorkspace(const std::vector<Eigen::Vector3d>& readings,
                              const std::vector<Eigen::Vector3d>& truth,
                              const std::vector<Eigen::Vector3d>& model);

/// Records <step>.workspace_{pair_error_avg,pair_error_max,position_rms,
/// position_max}<tag>_mm, e.g. tag "" or "_nominal".
void RecordWorkspaceScore(RunContext& context, const std::string& step, const std::string& tag,
                          const WorkspaceScore& score);

/// Records the first two alone: the pair errors against the readings, for a
/// run with no truth (readings from a file).
void RecordWorkspacePairErrors(RunContext& context, const std::string& step, const std::string& tag,
                               const calib::DistanceErrors& pairs);

/// The metric names RecordWorkspaceScore writes for `tag`.
std::vector<std::string> WorkspaceMetricNames(const std::string& tag);

}  // namespace testbed::runner::score
