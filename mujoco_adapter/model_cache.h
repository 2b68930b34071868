#pragma once
// MJCF compiled once per process: every World of a study gets its own copy
// (mj_copyModel) of the model compiled for the first trial, so that trials
// on parallel threads do not queue for the compiler (MuJoCo's parser and
// compiler run under MujocoLoadMutex) and each may change its copy (the
// injected errors rewrite body poses) without touching the others'.
// A model is known by its file's absolute path and bytes and the composed
// MJCF around it (the scenario's objects); files it includes are taken as
// unchanged while the process runs.

#include <functional>
#include <string>

#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::sim {

/// A copy of the model compiled for `key`, compiling it with `compile`
/// (called under MujocoLoadMutex) the first time.
MjModelPtr CompiledModelCopy(const std::string& key, const std::function<MjModelPtr()>& compile);

/// What the cache did since start-up: compilations, copies handed out and
/// the seconds spent holding the compiler's lock (the serial part of a
/// study's setup).
struct ModelCacheStats {
  long compiles = 0;
  long copies = 0;
  double locked_s = 0.0;
};
ModelCacheStats ModelCacheStatistics();

}  // namespace testbed::sim
