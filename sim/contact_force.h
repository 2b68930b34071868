#pragma once
// Contact between one body and the rest of a robot, as MuJoCo's contact
// solver resolves it (mj_contactForce): the force with which a mocap head
// and the arm that carries the camera platform press on each other. Truth of
// the simulation: for scoring, and as the input of a simulated collision
// detection (which adds its own noise).

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace testbed::sim {

class ContactForceMonitor {
 public:
  /// Contacts between a geom of `body` and a geom of any body in `others`
  /// (names). Throws std::invalid_argument on an unknown name.
  ContactForceMonitor(const mjModel* model, const std::string& body,
                      const std::vector<std::string>& others);
  /// Every body of the subtree rooted at `root` (e.g. a robot's base) counts
  /// as "other". Throws std::invalid_argument on an unknown name.
  static ContactForceMonitor WithSubtree(const mjModel* model, const std::string& body,
                                         const std::string& root);

  /// Sum of the normal forces (N) of the current contacts between the two
  /// sets, valid after mj_step or mj_forward (which fill d->contact and
  /// d->efc_force). Allocation-free.
  double NormalForce(const mjModel* model, const mjData* data) const;

 private:
  ContactForceMonitor(int body, std::vector<char> is_other);

  int body_ = -1;
  std::vector<char> is_other_;  // per body id
};

}  // namespace testbed::sim
