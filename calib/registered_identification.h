#pragma once
// The geometric identification as calibrate_geometry runs it, on readings
// alone: register the base (RegisterBase), identify every free parameter
// from zero (Identify), refuse a solve that did not converge; the position
// errors of an estimate against readings; and k-fold cross-validation, the
// accuracy figure that needs no truth and no second set of poses (a user's
// own measurements): each fold's readings are predicted by a model
// identified from the other folds.

#include <string>
#include <vector>

#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/measurement.h"

namespace testbed::calib {

struct RegisteredEstimate {
  GeometricModel model;  ///< the prior with its base registered to the readings
  IdentificationResult result;
};

/// Throws std::runtime_error (naming `what`) if the solver did not converge.
RegisteredEstimate IdentifyRegistered(const GeometricModel& prior,
                                      const std::vector<PoseMeasurement>& readings,
                                      const IdentificationOptions& options,
                                      const std::string& what);

/// Distances (m) between an estimate's predicted reflector positions and
/// `reference`'s points, over every reading.
struct PositionErrorStats {
  double mean = 0.0, rms = 0.0, max = 0.0;
  int count = 0;
};
PositionErrorStats PositionErrors(const RegisteredEstimate& estimate,
                                  const std::vector<PoseMeasurement>& reference);

/// √(mean trace of the readings' covariances) (m): the noise floor of any
/// residual against them.
double ReadingNoiseRms(const std::vector<PoseMeasurement>& readings);

/// k-fold cross-validation over poses: pose i is in fold i mod `folds`
/// (deterministic: no random split), each fold predicted by the estimate
/// from all other folds. Throws std::invalid_argument for folds < 2 or more
/// folds than poses, std::runtime_error if a fold's solve fails.
PositionErrorStats CrossValidatedPositionErrors(const GeometricModel& prior,
                                                const std::vector<PoseMeasurement>& readings,
                                                const IdentificationOptions& options, int folds);

}  // namespace testbed::calib
