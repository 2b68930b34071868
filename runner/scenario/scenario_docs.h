#pragma once
// The key tables of a scenario file's top level and of its `world:` map
// (runner/scenario/docs/), which the loader's readers are checked against
// and `testbed describe scenario` / `describe world` print. Steps and the
// world's errors and sensors have tables of their own, by type.

#include "runner/scenario/key_docs.h"

namespace testbed::runner {

const KeyTable& ScenarioKeys();
const KeyTable& WorldKeys();

}  // namespace testbed::runner
