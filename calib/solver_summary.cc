#include "calib/solver_summary.h"

#include <stdexcept>

namespace testbed::calib {

const char* TerminationName(Termination termination) {
  switch (termination) {
    case Termination::kConverged:
      return "converged";
    case Termination::kNoConvergence:
      return "no convergence";
    case Termination::kFailure:
      return "failure";
  }
  return "?";
}

std::string SolverSummary::Brief() const {
  return std::string(TerminationName(termination)) + " after " + std::to_string(iterations) +
         " iterations (" + message + ")";
}

void RequireConverged(const SolverSummary& summary, const std::string& what) {
  if (!summary.converged()) throw NotConverged(what + " did not converge: " + summary.Brief());
}

}  // namespace testbed::calib
