// Physics steps per second of every bundled MJCF scene (models/*.xml), as
// MuJoCo's testspeed measures them: bare mj_step from the model's initial
// state at its own timestep, no control. The counters give the model's size
// and the real-time factor (simulated seconds per wall-clock second); the
// anchor for the testbed's own loop is bench/stepping_bench.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "mujoco_adapter/mujoco_handles.h"

namespace {

void StepScene(benchmark::State& state, const std::string& file) {
  const testbed::sim::MjModelPtr m = testbed::sim::LoadModel(file);
  const testbed::sim::MjDataPtr d(mj_makeData(m.get()));
  for (auto _ : state) mj_step(m.get(), d.get());
  state.SetItemsProcessed(state.iterations());  // steps per second
  state.counters["bodies"] = m->nbody;
  state.counters["dofs"] = m->nv;
  state.counters["timestep_ms"] = 1e3 * m->opt.timestep;
  state.counters["real_time_factor"] = benchmark::Counter(
      m->opt.timestep * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// One benchmark per scene, registered before main runs.
const bool registered = [] {
  std::vector<std::filesystem::path> scenes;
  for (const auto& entry : std::filesystem::directory_iterator(TESTBED_MODELS_DIR)) {
    if (entry.path().extension() == ".xml") scenes.push_back(entry.path());
  }
  std::sort(scenes.begin(), scenes.end());
  for (const std::filesystem::path& scene : scenes) {
    benchmark::RegisterBenchmark(
        ("BM_StepScene/" + scene.stem().string()).c_str(),
        [file = scene.string()](benchmark::State& s) { StepScene(s, file); })
        ->MinTime(0.5);
  }
  return true;
}();

}  // namespace
