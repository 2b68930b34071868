#pragma once
// Scores of a follow_head run (follow_head_step.h) from the traces its loop
// records: tracking against the reference the controller took, the head's
// own motion, contact and the safety reaction. What each metric means is
// stated in README.md ("Follow metrics").

#include <Eigen/Core>
#include <string>
#include <vector>

namespace testbed::runner {

class RunContext;

/// Sampled at control ticks from the path's start on (the tracking traces),
/// or at every physics step (contact and distance).
struct FollowTraces {
  std::vector<double> t;                  ///< step time of each tick (s)
  std::vector<Eigen::Vector3d> e_pos;     ///< platform-frame head error vs reference (m)
  std::vector<Eigen::Vector3d> e_rot;     ///< … rotation vector (rad)
  std::vector<Eigen::Vector3d> e_pos0;    ///< … vs the start pose (m)
  std::vector<Eigen::Vector3d> e_rot0;    ///< … (rad)
  /// The head against a platform that never moved from its start pose, vs
  /// the start pose: the baseline (m, rad).
  std::vector<Eigen::Vector3d> e_pos_static;
  std::vector<Eigen::Vector3d> e_rot_static;
  std::vector<Eigen::Vector3d> p_target;  ///< where the platform should be (world, m)
  std::vector<Eigen::Vector3d> p_actual;  ///< where it is (world, m)
  std::vector<Eigen::Vector3d> v_lin;     ///< platform velocity (world, m/s)
  std::vector<Eigen::Vector3d> head_v;    ///< head velocity in its start frame (m/s)
  std::vector<Eigen::Vector3d> head_w;    ///< head angular velocity (rad/s)
  double max_contact_force_N = 0.0;
  double max_contact_force_after_trip_N = 0.0;
  double contact_time_s = 0.0;
  double longest_contact_s = 0.0;  ///< longest uninterrupted contact
  double max_neck_force_N = 0.0;   ///< largest spring force of the neck
  double max_force_estimate_N = 0.0;  ///< largest force the collision detection estimated
  /// Step times of the first contact above the contact limit (truth) and
  /// of the first contact trip (the collision detection); < 0: none.
  double first_contact_s = -1.0;
  double first_contact_detect_s = -1.0;
  double min_head_distance_m = 1e9;  ///< smallest true ToF range while following
  /// Time a true ToF ray missed the head or saw it beyond the sensor's range
  /// while the supervisor had not (yet) tripped.
  double out_of_range_s = 0.0;
  double min_joint_margin_rad = 1e9;
  // The safety event (a disconnection, else the supervisor's trip).
  bool event = false;
  double event_time_s = 0.0;
  double last_moving_time_s = 0.0;
  double stop_distance_m = 0.0;
  double min_distance_after_event_m = 1e9;
};

/// What the scoring needs besides the traces.
struct FollowRunFacts {
  double h_s = 0.004;       ///< control period
  double path_end_s = 0.0;  ///< step time at which the head's motion ends
  double duration_s = 0.0;
  double reference_error_m = 0.0;
  double reference_error_rad = 0.0;
  double reference_distance_m = 0.0;
  double follow_end_s = 1e9;  ///< tracking is scored until this step time
  long joint_limit_hits = 0;
  long rejected_samples = 0;
  long inconsistent_samples = 0;  ///< new samples the head-shape fit found no pose for
  long held_outliers = 0;         ///< new samples explained by holding one sensor's outlier
  long tested_samples = 0;
  double midrange_error_rad = 0.0;
  bool tripped = false;
  bool disconnect = false;
  double trip_time_s = 0.0;  ///< step time of the trip (if tripped)
  int fault_code = 0;        ///< the first trip's control::SafetySupervisor::Fault as an integer
  int trips = 0;             ///< trips in all (tracking may resume after each)
  int resumes = 0;
  double sensor_rate_hz = 0.0;
  double stale_limit_s = 0.0;
};

/// Records every metric of FollowHeadMetrics() that applies.
void ScoreFollowRun(const FollowTraces& traces, const FollowRunFacts& facts,
                    const std::string& step, RunContext& context);

}  // namespace testbed::runner
