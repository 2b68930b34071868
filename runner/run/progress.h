#pragma once
// One-line progress on a terminal; silent when stderr is not a TTY (CI logs).

#include <string>

namespace testbed::runner {

class Progress {
 public:
  /// `enabled` is ANDed with isatty(stderr).
  explicit Progress(bool enabled);
  /// Shows "[scenario] step i/n name  42%", at most every 1 % change.
  void Update(const std::string& scenario, int step_index, int step_count,
              const std::string& step_name, double fraction);
  /// Clears the line.
  void Done();

 private:
  bool enabled_;
  int last_percent_ = -1;
  int last_step_ = -1;
};

}  // namespace testbed::runner
