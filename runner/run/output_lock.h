#pragma once
// An output folder belongs to one run at a time: the run holds an advisory
// lock (flock) on DIR/.testbed.lock for as long as it writes there. The
// kernel drops the lock when the holder exits, however it exits, so the lock
// of a killed run is never stale. A second run on the same folder is
// refused with the holder's pid instead of deleting its files.

#include <string>

namespace testbed::runner {

class OutputLock {
 public:
  /// Creates `dir` if needed and locks it; throws std::runtime_error naming
  /// the folder and the pid of the run that holds it.
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace testbed::runner
