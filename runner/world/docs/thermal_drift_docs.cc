// What `testbed describe thermal_drift` prints; the parser is checked
// against it.
#include "runner/world/feature_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> ThermalDriftErrorsKeys() {
  return {
      {"robot", "string", "", kRequired, "a robot of the scenario's robots",
       "the simulated robot whose links grow (after its joint_eccentricity entry, if any)"},
      {"source", "string", "", kRequired, "not empty",
       "where the magnitudes come from (datasheet, handbook, a measurement of the arm)"},
      {"expansion_um_per_m_K", "number", "µm/(m·K)", kRequired, "in [0, 100]",
       "α, the links' linear expansion (cast aluminium about 23)"},
      {"delta_K", "number", "K", kRequired, "in [-50, 50]",
       "ΔT_end, the warm-up's final temperature rise of the arm"},
      {"time_constant_s", "number", "s", "1800", "in [0, 1e+06]",
       "τ of the first-order warm-up from the start of the run (simulated time); 0: the whole "
       "rise at once"},
  };
}

}  // namespace testbed::runner
