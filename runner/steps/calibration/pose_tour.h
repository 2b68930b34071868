#pragma once
// Multi-joint poses for a tracker study: drawn uniformly in a joint box,
// screened on the nominal cell (collision-free, predicted visible to the
// tracker), and put in an order the robot can drive: greedy nearest
// neighbour in time (the slowest joint's travel decides), with a transfer
// through home wherever the straight joint-space move would collide (a pose
// that cannot be reached that way either is left out and counted). Used
// for fresh workspace validation poses and for extra identification poses.

#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "runner/scenario/yaml_reader.h"
#include "runner/steps/calibration/candidate_poses.h"

namespace testbed::runner {

/// `{poses: N, ranges: swept | full, speed_percent: P}`.
struct PoseSetSpec {
  int poses = 0;
  /// swept: each joint within the range the protocol's sweep of it covers;
  /// full: within the joint limits (minus a 2° margin).
  enum class Ranges { kSwept, kFull } ranges = Ranges::kSwept;
  double speed_fraction = 0.5;  ///< of the joint speed limits, between poses
};

/// Reads the block under `key` if present.
std::optional<PoseSetSpec> ReadPoseSetSpec(MapReader& r, const std::string& key);

struct PoseTour {
  std::vector<Eigen::VectorXd> poses;  ///< in visiting order
  std::vector<bool> via_home;          ///< the move to pose k goes through home
  CandidateStats stats;                ///< draws and rejections
  int unreachable = 0;                 ///< drawn poses left out: no collision-free move found
};

/// Draws `count` poses in [lo, hi] on `cell` and orders them from `start`.
/// `dq_max` weighs the joints' travel. Throws std::runtime_error naming
/// `what` if fewer than `count` usable poses come out of 200·count draws.
PoseTour PlanPoseTour(NominalCell& cell, int count, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi, const Eigen::VectorXd& start,
                      const Eigen::VectorXd& home, const Eigen::VectorXd& dq_max,
                      std::mt19937_64& rng, const std::string& what);

}  // namespace testbed::runner
