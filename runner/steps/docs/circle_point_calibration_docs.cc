// What `testbed describe circle_point_calibration` prints; the parser is
// checked against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {
namespace {

// The keys of one sweep; `list` is sweeps or validation_sweeps.
void AddSweepKeys(const std::string& list, std::vector<KeyDoc>* keys) {
  keys->push_back({list + "[].joint", "integer", "", kRequired, "the item's position, from 1",
                   "the joint this sweep turns (sweeps are in joint order)"});
  keys->push_back({list + "[].start_deg", "number", "deg", kRequired, "within the joint limits",
                   "first angle of the sweep, in the `angles` convention"});
  keys->push_back({list + "[].end_deg", "number", "deg", kRequired, "within the joint limits",
                   "last angle of the sweep"});
  keys->push_back({list + "[].points", "integer", "", kRequired, "in [1, 10000]",
                   "readings along the sweep, evenly spaced from start_deg to end_deg"});
  keys->push_back({list + "[].hold_deg", "vector[n]", "deg", "(the home pose)",
                   "joints before the swept one at home",
                   "where the other joints are held during this sweep"});
}

// The keys of a {poses, ranges, speed_percent} block at `key`.
void AddPoseSetKeys(const std::string& key, std::vector<KeyDoc>* keys) {
  keys->push_back({key + ".poses", "integer", "", kRequired, "in [2, 5000]", "poses visited"});
  keys->push_back({key + ".ranges", "enum{swept|full}", "", "swept", "",
                   "swept: each joint within the range the protocol's sweep of it covers; full: "
                   "within the joint limits (minus a 2° margin)"});
  keys->push_back({key + ".speed_percent", "number", "%", "50", "in [0.01, 100]",
                   "transfer speed between the poses, % of the joint speed limits"});
}

}  // namespace

std::vector<KeyDoc> CirclePointCalibrationKeys() {
  std::vector<KeyDoc> keys = {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots, with reflectors",
       "the robot to calibrate"},
      {"tracker", "string", "", kRequired, "a laser_tracker under world.sensors",
       "the tracker that reads the target"},
      {"target_site", "string", "", "(the robot's first reflector site)", "an MJCF site",
       "the site the tracker reads (the active target on the last link)"},
      {"angles", "string", "", "table", "table or a controller_angles name of the robot",
       "the angle convention of start_deg, end_deg, hold_deg: the table's θ, or e.g. the KR5's "
       "kuka_controller (θ2 = −A2, θ3 = −A3)"},
      {"sweeps", "list of map", "", "(required without readings)", "one per joint, in joint order",
       "the measurement protocol (seed 002 Table 2): each joint rotated alone, the others held"},
  };
  AddSweepKeys("sweeps", &keys);
  keys.push_back({"validation_sweeps", "list of map", "", "", "one per joint, in joint order",
                  "hold-out sweeps read once and never fitted: the criterion on them compares "
                  "tests with different samples fairly"});
  AddSweepKeys("validation_sweeps", &keys);
  std::vector<KeyDoc> rest = {
      {"runs", "integer", "", "1", "in [1, 100]",
       "repetitions of each sweep (Table 2's measured points are 2 runs)"},
      {"speed_percent", "number", "%", "3", "in [0.01, 100]",
       "joint speed during the sweeps, % of the speed limit"},
      {"transfer_speed_percent", "number", "%", "20", "in [0.01, 100]",
       "joint speed between sweeps, % of the speed limit"},
      {"settle_s", "number", "s", "0.3", "in [0, 10]", "rest before each reading"},
      {"base_nests", "map", "", kRequired, "",
       "the base frame is measured from nests: sites on the base read by the tracker"},
      {"base_nests.sites", "list of string", "", kRequired, "at least 3 MJCF sites",
       "the nest sites"},
      {"base_nests.nominal_m", "list of vector[3]", "m", kRequired, "one per site",
       "each nest's nominal position in the base frame"},
      {"base_nests.readings", "integer", "", "5", "in [1, 1000]", "tracker readings per nest"},
      {"min_points", "integer", "", "4", "in [3, 1000]",
       "fewest readings a joint's circle is fitted to; fewer is an error (3 points fit any circle "
       "exactly)"},
      {"min_arc_deg", "number", "deg", "20", "in [0, 359]",
       "a shorter swept arc is reported as an ill-conditioned circle"},
      {"max_center_sigma_mm", "number", "mm", "0.5", "> 0",
       "a circle whose centre's σ exceeds this is ill-conditioned"},
      {"monte_carlo_trials", "integer", "", "0", "in [0, 10000]",
       "parametric Monte Carlo of the table's σ: refits on readings redrawn with the tracker's "
       "noise (0: none; gives dh_sigma_* and the |error|/σ metrics)"},
      {"seed_test", "integer", "", "0", "in [0, 6]",
       "which of seed 002's Table 3/4 test columns to print beside the results (0: none)"},
      {"workspace_validation", "map", "", "", "",
       "fresh multi-joint poses read after the protocol and never fitted: where the model is used"},
  };
  keys.insert(keys.end(), rest.begin(), rest.end());
  AddPoseSetKeys("workspace_validation", &keys);
  keys.push_back({"identification_poses", "map", "", "", "",
                  "extra multi-joint poses for identify_eccentricity, which single-joint sweeps "
                  "leave unobservable"});
  AddPoseSetKeys("identification_poses", &keys);
  keys.push_back({"render", "map", "", "", "",
                  "frames of the protocol as it runs, with the tracker beam at each reading",
                  &RenderKeys()});
  keys.push_back({"readings", "string", "", "",
                  "a circle point readings file (calib/circle_point_readings.h)",
                  "analyse these readings (a user's own measurements, or a run's "
                  "readings/<step>.csv) instead of measuring: the sweeps and poses are not "
                  "driven, base_nests' sites need not exist, and nothing is scored against a "
                  "truth (truth-scored metrics are absent)"});
  return keys;
}

