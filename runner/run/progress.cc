#include "runner/run/progress.h"

#include <unistd.h>

#include <cstdio>

namespace testbed::runner {

Progress::Progress(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) == 1) {}

void Progress::Update(const std::string& scenario, int step_index, int step_count,
                      const std::string& step_name, double fraction) {
  if (!enabled_) return;
  const int percent = static_cast<int>(fraction * 100.0);
  if (percent == last_percent_ && step_index == last_step_) return;
  last_percent_ = percent;
  last_step_ = step_index;
  std::fprintf(stderr, "\r\033[K[%s] step %d/%d %s %3d%%", scenario.c_str(), step_index + 1,
               step_count, step_name.c_str(), percent);
  std::fflush(stderr);
}

void Progress::Done() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  last_percent_ = -1;
  last_step_ = -1;
}

}  // namespace testbed::runner
