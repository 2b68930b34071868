#include "runner/run/interrupt.h"

#include <atomic>
#include <csignal>
#include <string>

namespace testbed::runner {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

extern "C" void RecordSignal(int signal) { g_signal.store(signal); }

}  // namespace

RunInterrupted::RunInterrupted(int signal)
    : std::runtime_error("interrupted by signal " + std::to_string(signal) +
                         (signal == SIGINT    ? " (SIGINT)"
                          : signal == SIGTERM ? " (SIGTERM)"
                                              : "")),
      signal_(signal) {}

void InstallInterruptHandlers() {
  struct sigaction action = {};
  action.sa_handler = RecordSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int InterruptSignal() { return g_signal.load(); }

void ThrowIfInterrupted() {
  const int signal = g_signal.load(std::memory_order_relaxed);
  if (signal != 0) throw RunInterrupted(signal);
}

}  // namespace testbed::runner
