#pragma once
// SIGINT / SIGTERM end a run cleanly: the handler only records the signal;
// the simulation checks it at every physics step and unwinds with
// RunInterrupted, so files being written are finished or never started, and
// the runner removes what the unfinished run had written.

#include <stdexcept>

namespace testbed::runner {

class RunInterrupted : public std::runtime_error {
 public:
  explicit RunInterrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// Installs the handlers for SIGINT and SIGTERM (once per process).
void InstallInterruptHandlers();
/// The signal received, or 0.
int InterruptSignal();
/// Throws RunInterrupted if a signal was received.
void ThrowIfInterrupted();

}  // namespace testbed::runner
