#include "runner/report/describe_cameras.h"
#include "models/description/data_directory.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::runner {
namespace {

// A bundled name is tried only when no such file exists, so a path always
// means the file.
std::string ModelPath(const std::string& model) {
  if (std::filesystem::is_regular_file(model)) return model;
  const std::string bundled = models::ModelsDirectory() + "/" + model + ".xml";
  if (model.find('/') == std::string::npos && std::filesystem::is_regular_file(bundled))
    return bundled;
  std::set<std::string> bundled_names;  // sorted: the message does not depend on the disk
  for (const auto& entry : std::filesystem::directory_iterator(models::ModelsDirectory())) {
    if (entry.path().extension() == ".xml") bundled_names.insert(entry.path().stem().string());
  }
  std::string names;
  for (const std::string& n : bundled_names) names += (names.empty() ? "" : ", ") + n;
  throw std::runtime_error("model file not found: " + model +
                           " (an MJCF path, or a bundled model: " + names + ")");
}

}  // namespace

std::string DescribeCameras(const std::string& model, bool markdown) {
  const std::string path = ModelPath(model);
  const sim::MjModelPtr m = sim::LoadModel(path);
  std::string out = markdown ? "| camera | body |\n|---|---|\n"
                             : "Cameras of " + path + " (render.camera; body they are on):\n";
  std::vector<std::pair<std::string, std::string>> cameras;  // name, body
  size_t width = 0;
  for (int i = 0; i < m->ncam; ++i) {
    const char* name = mj_id2name(m.get(), mjOBJ_CAMERA, i);
    const char* body = mj_id2name(m.get(), mjOBJ_BODY, m->cam_bodyid[i]);
    cameras.emplace_back(name != nullptr ? name : "(unnamed, id " + std::to_string(i) + ")",
                         body != nullptr ? body : "world");
    width = std::max(width, cameras.back().first.size());
  }
  for (const auto& [camera, body] : cameras) {
    if (markdown) {
      out += "| `" + camera + "` | `" + body + "` |\n";
    } else {
      out += "  " + camera + std::string(width - camera.size() + 2, ' ') + body + "\n";
    }
  }
  if (m->ncam == 0) out += markdown ? "| (none) | |\n" : "  (none)\n";
  return out;
}

}  // namespace testbed::runner
