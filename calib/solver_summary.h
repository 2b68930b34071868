#pragma once
// How an iterative estimator ended, the same for every estimator of the
// testbed (after Ceres' Solver::Summary): a termination reason, Ceres'
// message and the iteration count. Policy, applied by every step through
// RequireConverged(): an estimate whose solver did not converge is never
// scored; the run stops with exit 2 and this summary in the message.

#include <stdexcept>
#include <string>

namespace testbed::calib {

enum class Termination {
  kConverged,      ///< a function, parameter or gradient tolerance was met
  kNoConvergence,  ///< the iteration or time limit came first
  kFailure,        ///< numerical failure, or no usable solution
};

const char* TerminationName(Termination termination);

struct SolverSummary {
  Termination termination = Termination::kFailure;
  std::string message;  ///< Ceres' own explanation
  int iterations = 0;

  bool converged() const { return termination == Termination::kConverged; }
  /// "converged after 12 iterations (Function tolerance reached. …)".
  std::string Brief() const;
};

/// An estimator that did not converge: in a study, a trial's outcome (its
/// step failed on that draw), not an error of the scenario.
class NotConverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws NotConverged "<what> did not converge: <Brief()>" unless
/// `summary` converged.
void RequireConverged(const SolverSummary& summary, const std::string& what);

}  // namespace testbed::calib
