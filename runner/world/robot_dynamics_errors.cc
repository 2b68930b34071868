#include "runner/scenario/scenario_fields.h"
#include "runner/world/robot_dynamics_errors.h"

#include <memory>
#include <optional>
#include <random>

#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/scenario/scenario_error.h"
#include "runner/world/feature_docs.h"
#include "sim/world.h"
#include "sim/robot_dynamics.h"

namespace testbed::runner {
namespace {

// A change to one link's inertial parameters (table entry).
struct LinkChange {
  int link = 0;                                            ///< 0-based
  std::optional<double> mass_kg;                           ///< absolute, replaces the nominal
  double mass_relative = 0.0;                              ///< m ← m·(1 + r)
  Eigen::Vector3d com_offset_m = Eigen::Vector3d::Zero();  ///< in the link frame
  double inertia_relative = 0.0;                           ///< I ← I·(1 + r)
};

// Uniform draws in ±bound on every link.
struct RandomLinks {
  double mass_relative = 0.0;
  double com_m = 0.0;  ///< per axis
  double inertia_relative = 0.0;
};

struct Config {
  std::string robot;
  std::vector<LinkChange> links;
  std::optional<RandomLinks> random;
  Eigen::VectorXd coulomb_Nm, viscous_Nms_per_rad, armature_kgm2;
  models::Payload payload;
  Eigen::VectorXd stiffness_Nm_per_rad, elastic_damping_Nms_per_rad;
  double stiffness_random_relative = 0.0;
  // Where the elastic keys were written, for CheckWorld's message.
  std::optional<SourceLocation> elastic_where;
  std::string elastic_key_path;
};

void Change(models::BodyInertia* b, double mass_relative, const Eigen::Vector3d& com_offset,
            double inertia_relative) {
  b->mass_kg *= 1.0 + mass_relative;
  b->com_m += com_offset;
  // One factor for the whole tensor keeps it physical (triangle inequality).
  b->inertia_kgm2 *= 1.0 + inertia_relative;
}

class DynamicsErrors : public WorldFeature {
 public:
  explicit DynamicsErrors(Config config) : config_(std::move(config)) {}

  void CheckWorld(const sim::World& world) const override {
    if (config_.elastic_where && world.HasRobot(config_.robot) &&
        !world.Robot(config_.robot).elastic()) {
      throw ScenarioError(*config_.elastic_where, config_.elastic_key_path,
                          "joint stiffness needs a model with elastic joints (hinges "
                          "'<joint>_elastic', e.g. models/panda_elastic.xml); the " +
                              config_.robot + " of this model has rigid joints");
    }
  }

  void Apply(RunContext& context, std::mt19937_64& rng, Truth& truth) const override {
    sim::World& world = context.world();
    const sim::RobotBinding& robot = world.Robot(config_.robot);
    CheckWorld(world);
    sim::ActualDynamics actual = sim::ReadDynamics(world, robot);
    for (const LinkChange& c : config_.links) {
      models::BodyInertia& b = actual.links[static_cast<size_t>(c.link)];
      if (c.mass_kg) b.mass_kg = *c.mass_kg;
      Change(&b, c.mass_relative, c.com_offset_m, c.inertia_relative);
    }
    // Draws in a fixed order (link by link: mass, COM x y z, inertia), so a
    // table or friction entry does not change them.
    if (config_.random) {
      const RandomLinks& s = *config_.random;
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      for (models::BodyInertia& b : actual.links) {
        const double mass = s.mass_relative * unit(rng);
        Eigen::Vector3d com;
        for (int a = 0; a < 3; ++a) com[a] = s.com_m * unit(rng);
        Change(&b, mass, com, s.inertia_relative * unit(rng));
      }
    }
    if (config_.coulomb_Nm.size() > 0) actual.coulomb_Nm = config_.coulomb_Nm;
    if (config_.viscous_Nms_per_rad.size() > 0)
      actual.viscous_Nms_per_rad = config_.viscous_Nms_per_rad;
    if (config_.armature_kgm2.size() > 0) actual.armature_kgm2 = config_.armature_kgm2;
    actual.payload = config_.payload;
    if (config_.stiffness_Nm_per_rad.size() > 0)
      actual.stiffness_Nm_per_rad = config_.stiffness_Nm_per_rad;
    if (config_.stiffness_random_relative > 0.0) {
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      for (int i = 0; i < actual.stiffness_Nm_per_rad.size(); ++i)
        actual.stiffness_Nm_per_rad[i] *= 1.0 + config_.stiffness_random_relative * unit(rng);
    }
    if (config_.elastic_damping_Nms_per_rad.size() > 0)
      actual.elastic_damping_Nms_per_rad = config_.elastic_damping_Nms_per_rad;
    sim::ApplyDynamics(world, robot, actual);
    truth.SetDynamics(config_.robot, actual);
  }

