#include "calib/registered_identification.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace testbed::calib {
namespace {

// Sums into `sum`, `sum_sq`, `max`, `count` (finished by the callers).
void Accumulate(const RegisteredEstimate& e, const std::vector<PoseMeasurement>& reference,
                PositionErrorStats* s) {
  Eigen::VectorXd p;
  for (const PoseMeasurement& m : reference) {
    e.model.Points(m.q, e.result.pi, &p);
    for (size_t r = 0; r < m.reflectors.size(); ++r) {
      const double err = (p.segment<3>(3 * m.reflectors[r]) - m.p_T[r]).norm();
      s->mean += err;
      s->rms += err * err;
      s->max = std::max(s->max, err);
      ++s->count;
    }
  }
}

void Finish(PositionErrorStats* s) {
  s->mean /= s->count;
  s->rms = std::sqrt(s->rms / s->count);
}

}  // namespace

RegisteredEstimate IdentifyRegistered(const GeometricModel& prior,
                                      const std::vector<PoseMeasurement>& readings,
                                      const IdentificationOptions& options,
                                      const std::string& what) {
  GeometricModel model = prior;
  model.set_X_TB0(RegisterBase(prior, readings));
  IdentificationResult r =
      Identify(model, readings, Eigen::VectorXd::Zero(model.num_parameters()), options);
  RequireConverged(r.solver, what);
  return {model, r};
}

PositionErrorStats PositionErrors(const RegisteredEstimate& estimate,
                                  const std::vector<PoseMeasurement>& reference) {
  PositionErrorStats s;
  Accumulate(estimate, reference, &s);
  Finish(&s);
  return s;
}

double ReadingNoiseRms(const std::vector<PoseMeasurement>& readings) {
  double noise_sq = 0.0;
  int noise_n = 0;
  for (const PoseMeasurement& m : readings) {
    for (const Eigen::Matrix3d& cov : m.covariance_T) {
      noise_sq += cov.trace();
      ++noise_n;
    }
  }
  return std::sqrt(noise_sq / noise_n);
}

PositionErrorStats CrossValidatedPositionErrors(const GeometricModel& prior,
                                                const std::vector<PoseMeasurement>& readings,
                                                const IdentificationOptions& options, int folds) {
  if (folds < 2 || folds > static_cast<int>(readings.size())) {
    throw std::invalid_argument("cross-validation needs 2 to " + std::to_string(readings.size()) +
                                " folds (one pose at least per fold), got " +
                                std::to_string(folds));
  }
  PositionErrorStats s;
  for (int f = 0; f < folds; ++f) {
    std::vector<PoseMeasurement> training, held_out;
    for (size_t i = 0; i < readings.size(); ++i) {
      (static_cast<int>(i % static_cast<size_t>(folds)) == f ? held_out : training)
          .push_back(readings[i]);
    }
    const RegisteredEstimate e = IdentifyRegistered(
        prior, training, options,
        "cross-validation fold " + std::to_string(f + 1) + " of " + std::to_string(folds));
    Accumulate(e, held_out, &s);
  }
  Finish(&s);
  return s;
}

}  // namespace testbed::calib
