#include "mujoco_adapter/mujoco_handles.h"

#include <atomic>
#include <filesystem>
#include <mutex>
#include <vector>

namespace testbed::sim {

thread_local MujocoWarningCapture* t_capture = nullptr;

// Hands a warning to the calling thread's innermost capture, if any.
struct MujocoWarningSink {
  static void Record(const char* msg) {
    MujocoWarningCapture* capture = t_capture;
    if (capture == nullptr) return;
    if (capture->warnings_.size() < kMaxKeptMujocoWarnings) capture->warnings_.emplace_back(msg);
    ++capture->count_;
  }
};

namespace {

std::atomic<int> g_warning_count{0};
std::mutex g_warning_mutex;
std::string g_last_warning;
std::vector<std::string> g_warnings;

void ThrowOnError(const char* msg) { throw MujocoError(std::string("MuJoCo: ") + msg); }

void RecordWarning(const char* msg) {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  g_last_warning = msg;
  if (g_warnings.size() < kMaxKeptMujocoWarnings) g_warnings.emplace_back(msg);
  ++g_warning_count;
  MujocoWarningSink::Record(msg);
}

}  // namespace

MujocoWarningCapture::MujocoWarningCapture() : outer_(t_capture) { t_capture = this; }

MujocoWarningCapture::~MujocoWarningCapture() { t_capture = outer_; }

std::mutex& MujocoLoadMutex() {
  static std::mutex mutex;
  return mutex;
}

void InstallMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowOnError;
    mju_user_warning = RecordWarning;
  });
}

int MujocoWarningCount() { return g_warning_count.load(); }

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  return g_last_warning;
}

std::vector<std::string> MujocoWarnings() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  return g_warnings;
}

void ResetMujocoWarnings() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  g_last_warning.clear();
  g_warnings.clear();
  g_warning_count = 0;
}

MjModelPtr LoadModel(const std::string& mjcf_path) {
  InstallMujocoErrorHandlers();
  if (!std::filesystem::is_regular_file(mjcf_path)) {
    throw MujocoError("model file not found: " + mjcf_path);
  }
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(MujocoLoadMutex());
    m = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  }
  if (m == nullptr) {
    throw MujocoError("cannot load " + mjcf_path + ": " + error);
  }
  return MjModelPtr(m);
}

}  // namespace testbed::sim
