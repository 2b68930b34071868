// What `testbed describe calibrate_compliance` prints; the parser is checked
// against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> CalibrateComplianceKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots, with reflectors",
       "the robot to calibrate (a model with elastic joints)"},
      {"tracker", "string", "", kRequired, "a laser_tracker under world.sensors",
       "the tracker that measures the reflectors"},
      {"reflectors", "integer", "", "3", "(in [1, the robot's reflector sites])",
       "how many of the robot's reflector sites are read at each pose"},
      {"candidates", "integer", "", "500", "in [10, 100000]",
       "random candidate poses the D-optimal design chooses from"},
      {"max_candidate_draws", "integer", "", "50000", "in [10, 1e+07]",
       "draws allowed to find the candidates"},
      {"poses", "integer", "", "30", "in [1, 10000]; <= candidates",
       "poses measured, each under every payload"},
      {"validation_poses", "integer", "", "50", "in [1, 10000]",
       "fresh poses measured under validation_payload, never fitted"},
      {"joint_margin_rad", "number", "rad", "0.05", "in [0, 0.5]",
       "candidates stay this far inside the joint limits"},
      {"payloads", "list of map", "", kRequired, "at least 2",
       "the known loads mounted for identification (mass 0: the bare flange)"},
      {"payloads[].mass_kg", "number", "kg", kRequired, "in [0, 1000]", "payload mass"},
      {"payloads[].com_m", "vector[3]", "m", "[0, 0, 0]", "in [-2, 2]", "its COM, flange frame"},
      {"payloads[].inertia_kgm2", "vector[3] | vector[6]", "kg·m²", "(a point mass)", "physical",
       "[ixx, iyy, izz] or six values, about the COM"},
      {"validation_payload", "map", "", kRequired, "",
       "the load of the validation poses, never used in identification"},
      {"validation_payload.mass_kg", "number", "kg", kRequired, "in [0, 1000]", "payload mass"},
      {"validation_payload.com_m", "vector[3]", "m", "[0, 0, 0]", "in [-2, 2]",
       "its COM, flange frame"},
      {"validation_payload.inertia_kgm2", "vector[3] | vector[6]", "kg·m²", "(a point mass)",
       "physical", "[ixx, iyy, izz] or six values, about the COM"},
      {"render", "map", "", "", "",
       "stills of the measurement poses with the tracker beams (frames spread over every pose; fps "
       "sets the video rate)",
       &RenderKeys()},
      {"readings", "string", "", "", "a compliance readings file (calib/compliance_readings.h)",
       "identify from these readings under the declared payloads (a user's own measurements, or "
       "a run's readings/<step>.csv) instead of designing and measuring; nothing is scored "
       "against a truth (the stiffness errors are absent)"},
  };
}

std::vector<MetricDoc> CalibrateComplianceMetrics() {
  return {
      {"parameter_error_max_sigma", "",
       "largest |identified compliance − 1/k injected| / σ over the observable joints"},
      {"stiffness_error_max_pct", "%",
       "largest 100 · |identified compliance · k injected − 1| over the observable joints"},
      {"position_rms_payload_before_mm", "mm",
       "RMS distance of the geometric-only model (fitted to the same readings) from the tracker "
       "readings at the fresh validation poses under the held-out payload"},
      {"position_rms_payload_after_mm", "mm",
       "RMS distance of the geometry + compliances model (deflections from the declared payload) "
       "from the tracker readings at the fresh validation poses under the held-out payload"},
      {"position_rms_payload_ratio", "",
       "position_rms_payload_before_mm / position_rms_payload_after_mm"},
      {"tracker_noise_rms_mm", "mm",
       "√(mean trace of the readings' covariance) at the validation poses: the noise floor"},
      {"position_rms_fit_mm", "mm",
       "RMS distance of the identified model from the identification readings: in-sample"},
      {"compliances", "", "joint compliances identified (the observable ones)"},
      {"unobservable_joints", "", "joints whose compliance the readings cannot see"},
      {"parameters", "", "identified parameters (geometry and compliances)"},
      {"measurements", "", "identification measurements (poses × payloads with a reading)"},
      {"missed_readings", "", "readings the tracker lost (identification and validation)"},
      {"condition_number", "", "condition number of the scaled identification Jacobian"},
  };
}

}  // namespace testbed::runner
