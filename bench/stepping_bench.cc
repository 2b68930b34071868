// The testbed's stepping loop vs bare mj_step on the same model (target:
// overhead ≤ 10 %), plus the cost of a servo update for context.

#include <benchmark/benchmark.h>

#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "sim/mujoco_handles.h"

namespace {

testbed::runner::Scenario PandaScenario() {
  testbed::runner::Scenario s;
  s.name = "bench";
  s.robots = {"panda"};
  s.world.model_path = std::string(TESTBED_MODELS_DIR) + "/panda.xml";
  return s;
}

void BM_BareMjStep(benchmark::State& state) {
  testbed::sim::MjModelPtr m =
      testbed::sim::LoadModel(std::string(TESTBED_MODELS_DIR) + "/panda.xml");
  m->opt.timestep = 0.001;
  // Zero gravity keeps the arm at rest in both loops, so that both step the
  // same physical state and only the loop itself differs.
  mju_zero3(m->opt.gravity);
  testbed::sim::MjDataPtr d(mj_makeData(m.get()));
  // Same start as the testbed's world: every robot at its home pose.
  const auto& panda = testbed::models::Panda();
  for (int i = 0; i < panda.num_joints(); ++i) {
    const int joint = mj_name2id(m.get(), mjOBJ_JOINT, panda.joint_names[i].c_str());
    d->qpos[m->jnt_qposadr[joint]] = panda.q_home_rad[i];
  }
  for (auto _ : state) mj_step(m.get(), d.get());
}

void BM_TestbedStepPhysics(benchmark::State& state) {
  const testbed::runner::Scenario scenario = PandaScenario();
  testbed::runner::RunContext context(scenario, 1, nullptr);
  const bool control = state.range(0) != 0;
  if (!control) mju_zero3(context.world().mutable_model()->opt.gravity);
  for (auto _ : state) context.StepPhysics(control);
  state.SetLabel(control ? "servo update every step" : "no control tick");
}

BENCHMARK(BM_BareMjStep);
BENCHMARK(BM_TestbedStepPhysics)->Arg(0)->Arg(1);

}  // namespace
