#include "sim/contact_force.h"

#include <stdexcept>

namespace testbed::sim {
namespace {

int BodyId(const mjModel* model, const std::string& name) {
  const int id = mj_name2id(model, mjOBJ_BODY, name.c_str());
  if (id < 0) throw std::invalid_argument("no body '" + name + "' in the model");
  return id;
}

}  // namespace

ContactForceMonitor::ContactForceMonitor(int body, std::vector<char> is_other)
    : body_(body), is_other_(std::move(is_other)) {}

ContactForceMonitor::ContactForceMonitor(const mjModel* model, const std::string& body,
                                         const std::vector<std::string>& others)
    : body_(BodyId(model, body)), is_other_(static_cast<size_t>(model->nbody), 0) {
  for (const std::string& o : others) is_other_[static_cast<size_t>(BodyId(model, o))] = 1;
}

ContactForceMonitor ContactForceMonitor::WithSubtree(const mjModel* model, const std::string& body,
                                                     const std::string& root) {
  const int root_id = BodyId(model, root);
  std::vector<char> is_other(static_cast<size_t>(model->nbody), 0);
  for (int b = 0; b < model->nbody; ++b) {
    // A body is in the subtree if walking up its parents reaches the root.
    for (int p = b; p > 0; p = model->body_parentid[p]) {
      if (p == root_id) {
        is_other[static_cast<size_t>(b)] = 1;
        break;
      }
    }
  }
  return ContactForceMonitor(BodyId(model, body), std::move(is_other));
}

double ContactForceMonitor::NormalForce(const mjModel* model, const mjData* data) const {
  double total = 0.0;
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& c = data->contact[i];
    const int b1 = model->geom_bodyid[c.geom1];
    const int b2 = model->geom_bodyid[c.geom2];
    const bool between = (b1 == body_ && is_other_[static_cast<size_t>(b2)]) ||
                         (b2 == body_ && is_other_[static_cast<size_t>(b1)]);
    if (!between) continue;
    mjtNum f[6];
    mj_contactForce(model, data, i, f);
    // f[0]: the normal force in the contact frame (≥ 0, a push).
    total += f[0];
  }
  return total;
}

}  // namespace testbed::sim
