#include "models/description/robot_catalog.h"

#include "models/description/data_directory.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "models/description/robot_file_error.h"

namespace testbed::models {
namespace {

struct Catalog {
  std::vector<std::unique_ptr<RobotDescription>> owned;
  std::vector<const RobotDescription*> all;
};

Catalog Load() {
  const std::filesystem::path dir = RobotsDirectory();
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  if (error) throw RobotFileError(dir.string() + ": cannot list the robot descriptions");
  std::sort(files.begin(), files.end());
  Catalog c;
  for (const std::filesystem::path& file : files) {
    auto r = std::make_unique<RobotDescription>(LoadRobotDescription(file.string()));
    // The file name is the robot's name, so a name always finds one file.
    if (r->name != file.stem().string()) {
      throw RobotFileError(file.string() + ": name: expected '" + file.stem().string() +
                           "' (the file's name), got '" + r->name + "'");
    }
    c.all.push_back(r.get());
    c.owned.push_back(std::move(r));
  }
  if (c.all.empty()) throw RobotFileError(dir.string() + ": no robot description files (*.yaml)");
  return c;
}

}  // namespace

std::string RobotsDirectory() { return ModelsDirectory() + "/robots"; }

const std::vector<const RobotDescription*>& AllRobots() {
  static const Catalog catalog = Load();
  return catalog.all;
}

bool IsBundledRobot(std::string_view name) {
  for (const RobotDescription* r : AllRobots()) {
    if (r->name == name) return true;
  }
  return false;
}

const RobotDescription& RobotByName(std::string_view name) {
  std::string choices;
  for (const RobotDescription* r : AllRobots()) {
    if (r->name == name) return *r;
    choices += (choices.empty() ? "" : ", ") + r->name;
  }
  throw std::invalid_argument("unknown robot '" + std::string(name) +
                              "' (expected one of: " + choices + ")");
}

}  // namespace testbed::models
