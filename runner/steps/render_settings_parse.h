#pragma once
// Parsing of a step's `render:` block.

#include <mujoco/mujoco.h>

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

RenderSettings ParseRenderSettings(const YamlValue& value);

/// Throws ScenarioError at the `camera` key if it names a camera `model`
/// does not have (listing the ones it has).
void CheckRenderCamera(const RenderSettings& settings, const mjModel& model);

}  // namespace testbed::runner
