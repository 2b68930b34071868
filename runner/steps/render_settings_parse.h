#pragma once
// Parsing of a step's `render:` block.

#include <optional>

#include <mujoco/mujoco.h>

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

/// `step_duration_s`, when the step's length is known before it runs: a
/// `frames` count the step cannot reach at its `fps` is refused (frames are
/// taken at the start and every 1/fps after, so at most
/// floor(duration · fps) + 1 of them).
RenderSettings ParseRenderSettings(const YamlValue& value,
                                   std::optional<double> step_duration_s = std::nullopt);

/// Throws ScenarioError at the `camera` key if it names a camera `model`
/// does not have (listing the ones it has).
void CheckRenderCamera(const RenderSettings& settings, const mjModel& model);

}  // namespace testbed::runner
