#include "sim/thermal_drift.h"

#include <cmath>

namespace testbed::sim {
namespace {

bool Below(const mjModel* m, int body, int base) {
  for (int b = m->body_parentid[body]; b > 0; b = m->body_parentid[b]) {
    if (b == base) return true;
  }
  return false;
}

}  // namespace

ThermalDrift::ThermalDrift(const World& world, const RobotBinding& robot,
                           const ThermalDriftOptions& options)
    : options_(options), t0_s_(world.time_s()) {
  const mjModel* m = world.model();
  for (int b = 1; b < m->nbody; ++b) {
    if (!Below(m, b, robot.base_body)) continue;
    bodies_.push_back(b);
    body_pos_.emplace_back(m->body_pos[3 * b], m->body_pos[3 * b + 1], m->body_pos[3 * b + 2]);
  }
  written_ = body_pos_;
  for (int s = 0; s < m->nsite; ++s) {
    const int b = m->site_bodyid[s];
    if (!Below(m, b, robot.base_body)) continue;
    sites_.push_back(s);
    site_pos_.emplace_back(m->site_pos[3 * s], m->site_pos[3 * s + 1], m->site_pos[3 * s + 2]);
  }
}

double ThermalDrift::Growth(double t_s) const {
  const double t = std::max(0.0, t_s - t0_s_);
  const double warmed =
      options_.time_constant_s > 0.0 ? 1.0 - std::exp(-t / options_.time_constant_s) : 1.0;
  return options_.expansion_per_K * options_.delta_K * warmed;
}

void ThermalDrift::Apply(World& world) {
  mjModel* m = world.mutable_model();
  const double scale = 1.0 + Growth(world.time_s());
  for (size_t i = 0; i < bodies_.size(); ++i) {
    double* pos = m->body_pos + 3 * bodies_[i];
    const Eigen::Vector3d now(pos[0], pos[1], pos[2]);
    if (now != written_[i]) body_pos_[i] = now;  // rewritten since: the new unscaled pose
    written_[i] = scale * body_pos_[i];
    for (int k = 0; k < 3; ++k) pos[k] = written_[i][k];
  }
  for (size_t i = 0; i < sites_.size(); ++i) {
    for (int k = 0; k < 3; ++k) m->site_pos[3 * sites_[i] + k] = scale * site_pos_[i][k];
  }
}

void ThermalDrift::Install(World& world, std::shared_ptr<ThermalDrift> self) {
  world.AddKinematicsHook([self](World& w) { self->Apply(w); });
}

}  // namespace testbed::sim
