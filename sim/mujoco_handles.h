#pragma once
// Owning handles for MuJoCo's C objects and the process-wide error handlers.

#include <memory>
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
