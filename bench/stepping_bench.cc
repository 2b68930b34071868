// The testbed's stepping loop vs bare mj_step on the same model (target:
// overhead ≤ 10 %), plus the cost of a servo update for context: on the
// Panda alone and on models/scene.xml (four arms, one inverse-dynamics pass
// per control tick for all of them, beside one pass per servo as before).

#include <benchmark/benchmark.h>

#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "mujoco_adapter/mujoco_handles.h"

namespace {

// Arg 0: the Panda alone (panda.xml); 1: models/scene.xml (Panda, KR5, YuMi).
std::string ModelFile(int which) {
  return std::string(TESTBED_MODELS_DIR) + (which == 0 ? "/panda.xml" : "/scene.xml");
}
std::vector<std::string> Robots(int which) {
  if (which == 0) return {"panda"};
  return {"panda", "kr5", "yumi_left", "yumi_right"};
}

testbed::runner::Scenario BenchScenario(int which) {
  testbed::runner::Scenario s;
  s.name = "bench";
  s.robots = Robots(which);
  s.world.model_path = ModelFile(which);
  return s;
}

// The anchor: MuJoCo's own loop on the same model.
void BM_BareMjStep(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  testbed::sim::MjModelPtr m = testbed::sim::LoadModel(ModelFile(which));
  m->opt.timestep = 0.001;
  // Zero gravity keeps the arms at rest in both loops, so that both step the
  // same physical state and only the loop itself differs.
  mju_zero3(m->opt.gravity);
  testbed::sim::MjDataPtr d(mj_makeData(m.get()));
  // Same start as the testbed's world: every robot at its home pose.
  for (const std::string& name : Robots(which)) {
    const auto& robot = testbed::models::RobotByName(name);
    for (int i = 0; i < robot.num_joints(); ++i) {
      const int joint = mj_name2id(m.get(), mjOBJ_JOINT, robot.joint_names[i].c_str());
      d->qpos[m->jnt_qposadr[joint]] = robot.q_home_rad[i];
    }
  }
  for (auto _ : state) mj_step(m.get(), d.get());
  state.SetLabel(which == 0 ? "panda.xml (anchor)" : "scene.xml (anchor)");
}

// Arg 1: 0 no control tick, 1 every step a control tick (one inverse-dynamics
// pass for all servos), 2 every step each servo with its own pass (the
// former cost).
void BM_TestbedStepPhysics(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const int mode = static_cast<int>(state.range(1));
  const testbed::runner::Scenario scenario = BenchScenario(which);
  testbed::runner::RunContext context(scenario, 1, nullptr);
  if (mode == 0) mju_zero3(context.world().mutable_model()->opt.gravity);
  std::vector<testbed::runner::RobotServo*> servos;
  for (const std::string& name : Robots(which)) servos.push_back(&context.Servo(name));
  for (auto _ : state) {
    if (mode == 2) {
      for (auto* servo : servos) servo->Update(context.world());
      context.StepPhysics(false);
    } else {
      context.StepPhysics(mode == 1);
    }
  }
  const char* what[3] = {"no control tick", "control tick every step: one inverse pass",
                         "control tick every step: one inverse pass per servo"};
  state.SetLabel(std::string(which == 0 ? "panda.xml: " : "scene.xml: ") + what[mode]);
}

BENCHMARK(BM_BareMjStep)->Arg(0)->Arg(1)->MeasureProcessCPUTime();
BENCHMARK(BM_TestbedStepPhysics)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({1, 2})
    ->MeasureProcessCPUTime();

}  // namespace
