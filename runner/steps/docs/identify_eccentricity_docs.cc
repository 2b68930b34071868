// What `testbed describe identify_eccentricity` prints; the parser is
// checked against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> IdentifyEccentricityKeys() {
  return {
      {"from", "string", "", kRequired, "an earlier circle_point_calibration step",
       "the step whose readings and circle point model are refined"},
      {"fixed_circles", "vector", "", "([1, 3, 5])", "joint numbers in [1, 64]",
       "joints whose circle centres enter the fit as fixed points"},
      {"max_iterations", "integer", "", "200", "in [1, 1000]",
       "Levenberg–Marquardt iterations per stage"},
      {"sine_cosine_start", "bool", "", "true", "",
       "stage 1 solves the linear sine–cosine form from zero, then stage 2 polishes in (D, A, φ); "
       "false: stage 2 alone from zero, as the seed did"},
      {"identify", "enum{observable|all}", "", "observable", "",
       "observable: only the combinations the readings can see (truncated SVD); all: every one of "
       "the 15 per joint, held by a minimum-norm prior, as the seed did"},
      {"criterion", "enum{points|pairs}", "", "points", "",
       "points: one residual per reading with the tracker frame estimated alongside; pairs: seed "
       "002's eq. 18 over every pair of readings"},
      {"min_relative_singular_value", "number", "", "0.001", "in [1e-12, 0.5]",
       "keep SVD direction i iff σ_i ≥ this · σ_1 (the identified subspace's condition number "
       "is at most 1 / this)"},
      {"refit_frame", "bool", "", "true", "",
       "after the fit, refit the model's frame to the readings (Kabsch) so absolute positions in "
       "the tracker frame are right too"},
      {"significance_sigma", "number", "", "3", "in [0, 100]",
       "with identify: observable, keep only the uncorrelated components of the estimate larger "
       "than this many σ (0 keeps all)"},
      {"prior_weight_um", "number", "µm", "10", "in [0, 1e+06]",
       "weight of the minimum-norm prior on every D and A (0: the bare criterion)"},
  };
}

std::vector<MetricDoc> IdentifyEccentricityMetrics() {
  return {
      {"distance_error_avg_mm", "mm",
       "mean pair distance error (seed 002 eq. 18 / Table 4's criterion) of the eccentric model "
       "on the fitted readings: in-sample"},
      {"distance_error_max_mm", "mm", "largest pair distance error, in-sample"},
      {"improvement_over_cp_pct", "%",
       "100 · (circle point avg − eccentric avg) / eccentric avg, in-sample pair errors"},
      {"converged", "", "1 when the solver converged (a step that did not stops the run)"},
      {"iterations", "", "solver iterations"},
      {"parameters", "", "eccentricity parameters of the model: 15 per joint"},
      {"observable_parameters", "", "rank of the scaled identification Jacobian"},
      {"significant_components", "",
       "components kept by the significance test (identify: observable with significance_sigma)"},
      {"function_error_rms_*", "µm or µrad",
       "per joint j and error: function_error_rms_j<j>_<dx|dy|dz>_um or _<ex|ey>_urad, the RMS "
       "over that joint's sweep of identified − injected error function"},
      {"condition_number", "",
       "condition number of the column-scaled Jacobian of all parameters (1e16 = singular)"},
      {"identified_condition_number", "", "condition number of the identified subspace"},
      {"workspace_pair_error_avg_mm", "mm",
       "mean pair error of the eccentric model against the readings at the circle point step's "
       "fresh workspace poses (never fitted)"},
      {"workspace_pair_error_max_mm", "mm",
       "largest pair error of the eccentric model at the fresh workspace poses"},
      {"workspace_position_rms_mm", "mm",
       "RMS over the fresh poses of the eccentric model's position vs the noise-free truth "
       "(tracker frame)"},
      {"workspace_position_max_mm", "mm",
       "largest position error of the eccentric model at the fresh workspace poses"},
      {"workspace_pair_error_avg_cp_mm", "mm",
       "mean pair error of the circle point model (no eccentricities) at the fresh workspace "
       "poses"},
      {"workspace_pair_error_max_cp_mm", "mm",
       "largest pair error of the circle point model at the fresh workspace poses"},
      {"workspace_position_rms_cp_mm", "mm",
       "RMS over the fresh poses of the circle point model's position vs the noise-free truth "
       "(tracker frame)"},
      {"workspace_position_max_cp_mm", "mm",
       "largest position error of the circle point model at the fresh workspace poses"},
      {"workspace_pair_error_ratio_vs_cp", "",
       "workspace_pair_error_avg_mm / workspace_pair_error_avg_cp_mm"},
      {"workspace_position_rms_ratio_vs_cp", "",
       "workspace_position_rms_mm / workspace_position_rms_cp_mm"},
      {"validation_distance_error_avg_mm", "mm",
       "mean pair error of the eccentric model on the circle point step's hold-out sweeps"},
      {"validation_distance_error_max_mm", "mm", "largest pair error on the hold-out sweeps"},
  };
}

}  // namespace testbed::runner
