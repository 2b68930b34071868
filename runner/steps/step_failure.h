#pragma once
// A step that could not produce its result on this trial's draw: no path, a
// pose out of reach, too few usable poses drawn, an analysis the readings do
// not support. (An estimator that did not converge throws
// calib::NotConverged, the same kind of outcome.) In a study these are data:
// the trial is recorded as failed, with the step and this message, and the
// step's success rate counts it (study_runner.h). Anything else a step throws
// is an error of the scenario or the testbed, and stops the run.

#include <stdexcept>

namespace testbed::runner {

class StepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace testbed::runner
