#pragma once
// Parsing of a step's `render:` block.

#include "runner/scenario/scenario.h"
#include "runner/scenario/yaml_reader.h"

namespace testbed::runner {

RenderSettings ParseRenderSettings(const YamlValue& value);

}  // namespace testbed::runner