 private:
  Config config_;
};

std::unique_ptr<WorldFeature> Parse(MapReader& r, const Scenario& scenario) {
  Config c;
  c.robot = ReadScenarioRobot(r, scenario);
  const int n = scenario.ModelRobot(c.robot).num_joints();
  if (auto links = r.Optional("links")) {
    for (const YamlValue& item : links->AsSequence()) {
      MapReader l(item);
      LinkChange change;
      change.link = static_cast<int>(l.Required("link").AsInteger(Range::Between(1, n))) - 1;
      if (auto mass = l.Optional("mass_kg")) change.mass_kg = mass->AsNumber(Range::Positive());
      change.mass_relative = l.Number("mass_relative", 0.0, Range::Between(-0.9, 10));
      change.com_offset_m =
          l.Vector("com_offset_m", Eigen::Vector3d::Zero(), Range::Between(-0.5, 0.5));
      change.inertia_relative = l.Number("inertia_relative", 0.0, Range::Between(-0.9, 10));
      l.Finish();
      c.links.push_back(change);
    }
  }
  if (auto random = r.Optional("random")) {
    MapReader s(*random);
    RandomLinks e;
    e.mass_relative = s.Number("mass_relative", 0.0, Range::Between(0, 0.9));
    e.com_m = s.Number("com_m", 0.0, Range::Between(0, 0.1));
    e.inertia_relative = s.Number("inertia_relative", 0.0, Range::Between(0, 0.9));
    s.Finish();
    c.random = e;
  }
  // Per-joint values of the simulated robot; absent: the model's own.
  auto per_joint = [&](const char* key, const Range& range) {
    const std::optional<YamlValue> v = r.Optional(key);
    return v ? v->AsVector(n, range) : Eigen::VectorXd();
  };
  c.coulomb_Nm = per_joint("coulomb_Nm", Range::Between(0, 100));
  c.viscous_Nms_per_rad = per_joint("viscous_Nms_per_rad", Range::Between(0, 1000));
  c.armature_kgm2 = per_joint("armature_kgm2", Range::Between(0, 100));
  if (auto payload = r.Optional("payload")) c.payload = ReadPayload(*payload);
  // Before the reads below: a default they fill in is no key the file gave.
  // A zero stiffness_random_relative asks for no elasticity (it is what
  // `dump` writes for an error without one), so it needs no elastic model.
  for (const char* key :
       {"stiffness_Nm_per_rad", "stiffness_random_relative", "elastic_damping_Nms_per_rad"}) {
    const std::optional<YamlValue> v = r.Optional(key);
    if (!v || c.elastic_where) continue;
    if (std::string(key) == "stiffness_random_relative" &&
        v->AsNumber(Range::Between(0, 0.9)) == 0.0)
      continue;
    c.elastic_where = v->where();
    c.elastic_key_path = v->key_path();
  }
  c.stiffness_Nm_per_rad = per_joint("stiffness_Nm_per_rad", Range::Between(1, 1e8));
  c.stiffness_random_relative = r.Number("stiffness_random_relative", 0.0, Range::Between(0, 0.9));
  c.elastic_damping_Nms_per_rad = per_joint("elastic_damping_Nms_per_rad", Range::Between(0, 1e4));
  return std::make_unique<DynamicsErrors>(std::move(c));
}

}  // namespace

WorldFeatureType RobotDynamicsErrorsType() {
  return {"robot_dynamics",
          "dynamics errors: link mass/COM/inertia (table or random), friction, armature, payload, "
          "joint stiffness (elastic models)",
          &Parse,
          {"", RobotDynamicsErrorsKeys()}};
}

}  // namespace testbed::runner
