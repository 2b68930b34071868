// What `testbed describe plan_joint_path` prints; the parser is checked
// against it.
#include "planning/joint_space_planner.h"
#include "runner/steps/step_docs.h"

namespace testbed::runner {
namespace {

// enum{rrt|rrt_connect|…} from the planners offered (planner_factory.h).
std::string PlannerEnum() { return "enum{" + planning::PlannerTypeNames("|") + "}"; }

}  // namespace

std::vector<KeyDoc> PlanJointPathKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots",
       "the robot to plan for"},
      {"start_m", "vector[3]", "m", kRequired, "in [-5, 5]",
       "flange start position, world frame (solved by IK)"},
      {"goal_m", "vector[3]", "m", kRequired, "in [-5, 5]; >= 1 mm from start_m",
       "flange goal position, world frame (solved by IK)"},
      {"ee_rpy_rad", "vector[3]", "rad", "(the flange orientation at the home pose)", "in [-7, 7]",
       "flange orientation at start and goal (roll, pitch, yaw about fixed axes)"},
      {"model", "string", "", "", "an earlier step that published a kinematic chain",
       "plan with that step's calibrated chain; absent: the nominal chain at the nominal base"},
      {"planner", PlannerEnum(), "", "(rrt_connect)", "",
       "the OMPL planner (planning/planner_factory.h: the deterministic ones of OMPL 1.5)"},
      {"range_rad", "number", "rad", "0", ">= 0",
       "longest tree edge; 0 lets OMPL choose (0.2 × the space's extent)"},
      {"goal_bias", "number", "", "0.05", "in [0, 1]",
       "probability of sampling the goal (RRT, RRT*)"},
      {"motion_resolution_rad", "number", "rad", "0.02", "in [0.0001, 0.5]",
       "joint-space step at which motions are collision-checked"},
      {"rrt_star_iterations", "integer", "", "5000", "in [1, 1e+07]",
       "RRT* stops after this many iterations (and needs an exact solution)"},
      {"optimization_checks", "integer", "", "100000", "in [1, 1e+10]",
       "the other anytime planners (rrt_sharp, rrtx_static) stop this many validity checks "
       "after their first exact solution"},
      {"max_validity_checks", "integer", "", "2000000", "in [1, 1e+10]",
       "every planner gives up after this many state-validity checks (the deterministic budget)"},
      {"failsafe_time_s", "number", "s", "120", "in [0.1, 3600]",
       "wall-clock failsafe only: reaching it is an error, never a result"},
      {"padding_m", "number", "m", "0.01", "in [0, 0.2]",
       "safety margin added to every robot shape in the planner's checks against obstacles (not to "
       "self-collision or the clearance metrics)"},
      {"shortcut_iterations", "integer", "", "200", "in [0, 1e+06]",
       "random shortcutting attempts"},
      {"bezier_blend_fraction", "number", "", "0.45", "in (0, 0.5]",
       "fraction of each segment blended by a Bézier corner (re-checked for collisions)"},
      {"velocity_scale", "number", "", "1", "in (0, 1]",
       "fraction of the robot's joint velocity limits the time parameterization uses"},
      {"acceleration_scale", "number", "", "1", "in (0, 1]",
       "fraction of the robot's joint acceleration limits the time parameterization uses"},
      {"dt_s", "number", "s", "0.01", "in [0.001, 0.1]",
       "sampling period of the planned trajectory"},
  };
}

std::vector<MetricDoc> PlanJointPathMetrics() {
  return {
      {"path_length_raw_rad", "rad",
       "joint-space length (sum of segment norms) of the planner's path"},
      {"path_length_shortcut_rad", "rad", "its length after random shortcutting"},
      {"path_length_final_rad", "rad", "the length of the smoothed, time-parameterized path"},
      {"final_to_raw_length_ratio", "", "path_length_final_rad / path_length_raw_rad"},
      {"min_clearance_mm", "mm",
       "smallest distance between the exact (unpadded) shapes of the moving links and any "
       "obstacle over the final samples, on the model the plan was made with; 0 without "
       "obstacles",
       true},
      {"min_self_distance_mm", "mm",
       "smallest distance between the checked pairs of links (non-adjacent, except pairs that "
       "touch at the home pose) over the final samples",
       true},
      {"duration_s", "s", "duration of the time-parameterized trajectory"},
      {"raw_waypoints", "", "number of waypoints of the planner's path"},
      {"validity_checks", "", "state-validity checks the planner used"},
      {"smoothing_fallbacks", "", "corners kept sharp because every Bézier blend of them collided"},
      {"max_velocity_ratio", "",
       "largest |dq| / (velocity_scale · dq_max) over samples and joints (<= 1 when the limits "
       "hold)"},
      {"max_acceleration_ratio", "",
       "largest |ddq| / (acceleration_scale · ddq_max) over samples and joints"},
  };
}

}  // namespace testbed::runner
