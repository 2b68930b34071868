// libFuzzer target over the URDF chain reader (models/description/
// urdf_reader.h, on urdfdom): XML text in, a UrdfChain or one RobotFileError
// "FILE:LINE: what" out. A chain that reads must be one a controller can
// use: as many names and limits as joints, every constant transform finite
// with an orthonormal rotation, lower limits not above upper ones, and a
// finite tool pose (a NaN or an infinity in an <origin> is refused, not
// carried into the model). Writing a description back as URDF is the
// description target's. Anything else is a finding: a crash, a sanitizer
// report, another exception type, a message without the file, a hang or
// 2 GB.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "models/description/urdf_reader.h"
#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;
namespace models = testbed::models;

namespace {

fs::path g_input;  // input.urdf

[[noreturn]] void Finding(const std::string& what) { testbed::fuzz::Finding("urdf", what); }

bool Rigid(const Eigen::Isometry3d& X) {
  if (!X.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9;
}

bool Read(const fs::path& path, models::UrdfChain* out) {
  try {
    *out = models::ReadUrdfChain(path.string(), {});
    return true;
  } catch (const models::RobotFileError& e) {
    if (std::string(e.what()).rfind(path.string(), 0) != 0) {
      Finding(std::string("an error without its file: ") + e.what());
    }
    return false;
  } catch (const std::exception& e) {
    Finding(std::string("an exception other than a located error: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  g_input = testbed::fuzz::PrivateWorkspace("urdf") / "input.urdf";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  testbed::fuzz::WriteFile(g_input, reinterpret_cast<const char*>(data), size);
  models::UrdfChain chain;
  if (!Read(g_input, &chain)) return 0;
  const int n = chain.chain.num_joints();
  const auto sized = [n](const Eigen::VectorXd& v) { return v.size() == n; };
  if (static_cast<int>(chain.joint_names.size()) != n ||
      static_cast<int>(chain.link_names.size()) != n || !sized(chain.q_min_rad) ||
      !sized(chain.q_max_rad) || !sized(chain.dq_max_rad_s) || !sized(chain.tau_max_Nm) ||
      !sized(chain.link_masses_kg)) {
    Finding("a chain whose names or limits are not one per joint");
  }
  if (!Rigid(chain.chain.X_WB()) || !Rigid(chain.chain.X_NT())) {
    Finding("a base or tool that is not a finite rigid transform");
  }
  for (int i = 0; i < n; ++i) {
    if (!Rigid(chain.chain.before_joint(i)) || !Rigid(chain.chain.after_joint(i)) ||
        !std::isfinite(chain.chain.theta_offset(i))) {
      Finding("joint " + chain.joint_names[static_cast<size_t>(i)] +
              ": a constant part that is not a finite rigid transform");
    }
    if (chain.q_min_rad[i] > chain.q_max_rad[i]) {
      Finding("joint " + chain.joint_names[static_cast<size_t>(i)] + ": lower limit above upper");
    }
  }
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  if (!chain.chain.ToolPose(q).matrix().allFinite()) Finding("a tool pose that is not finite");
  return 0;
}