std::vector<MetricDoc> CirclePointCalibrationMetrics() {
  const std::string pairs =
      "seed 002 Table 4's criterion: over all pairs of readings, |distance between the two "
      "readings − distance between the model's two positions|";
  return {
      {"points", "", "readings kept (requested minus lost)"},
      {"lost_readings", "",
       "readings the tracker lost (blocked, outside acceptance, out of range)"},
      {"ill_conditioned_circles", "",
       "joint circles fitted with too few points, too short an arc "
       "or too uncertain a centre"},
      {"distance_error_avg_nominal_mm", "mm",
       "mean pair error (" + pairs +
           ") of the nominal model, in-sample (the fitted "
           "readings)"},
      {"distance_error_max_nominal_mm", "mm", "largest pair error of the nominal model, in-sample"},
      {"distance_error_avg_cp_mm", "mm", "mean pair error of the circle point model, in-sample"},
      {"distance_error_max_cp_mm", "mm", "largest pair error of the circle point model, in-sample"},
      {"improvement_pct", "%",
       "100 · (distance_error_avg_nominal − distance_error_avg_cp) / distance_error_avg_cp, "
       "in-sample (the seed's definition)"},
      {"validation_points", "", "hold-out readings (with validation_sweeps)"},
      {"validation_distance_error_avg_nominal_mm", "mm",
       "mean pair error of the nominal model on the hold-out sweeps (never fitted)"},
      {"validation_distance_error_avg_cp_mm", "mm",
       "mean pair error of the circle point model on the hold-out sweeps"},
      {"validation_distance_error_max_cp_mm", "mm",
       "largest pair error of the circle point model on the hold-out sweeps"},
      {"workspace_points", "", "fresh workspace poses read (with workspace_validation)"},
      {"workspace_pair_error_avg_mm", "mm",
       "mean pair error of the circle point model against the readings at the fresh workspace "
       "poses"},
      {"workspace_pair_error_max_mm", "mm",
       "largest pair error of the circle point model at the fresh workspace poses"},
      {"workspace_position_rms_mm", "mm",
       "RMS over the fresh poses of the circle point model's target position vs its noise-free "
       "true position (tracker frame)"},
      {"workspace_position_max_mm", "mm",
       "largest position error of the circle point model at the fresh workspace poses"},
      {"workspace_pair_error_avg_nominal_mm", "mm",
       "mean pair error of the nominal model against the readings at the fresh workspace poses"},
      {"workspace_pair_error_max_nominal_mm", "mm",
       "largest pair error of the nominal model at the fresh workspace poses"},
      {"workspace_position_rms_nominal_mm", "mm",
       "RMS over the fresh poses of the nominal model's target position vs its noise-free true "
       "position (tracker frame)"},
      {"workspace_position_max_nominal_mm", "mm",
       "largest position error of the nominal model at the fresh workspace poses"},
      {"identification_points", "", "identification poses read (with identification_poses)"},
      {"dh_max_abs_error_mm", "mm",
       "largest |identified − injected| over the table's length entries (the injected truth "
       "written as the table)"},
      {"dh_max_abs_error_deg", "deg", "largest |identified − injected| over the angle entries"},
      {"dh_max_error_over_sigma", "",
       "largest |identified − injected| / Monte Carlo σ over the entries (with "
       "monte_carlo_trials)"},
      {"dh_max_noise_error_over_sigma", "",
       "largest |identified − noise-free limit| / σ: the limit is the circle point table fitted to "
       "the noise-free readings, so this is the error due to tracker noise alone"},
      {"dh_absorbed_*", "mm or deg",
       "per entry (<row>_<mm|deg>): noise-free limit − injected, the motion the table absorbs "
       "that is not fixed geometry (eccentricity, rest scatter)"},
      {"dh_error_*", "mm or deg", "per entry (<row>_<mm|deg>): identified − injected"},
      {"dh_sigma_*", "mm or deg", "per entry: the Monte Carlo σ (with monte_carlo_trials)"},
      {"simulated_time_s", "s", "simulated time of the whole protocol"},
  };
}

}  // namespace testbed::runner
