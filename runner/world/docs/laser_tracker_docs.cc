// What `testbed describe laser_tracker` prints; the parser is checked
// against it.
#include "runner/world/feature_docs.h"

namespace testbed::runner {

std::vector<KeyDoc> LaserTrackerSensorKeys() {
  return {
      {"name", "string", "", kRequired, "unique among the sensors",
       "the tracker's name: steps measure with `tracker: NAME`; its artifact is sensor:NAME"},
      {"position_m", "vector[3]", "m", kRequired, "",
       "the station's position as the operator wrote it down (world frame); estimators see this"},
      {"rpy_deg", "vector[3]", "deg", "[0, 0, 0]", "",
       "the station's declared orientation (roll, pitch, yaw about fixed axes)"},
      {"placement_sigma_m", "number", "m", "0.02", "in [0, 1]",
       "σ of each axis of the true station's offset from the declared position (drawn once per "
       "run, Gaussian)"},
      {"placement_sigma_deg", "number", "deg", "1", "in [0, 45]",
       "σ of each angle of the true station's rotation from the declared one"},
      {"distance_sigma_m", "number", "m", "0", "in [0, 0.01]",
       "constant part of the distance noise σ = distance_sigma_m + distance_sigma_ppm·1e-6·range"},
      {"distance_sigma_ppm", "number", "ppm", "1.5", "in [0, 1000]",
       "range-proportional part of the distance noise (seed 002's API tracker)"},
      {"azimuth_sigma_urad", "number", "µrad", "1.5", "in [0, 10000]", "σ of the azimuth angle"},
      {"elevation_sigma_urad", "number", "µrad", "1.5", "in [0, 10000]",
       "σ of the elevation angle"},
      {"reflector", "enum{static|active}", "", "(static)", "",
       "static: a reflector read only within its acceptance cone; active: an active target "
       "that turns to the tracker (always visible if in line of sight)"},
      {"acceptance_half_angle_deg", "number", "deg", "30", "in [1, 90]",
       "half-angle of a static reflector's acceptance cone about its axis"},
      {"max_range_m", "number", "m", "15", "in [0.1, 100]",
       "readings farther than this are lost (API laser tracker 3, seed 002)"},
      {"systematic", "map", "", "", "",
       "the instrument's systematic errors, drawn once per run (Gaussian σ; the estimators "
       "see only the noise above); at least one magnitude, and its source"},
      {"systematic.source", "string", "", kRequired, "not empty",
       "where the magnitudes come from (datasheet, paper)"},
      {"systematic.distance_offset_um", "number", "µm", "0", "in [0, 1000]",
       "σ of the ADM's zero offset (added to every distance)"},
      {"systematic.scale_ppm", "number", "ppm", "0", "in [0, 100]",
       "σ of the range scale error (refraction: about 0.93 ppm per kelvin of air temperature "
       "error)"},
      {"systematic.azimuth_error_urad", "number", "µrad", "0", "in [0, 1000]",
       "σ of the amplitude of the azimuth encoder's second-harmonic error (phase uniform)"},
      {"systematic.elevation_error_urad", "number", "µrad", "0", "in [0, 1000]",
       "σ of the amplitude of the elevation encoder's second-harmonic error"},
  };
}

}  // namespace testbed::runner
