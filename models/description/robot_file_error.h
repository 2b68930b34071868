#pragma once
// The one error a robot description file can raise.

#include <stdexcept>

namespace testbed::models {

/// A malformed or missing description file:
/// "file:line:column: key.path: what was expected, got …".
class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace testbed::models
