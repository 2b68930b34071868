#pragma once
// `world.errors: - type: robot_dynamics`: the simulated robot's dynamics
// differ from the nominal model the controllers use: link masses, centres of
// mass and inertias (a table per link, or seeded uniform draws on every
// link), joint friction (Coulomb and viscous), rotor armature, a payload on
// the flange and, on a model with elastic joints, the joint stiffness.
// Applied through sim::ApplyDynamics; what the robot really is goes into
// the run's Truth (Truth::Dynamics), for scoring only.

#include "runner/world/world_feature.h"

namespace testbed::runner {

WorldFeatureType RobotDynamicsErrorsType();

}  // namespace testbed::runner
