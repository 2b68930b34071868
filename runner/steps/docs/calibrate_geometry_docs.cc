// What `testbed describe calibrate_geometry` prints; the parser is checked
// against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> CalibrateGeometryKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots, with reflectors",
       "the robot to calibrate"},
      {"tracker", "string", "", kRequired, "a laser_tracker under world.sensors",
       "the tracker that measures the reflectors"},
      {"reflectors", "integer", "", "1", "(in [1, the robot's reflector sites])",
       "how many of the robot's reflector sites are used (the first N). At each pose the tracker "
       "reads those predicted visible from it (unobstructed; a static reflector also inside its "
       "acceptance cone, so with the bundled plates' tilted reflectors about one in three), or "
       "the best one (reflector_reading); readings_per_pose reports what was read"},
      {"reflector_reading", "enum{all_visible|best}", "", "(all_visible)", "",
       "which predicted-visible reflectors each pose reads: all of them, or only the one facing "
       "the tracker most squarely (a study over reflectors then measures the choice of "
       "reflector, one reading per pose)"},
      {"parameters", "list of string", "", "(the whole irreducible set)",
       "parameters of the irreducible model",
       "the free parameters to identify; naming an eliminated one is an error naming the rule"},
      {"candidates", "integer", "", "1000", "in [10, 100000]",
       "random candidate poses (within the limits, collision-free, predicted visible on the "
       "nominal model) the design chooses from"},
      {"max_candidate_draws", "integer", "", "50000", "in [10, 1e+07]",
       "draws allowed to find the candidates"},
      {"poses", "integer", "", "50", "in [1, 10000]; <= candidates",
       "poses measured for identification"},
      {"design", "enum{d_optimal|test_pose|random}", "", "(d_optimal)", "",
       "how the poses are chosen: D-optimal exchange, Klimchik's test-pose criterion, or at "
       "random"},
      {"compare_designs", "bool", "", "true", "",
       "also identify from the other two designs (for the rms_ratio metrics)"},
      {"test_poses", "integer", "", "50", "in [1, 10000]", "poses of the test-pose criterion"},
      {"validation_poses", "integer", "", "100", "in [1, 10000]",
       "fresh poses measured after identification, never fitted"},
      {"joint_margin_rad", "number", "rad", "0.05", "in [0, 0.5]",
       "candidates stay this far inside the joint limits"},
      {"huber_threshold_sigma", "number", "σ", "0", "in [0, 100]",
       "Huber loss threshold on the whitened residuals (0: plain least squares)"},
      {"seed_table", "list of string", "", "", "q<j>, a<j>, d<j>, alpha<j>",
       "table entries shown as seed 001's \"recovered vs actual\" table (q<j>: joint offset)"},
      {"readings", "string", "", "", "a tracker readings file (calib/tracker_readings.h)",
       "calibrate from these readings (a user's own measurements, or a run's "
       "readings/<step>.csv) instead of measuring: no design, validation by k-fold "
       "cross-validation, no truth-scored metrics; relative to the scenario file"},
      {"cross_validation_folds", "integer", "", "5", "in [2, 100]; <= the readings' poses",
       "folds of the cross-validation (with readings; pose i in fold i mod k)"},
      {"render", "map", "", "", "",
       "stills of the measurement poses with the tracker beams (frames spread over every pose; fps "
       "sets the video rate)",
       &RenderKeys()},
  };
}

std::vector<MetricDoc> CalibrateGeometryMetrics() {
  return {
      {"position_mean_before_mm", "mm",
       "mean distance, over the validation poses' readings, of the registered nominal model "
       "(geometry nominal, base and reflectors registered) from the tracker readings"},
      {"position_rms_before_mm", "mm",
       "RMS distance of the registered nominal model from the tracker readings at the validation "
       "poses"},
      {"position_max_before_mm", "mm",
       "largest distance of the registered nominal model from the tracker readings at the "
       "validation poses"},
      {"position_mean_after_mm", "mm",
       "mean distance of the calibrated model from the tracker readings at the validation poses "
       "(fresh, never fitted; includes the tracker noise); with readings, at each "
       "cross-validation fold's poses from the model fitted to the other folds (before: the "
       "same for the registered nominal model)"},
      {"position_rms_after_mm", "mm",
       "RMS distance of the calibrated model from the tracker readings at the validation poses "
       "(includes the tracker noise; with readings, cross-validated)"},
      {"position_max_after_mm", "mm",
       "largest distance of the calibrated model from the tracker readings at the validation "
       "poses"},
      {"position_rms_after_true_mm", "mm",
       "RMS distance of the calibrated model from the reflectors' true positions (in the true "
       "tracker frame) at the validation poses: the accuracy without noise"},
      {"position_max_after_true_mm", "mm",
       "largest distance of the calibrated model from the reflectors' true positions at the "
       "validation poses"},
      {"tracker_noise_rms_mm", "mm",
       "√(mean trace of the readings' covariance) at the validation poses: the noise floor of the "
       "*_after_mm metrics"},
      {"parameter_error_max_sigma", "",
       "largest |estimated − true| / σ over the parameters (truth: the noiseless fit of the model "
       "to the simulated robot; σ from the Ceres covariance)"},
      {"parameter_error_rms_sigma", "", "RMS of |estimated − true| / σ over the parameters"},
      {"sigma_over_crlb_max", "", "largest σ / √CRLB over the parameters (1: efficient)"},
      {"position_rms_after_predicted_mm", "mm",
       "position RMS at the validation poses the chosen design's covariance predicts (with "
       "readings: at the readings' poses)"},
      {"cross_validation_folds", "", "folds of the cross-validation (with readings)"},
      {"rms_ratio_random_vs_optimal", "",
       "true validation RMS of the random design / of the D-optimal design, one noise draw "
       "(with compare_designs)"},
      {"rms_ratio_test_pose_vs_optimal", "",
       "the same for the test-pose design (one draw: compare designs on the predicted ratios)"},
      {"predicted_rms_ratio_random_vs_optimal", "",
       "predicted validation RMS (each design's covariance at the validation poses), random / "
       "D-optimal: the comparison to put an expectation on"},
      {"predicted_rms_ratio_test_pose_vs_optimal", "",
       "predicted position RMS of the test-pose design / that of the D-optimal design"},
      {"condition_number", "", "condition number of the scaled identification Jacobian"},
      {"parameters", "", "identified parameters"},
      {"measurements", "", "identification poses with at least one reading"},
      {"readings_per_pose", "",
       "reflector readings per identification pose (mean; 1 with reflector_reading: best)"},
      {"missed_readings", "", "readings the tracker lost (identification and validation)"},
      {"skipped_colliding", "", "candidate draws rejected as colliding"},
      {"skipped_invisible", "", "candidate draws rejected as not visible from the tracker"},
      {"seed_table_sign_errors", "",
       "seed_table entries whose recovered error has the wrong sign (with seed_table)"},
      {"seed_table_error_max_sigma", "",
       "largest |recovered − actual| / σ over the seed_table entries"},
  };
}

}  // namespace testbed::runner
