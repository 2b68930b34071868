#include "sim/integrators.h"

#include <utility>

#include <mujoco/mujoco.h>

namespace testbed::sim {
namespace {

constexpr std::pair<std::string_view, int> kIntegrators[] = {
    {"euler", mjINT_EULER}, {"rk4", mjINT_RK4}, {"implicit", mjINT_IMPLICIT}};

}  // namespace

std::optional<int> IntegratorByName(std::string_view name) {
  for (const auto& [known, value] : kIntegrators)
    if (known == name) return value;
  return std::nullopt;
}

std::string IntegratorNames() {
  std::string names;
  for (const auto& [known, value] : kIntegrators) {
    if (!names.empty()) names += ", ";
    names += known;
  }
  return names;
}

}  // namespace testbed::sim
