// One termination vocabulary for every estimator: Ceres' outcomes map onto
// it, and the policy helper turns anything but convergence into an error
// that names the estimator and the reason.

#include "calib/solver_summary.h"

#include <stdexcept>
#include <string>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "calib/ceres_summary.h"

namespace testbed::calib {
namespace {

// f(x) = 10 − x, minimised from x = 0 (Ceres' hello world).
struct Residual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = T(10.0) - x[0];
    return true;
  }
};

// Rosenbrock's valley: LM needs many iterations from (−1.2, 1).
struct Rosenbrock {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = T(1.0) - x[0];
    r[1] = T(10.0) * (x[1] - x[0] * x[0]);
    return true;
  }
};

ceres::Solver::Summary SolveRosenbrock(int max_iterations) {
  double x[2] = {-1.2, 1.0};
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Rosenbrock, 2, 2>(new Rosenbrock),
                           nullptr, x);
  ceres::Solver::Options options;
  options.max_num_iterations = max_iterations;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

TEST(SolverSummaryTest, CeresOutcomesMapOntoTheTerminations) {
  double x = 0.0;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Residual, 1, 1>(new Residual), nullptr,
                           &x);
  ceres::Solver::Options options;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const SolverSummary done = FromCeres(summary);
  EXPECT_TRUE(done.converged()) << done.Brief();
  EXPECT_GE(done.iterations, 1);

  const SolverSummary cut = FromCeres(SolveRosenbrock(2));
  EXPECT_EQ(cut.termination, Termination::kNoConvergence) << cut.Brief();
  EXPECT_FALSE(cut.converged());
  EXPECT_TRUE(FromCeres(SolveRosenbrock(200)).converged());
}

TEST(SolverSummaryTest, RequireConvergedNamesTheEstimatorAndTheReason) {
  SolverSummary s;
  s.termination = Termination::kNoConvergence;
  s.iterations = 5;
  s.message = "Maximum number of iterations reached.";
  try {
    RequireConverged(s, "the circle fit of joint 3");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "the circle fit of joint 3 did not converge: no convergence after 5 iterations "
              "(Maximum number of iterations reached.)");
  }
  s.termination = Termination::kConverged;
  EXPECT_NO_THROW(RequireConverged(s, "x"));
}

}  // namespace
}  // namespace testbed::calib
