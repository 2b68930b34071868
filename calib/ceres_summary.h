#pragma once
// Ceres' Solver::Summary → the testbed's SolverSummary (one mapping for
// every estimator that uses Ceres).

#include <ceres/solver.h>

#include "calib/solver_summary.h"

namespace testbed::calib {

inline SolverSummary FromCeres(const ceres::Solver::Summary& summary) {
  SolverSummary out;
  out.message = summary.message;
  out.iterations = static_cast<int>(summary.iterations.size());
  if (summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable()) {
    out.termination = Termination::kConverged;
  } else if (summary.termination_type == ceres::NO_CONVERGENCE) {
    out.termination = Termination::kNoConvergence;
  } else {
    out.termination = Termination::kFailure;
  }
  return out;
}

}  // namespace testbed::calib
