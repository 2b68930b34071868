#include "runner/run/run_context.h"

#include "runner/run/interrupt.h"
#include "runner/world/simulated_robot.h"

#include <cmath>
#include <stdexcept>

namespace testbed::runner {

RunContext::RunContext(const Scenario& scenario, std::uint64_t seed, FrameRecorder* recorder)
    : scenario_(scenario), streams_(seed), recorder_(recorder) {
  sim::World::Options options;
  options.mjcf_path = scenario.world.model_path;
  options.timestep_s = scenario.world.timestep_s;
  options.integrator = scenario.world.integrator;
  options.objects = scenario.world.objects;
  options.robots = scenario.OwnRobots();
  world_ = std::make_unique<sim::World>(options);
  for (const std::string& name : scenario.robots) {
    // Throws if absent; the arm is simulated as the description it fits.
    world_->SetDescription(name, &SimulatedDescription(scenario, *world_, name));
  }
  // Injected errors, then sensors, then every robot back at home on the
  // (possibly changed) geometry.
  for (const auto* list : {&scenario.world.errors, &scenario.world.sensors}) {
    for (const WorldFeatureEntry& entry : *list) {
      if (entry.fixed_seed) {
        // Its own run seed, same stream name: the draws the entry would
        // make in a run seeded with fixed_seed.
        std::mt19937_64 fixed(StreamSeed(*entry.fixed_seed, entry.stream));
        entry.feature->Apply(*this, fixed, truth_);
      } else {
        entry.feature->Apply(*this, Rng(entry.stream), truth_);
      }
    }
  }
  world_->ResetToHome();
  // Every robot in the scene is servoed, listed or not: an unpowered arm
  // would fall onto its neighbours.
  dynamics_ = std::make_unique<control::NominalDynamics>(scenario.world.model_path);
  for (const sim::RobotBinding& robot : world_->robots()) {
    auto servo =
        std::make_unique<RobotServo>(robot, scenario.Robot(robot.description->name), *dynamics_);
    servo->HoldCurrent(*world_);
    servos_.push_back(std::move(servo));
  }
}

RobotServo& RunContext::Servo(const std::string& robot) {
  for (auto& servo : servos_) {
    if (servo->robot().description->name == robot) return *servo;
  }
  throw std::invalid_argument("no servo for robot '" + robot + "'");
}

void RunContext::StepPhysics(bool control_tick) {
  ThrowIfInterrupted();
  if (control_tick) {
    // One inverse-dynamics pass for every arm's feedforward.
    bool any = false;
    for (auto& servo : servos_) any = servo->PrepareFeedforward(*world_) || any;
    if (any) dynamics_->Solve();
    for (auto& servo : servos_) servo->Apply(*world_);
  }
  world_->Step();
  if (recorder_ != nullptr) recorder_->MaybeCapture(*world_, overlay_);
}

void RunContext::BeginStepOverlay(const std::string& step, const std::string& type) {
  overlay_ = {};
  overlay_.text.top_left = scenario_.name + "\n" + step + " (" + type + ")";
}

void RunContext::SetMetric(const std::string& step, const std::string& name, double value) {
  const std::string key = step + "." + name;
  if (!std::isfinite(value)) {
    throw std::runtime_error("step '" + step + "' produced a non-finite value for " + key);
  }
  metrics_[key] = value;
}

Series& RunContext::AddSeries(const std::string& step, const std::string& what,
                              std::vector<std::string> columns) {
  const std::string stem = step + "_" + what;
  for (const Series& s : series_) {
    if (s.stem() == stem) throw std::invalid_argument("series " + stem + " recorded twice");
  }
  return series_.emplace_back(stem, std::move(columns), !output_dir_.empty());
}

}  // namespace testbed::runner
