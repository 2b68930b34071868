#pragma once
// Owning handles for MuJoCo's C objects and the process-wide error handlers.

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace testbed::sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

/// Thrown in place of MuJoCo's fatal errors (whose default handler waits on
/// stdin and would hang CI).
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs mju_user_error (throws MujocoError) and mju_user_warning (counts
/// and records the last warning). Idempotent and thread-safe.
void InstallMujocoErrorHandlers();

/// Collects the MuJoCo warnings raised on the calling thread while it is
/// alive (MuJoCo calls the warning handler on the thread that steps), so that
/// runs on parallel threads each get their own, in the order they happened.
/// Captures nest: the innermost one on a thread receives the warnings. The
/// process-wide count and list below still see every warning.
class MujocoWarningCapture {
 public:
  MujocoWarningCapture();
  ~MujocoWarningCapture();
  MujocoWarningCapture(const MujocoWarningCapture&) = delete;
  MujocoWarningCapture& operator=(const MujocoWarningCapture&) = delete;

  /// Warnings on this thread since construction.
  int count() const { return count_; }
  /// The first of them (at most 20, as MujocoWarnings()).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  friend struct MujocoWarningSink;
  MujocoWarningCapture* outer_;
  int count_ = 0;
  std::vector<std::string> warnings_;
};

/// How many warning texts a run keeps (MujocoWarnings(), a capture).
constexpr size_t kMaxKeptMujocoWarnings = 20;

/// Held while a model is compiled: the XML parser and compiler are not
/// safe to run on two threads at once in every MuJoCo release.
std::mutex& MujocoLoadMutex();

/// Number of MuJoCo warnings since start-up or the last ResetMujocoWarnings().
int MujocoWarningCount();
/// Text of the last MuJoCo warning ("" if none).
std::string LastMujocoWarning();
/// The first warnings' texts (at most 20) since the last reset.
std::vector<std::string> MujocoWarnings();
void ResetMujocoWarnings();

/// Loads an MJCF file; throws MujocoError with MuJoCo's message (which names
/// the file and element) on failure.
MjModelPtr LoadModel(const std::string& mjcf_path);

}  // namespace testbed::sim
