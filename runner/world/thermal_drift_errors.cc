#include "runner/world/thermal_drift_errors.h"

#include <memory>
#include <stdexcept>

#include "runner/run/run_context.h"
#include "runner/scenario/scenario_fields.h"
#include "runner/world/feature_docs.h"
#include "sim/thermal_drift.h"

namespace testbed::runner {
namespace {

struct Config {
  std::string robot;
  sim::ThermalDriftOptions options;
};

class ThermalDriftErrors : public WorldFeature {
 public:
  explicit ThermalDriftErrors(Config config) : config_(std::move(config)) {}

  void Apply(RunContext& context, std::mt19937_64& /*rng*/, Truth& truth) const override {
    sim::World& world = context.world();
    auto drift =
        std::make_shared<sim::ThermalDrift>(world, world.Robot(config_.robot), config_.options);
    sim::ThermalDrift::Install(world, drift);
    world.Forward();
    truth.SetThermalDrift(config_.robot);
  }

 private:
  Config config_;
};

std::unique_ptr<WorldFeature> Parse(MapReader& r, const Scenario& scenario) {
  Config c;
  c.robot = ReadScenarioRobot(r, scenario);
  const YamlValue source = r.Required("source");
  if (source.AsString().empty()) source.Fail("name where the magnitudes come from");
  sim::ThermalDriftOptions& o = c.options;
  o.expansion_per_K = 1e-6 * r.Required("expansion_um_per_m_K").AsNumber(Range::Between(0, 100));
  o.delta_K = r.Required("delta_K").AsNumber(Range::Between(-50, 50));
  o.time_constant_s = r.Number("time_constant_s", o.time_constant_s, Range::Between(0, 1e6));
  if (o.expansion_per_K == 0.0 || o.delta_K == 0.0) {
    r.self().Fail(
        "a thermal drift without a magnitude (expansion_um_per_m_K and delta_K must "
        "not be 0)");
  }
  return std::make_unique<ThermalDriftErrors>(std::move(c));
}

}  // namespace

WorldFeatureType ThermalDriftErrorsType() {
  return {"thermal_drift",
          "links that grow as the robot warms up: 1 + α·ΔT·(1 − exp(−t/τ)) on every link offset",
          &Parse,
          {"", ThermalDriftErrorsKeys()}};
}

}  // namespace testbed::runner
