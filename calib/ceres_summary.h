#pragma once
// Ceres' Solver::Summary → the testbed's SolverSummary (one mapping for
// every estimator that uses Ceres), and the solver settings they share.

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

/// Levenberg–Marquardt with the given linear solver and stopping rules,
/// single-threaded (deterministic) and silent.
inline ceres::Solver::Options LevenbergMarquardtOptions(ceres::LinearSolverType linear_solver,
                                                        int max_iterations,
                                                        double function_tolerance,
                                                        double parameter_tolerance,
                                                        double gradient_tolerance) {
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = linear_solver;
  solver.max_num_iterations = max_iterations;
  solver.function_tolerance = function_tolerance;
  solver.parameter_tolerance = parameter_tolerance;
  solver.gradient_tolerance = gradient_tolerance;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  return solver;
}

}  // namespace testbed::calib
