#pragma once
// Sampling-based planning in the robot's joint space with OMPL's geometric
// planners (planner_factory.h: RRT, seed 001's planner, LaValle 1998;
// RRTConnect, RRT*, RRT#, RRTX, T-RRT, BiT-RRT, EST, BiEST, ProjEST,
// SBL, PDST, FMT*, BFMT*), deterministic for a given seed.
// Wall-clock time never decides the result: a planner that is not anytime
// stops at its first exact solution (FMT* and BFMT* after their samples), RRT*
// after a fixed number of iterations, the other anytime planners a fixed
// number of validity checks after their first exact solution; every planner
// gives up after a budget of state-validity checks; the time limit is only a
// failsafe whose expiry is reported as an error.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace testbed::planning {

enum class PlannerType {
  kRrt,
  kRrtConnect,
  kRrtStar,
  kRrtSharp,
  kRrtXStatic,
  kTrrt,
  kBiTrrt,
  kEst,
  kBiEst,
  kProjEst,
  kSbl,
  kPdst,
  kFmtStar,
  kBfmtStar,
};

/// The planner's name ("rrt", "rrt_connect", …); false if unknown.
bool ParsePlannerType(const std::string& text, PlannerType* type);
const char* PlannerTypeName(PlannerType type);
/// "rrt, rrt_connect, …": every name, for messages and docs.
std::string PlannerTypeNames(const std::string& separator = ", ");

/// True if the robot at q is collision-free.
using StateValidityFn = std::function<bool(const Eigen::VectorXd&)>;

struct PlannerOptions {
  PlannerType type = PlannerType::kRrtConnect;
  /// Longest tree edge (rad); 0 lets OMPL choose (0.2 × the space's extent).
  double range_rad = 0.0;
  /// Probability of sampling the goal (RRT, RRT*).
  double goal_bias = 0.05;
  /// Motions are checked every this many rad (OMPL's resolution is set to
  /// motion_resolution_rad / the space's maximum extent).
  double motion_resolution_rad = 0.02;
  /// RRT* stops after this many iterations (and must have an exact solution).
  int rrt_star_iterations = 5000;
  /// The other anytime planners (RRT#, RRTX) stop this many validity
  /// checks after their first exact solution.
  long optimization_checks = 100'000;
  /// Every planner gives up after this many state-validity checks.
  long max_validity_checks = 2'000'000;
  /// Failsafe only: reaching it is reported as kTimeout, never as a result.
  double failsafe_time_s = 120.0;
  /// Seeds the samplers and the planner's own random stream.
  std::uint32_t seed = 1;

  bool IsValid(std::string* why) const;
};

struct PlanResult {
  enum class Status { kSolved, kInvalidStart, kInvalidGoal, kNoPath, kTimeout };
  Status status = Status::kNoPath;
  std::vector<Eigen::VectorXd> path;  ///< start … goal, collision-free at the resolution
  std::string message;                ///< reason for a failure; planner summary on success
  long validity_checks = 0;           ///< deterministic for a seed
  double planning_time_s = 0.0;       ///< wall clock: a timing, never a metric

  bool solved() const { return status == Status::kSolved; }
};

/// Plans from q_start to q_goal inside the box [q_min, q_max].
PlanResult PlanJointPath(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                         const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max,
                         const StateValidityFn& is_valid, const PlannerOptions& options);

/// Sets OMPL's process-wide seed once (the first call wins) and silences its
/// informational output. PlanJointPath seeds every random stream it uses
/// locally, so this only guards RNGs OMPL creates elsewhere.
void InitOmplOnce(std::uint32_t global_seed = 1);

}  // namespace testbed::planning
