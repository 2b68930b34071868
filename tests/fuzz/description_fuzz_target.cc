// libFuzzer target over robot description files (models/robots/README.md):
// YAML text in, a RobotDescription or one located RobotFileError out. A
// description that loads is written back (FormatRobotDescription, what the
// calibration steps export) and must load to the same description: the same
// bytes, but for `transforms` rows, whose rotations pass through
// roll-pitch-yaw angles and may move by a few units in the last place
// (1e-12 here); its URDF (FormatUrdf) must read back as a chain. Each input is
// robots/input.yaml of a private folder that also holds the bundled URDFs
// (iiwa14.urdf, axes.urdf), so a seed's `urdf: {file: …}` resolves. Anything
// else is a finding: a crash, a sanitizer report, another exception type, a
// message without the file's location, a hang or 2 GB.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "models/description/robot_file.h"
#include "models/description/robot_file_writer.h"
#include "models/description/urdf_reader.h"
#include "models/description/urdf_writer.h"
#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;
namespace models = testbed::models;

namespace {

fs::path g_input;  // robots/input.yaml
fs::path g_again;  // a loaded description written back

[[noreturn]] void Finding(const std::string& what) { testbed::fuzz::Finding("description", what); }

// Loads `path`: true with *out set, false after a RobotFileError that names
// the file it is about (the input, or the URDF it points at).
bool Load(const fs::path& path, models::RobotDescription* out) {
  try {
    *out = models::LoadRobotDescription(path.string());
    return true;
  } catch (const models::RobotFileError& e) {
    const std::string message = e.what();
    if (message.find(".yaml:") == std::string::npos && message.find(".urdf") == std::string::npos) {
      Finding("an error without its file: " + message);
    }
    return false;
  } catch (const std::exception& e) {
    Finding(std::string("an exception other than a located error: ") + e.what());
  }
}

// Whether two chains have the same constant parts to `tolerance` (metres,
// and rotation matrix entries).
bool SameChain(const models::KinematicChain& a, const models::KinematicChain& b, double tolerance) {
  const auto near = [tolerance](const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) {
    return (x.matrix() - y.matrix()).cwiseAbs().maxCoeff() <= tolerance;
  };
  if (a.num_joints() != b.num_joints() || !near(a.X_WB(), b.X_WB()) || !near(a.X_NT(), b.X_NT())) {
    return false;
  }
  for (int i = 0; i < a.num_joints(); ++i) {
    if (!near(a.before_joint(i), b.before_joint(i)) || !near(a.after_joint(i), b.after_joint(i)) ||
        std::abs(a.theta_offset(i) - b.theta_offset(i)) > tolerance) {
      return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const fs::path root = testbed::fuzz::PrivateWorkspace("description");
  const fs::path source(TESTBED_SOURCE_DIR);
  fs::create_directories(root / "robots");
  fs::create_symlink(source / "examples" / "robots" / "iiwa14" / "iiwa14.urdf",
                     root / "robots" / "iiwa14.urdf");
  fs::create_symlink(source / "tests" / "models" / "data" / "urdf" / "axes.urdf",
                     root / "robots" / "axes.urdf");
  g_input = root / "robots" / "input.yaml";
  g_again = root / "robots" / "again.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  testbed::fuzz::WriteFile(g_input, reinterpret_cast<const char*>(data), size);
  models::RobotDescription robot;
  if (!Load(g_input, &robot)) return 0;

  const std::string text = models::FormatRobotDescription(robot);
  testbed::fuzz::WriteFile(g_again, text);
  models::RobotDescription again;
  if (!Load(g_again, &again)) Finding("a loaded description written back does not load:\n" + text);
  if (models::FormatRobotDescription(again) != text) {
    if (!SameChain(robot.chain, again.chain, 1e-12)) {
      Finding("a loaded description's chain changed when written back and read again:\n" + text);
    }
    again.chain = robot.chain;
    if (models::FormatRobotDescription(again) != text) {
      Finding("a loaded description changed when written back and read again:\n" + text);
    }
  }
  const fs::path urdf = g_again.parent_path() / "again.urdf";
  testbed::fuzz::WriteFile(urdf, models::FormatUrdf(robot));
  try {
    models::ReadUrdfChain(urdf.string(), {});
  } catch (const std::exception& e) {
    Finding(std::string("the URDF of a loaded description does not read: ") + e.what());
  }
  return 0;
}
