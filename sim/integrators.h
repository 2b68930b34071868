#pragma once
// The integrators a scenario may choose (`world.integrator`), by name: the
// one table the scenario loader checks against and the world applies.

#include <optional>
#include <string>
#include <string_view>

namespace testbed::sim {

/// MuJoCo's mjtIntegrator for "euler", "rk4" or "implicit"; nullopt for any
/// other name.
std::optional<int> IntegratorByName(std::string_view name);
/// The names IntegratorByName knows, "euler, rk4, implicit", for messages.
std::string IntegratorNames();

}  // namespace testbed::sim
