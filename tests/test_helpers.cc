#include "tests/test_helpers.h"

#include <sstream>

namespace testbed::testing {

::testing::AssertionResult MatricesNear(const Eigen::MatrixXd& expected,
                                        const Eigen::MatrixXd& actual, double tolerance) {
  if (expected.rows() != actual.rows() || expected.cols() != actual.cols()) {
    return ::testing::AssertionFailure()
           << "size mismatch: expected " << expected.rows() << "x" << expected.cols() << ", actual "
           << actual.rows() << "x" << actual.cols();
  }
  Eigen::Index r = 0;
  Eigen::Index c = 0;
  const double worst = (expected - actual).cwiseAbs().maxCoeff(&r, &c);
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(17);
  os << "max |difference| " << worst << " at (" << r << ", " << c << ") exceeds " << tolerance
     << "\nexpected:\n"
     << expected << "\nactual:\n"
     << actual;
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace testbed::testing
