#include "runner/scenario/scenario_fields.h"
#include "runner/world/joint_eccentricity_errors.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/world/feature_docs.h"
#include "sim/actual_geometry.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Seed 002 Table 5 (D), Table 6 (A), Table 7 (φ); columns δx, δy, δz, εx, εy.
constexpr double kTableD[6][5] = {{-0.00894432, -0.00044766, -0.09097568, -2.8886e-05, 9.9299e-05},
                                  {0.00225915, -0.05434195, -0.00171799, -0.00027847, 0.00043006},
                                  {0.16801637, 0.00185002, -0.03888246, -0.00021782, -0.0004381},
                                  {0.00982289, 0.03792663, 0.00545861, 9.5836e-05, -0.00014458},
                                  {-0.00465192, 0.00250222, 0.31343338, 0.00324521, -0.00115391},
                                  {-0.03546433, -0.02386418, -0.13111638, 0.00084781, 0.00031983}};
constexpr double kTableA[6][5] = {{-0.09438893, -0.010266, -0.1214897, -0.0056238, 0.0062345},
                                  {-0.01861644, -0.11436569, -0.00977474, 0.02706514, -0.02377566},
                                  {0.14699369, -0.02192545, -0.00973498, 0.00430838, 0.02144104},
                                  {0.24364125, -0.00971577, -0.02075261, -0.01180938, 0.00267801},
                                  {-0.1641385, -0.02075231, 0.0408056, -0.00131996, -0.14413296},
                                  {0.00374365, 0.04081512, 0.02455266, 0.01901011, 0.04791811}};
constexpr double kTablePhi[6][5] = {{3.4892e-05, 5.8111e-06, 0, 0, 2.3934e-05},
                                    {0.00017001, 2.8559e-05, 2.3993e-05, 1.7867e-05, 1.827e-07},
                                    {0, 0.00026735, 0, 1.535e-07, 2.1815e-05},
                                    {0, 0, 0, 1.729e-07, 1.6947e-05},
                                    {3.3104e-05, 0, 5.7802e-05, 0, 0.00031557},
                                    {0.00015193, 3.6924e-05, 1.49e-07, 2.7434e-05, 0}};

struct Config {
  std::string robot;
  std::vector<sim::JointMotionErrors> errors;
};

class EccentricityErrors : public WorldFeature {
 public:
  explicit EccentricityErrors(Config config) : config_(std::move(config)) {}

  void Apply(RunContext& context, std::mt19937_64& rng, Truth& truth) const override {
    sim::World& world = context.world();
    const sim::RobotBinding& robot = world.Robot(config_.robot);
    if (truth.HasThermalDrift(config_.robot)) {
      throw std::invalid_argument("world.errors: the " + config_.robot +
                                  "'s joint_eccentricity entry must come before its "
                                  "thermal_drift (it rewrites the links every step)");
    }
    // The joint frames the simulated robot really has: those of an earlier
    // robot_geometry entry, else the nominal ones.
    const sim::ActualGeometry* geometry = truth.Geometry(config_.robot);
    const models::KinematicChain& actual = geometry ? geometry->chain : robot.description->chain;
    auto injector =
        std::make_shared<sim::JointEccentricity>(world, robot, actual, config_.errors, 1e-3, rng());
    sim::JointEccentricity::Install(world, injector);
    world.Forward();
    truth.SetEccentricity(config_.robot, config_.errors);
  }

 private:
  Config config_;
};

std::unique_ptr<WorldFeature> Parse(MapReader& r, const Scenario& scenario) {
  Config c;
  c.robot = ReadScenarioRobot(r, scenario);
  const int n = scenario.ModelRobot(c.robot).num_joints();
  c.errors.assign(static_cast<size_t>(n), sim::JointMotionErrors{});
  const std::string preset = r.String("preset", "none");
  if (preset == "seed_002") {
    if (n != 6)
      r.self().Fail("preset seed_002 is the KR5's (6 joints); " + c.robot + " has " +
                    std::to_string(n));
    c.errors = Seed002Eccentricities();
  } else if (preset != "none") {
    r.Required("preset").Fail("expected 'seed_002' or 'none', got '" + preset + "'");
  }
  const double scale = r.Number("scale", 1.0, Range::Between(0, 100));
  for (sim::JointMotionErrors& j : c.errors) {
    for (sim::PeriodicError& e : j.errors) {
      e.offset *= scale;
      for (auto& t : e.terms) t.amplitude *= scale;
    }
  }
  // Extra harmonics: [joint (1-based), error index 0..4 (dx dy dz ex ey), amplitude (mm or deg),
  // period_deg, phase_rad]
  if (auto extra = r.Optional("harmonics")) {
    for (const YamlValue& h : extra->AsSequence()) {
      const Eigen::VectorXd v = h.AsVector(5);
      const int joint = static_cast<int>(v[0]), error = static_cast<int>(v[1]);
      // Amplitudes beyond 10 mm / 10 deg are no joint eccentricity (the
      // seed's are microns): they break the simulated kinematics instead.
      if (joint < 1 || joint > n || error < 0 || error > 4 || v[3] <= 0 || std::abs(v[2]) > 10.0) {
        h.Fail("expected [joint 1.." + std::to_string(n) +
               ", error 0..4 (dx dy dz ex ey), amplitude (mm or deg, at most 10), period_deg > 0, "
               "phase_rad]");
      }
      const double unit = error < 3 ? 1e-3 : kDeg;
      c.errors[static_cast<size_t>(joint - 1)].errors[static_cast<size_t>(error)].terms.push_back(
          {v[2] * unit, v[3] * kDeg, v[4]});
    }
  }
  if (auto backlash = r.Optional("backlash_urad")) {
    const Eigen::VectorXd b = backlash->AsVector(n, Range::Between(0, 1e5));
    for (int i = 0; i < n; ++i) c.errors[static_cast<size_t>(i)].backlash_rad = b[i] * 1e-6;
  }
  if (auto scatter = r.Optional("rest_scatter_urad")) {
    const Eigen::VectorXd s = scatter->AsVector(n, Range::Between(0, 1e5));
    for (int i = 0; i < n; ++i) c.errors[static_cast<size_t>(i)].rest_scatter_rad = s[i] * 1e-6;
  }
  return std::make_unique<EccentricityErrors>(std::move(c));
}

}  // namespace

std::vector<sim::JointMotionErrors> Seed002Eccentricities() {
  std::vector<sim::JointMotionErrors> out(6);
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 5; ++k) {
      const double unit = k < 3 ? 1e-3 : kDeg;
      sim::PeriodicError& e = out[static_cast<size_t>(j)].errors[static_cast<size_t>(k)];
      e.offset = kTableD[j][k] * unit;
      e.terms = {{kTableA[j][k] * unit, sim::kTwoPi, kTablePhi[j][k]}};
    }
  }
  return out;
}

WorldFeatureType JointEccentricityErrorsType() {
  return {"joint_eccentricity",
          "joint eccentricity (δx δy δz εx εy = D + A·sin(θ + φ) per joint) and backlash; preset "
          "seed_002",
          &Parse,
          {"", JointEccentricityErrorsKeys()}};
}

}  // namespace testbed::runner
