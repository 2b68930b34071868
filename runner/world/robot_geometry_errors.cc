#include "runner/scenario/scenario_fields.h"
#include "runner/world/robot_geometry_errors.h"

#include <algorithm>
#include <map>
#include <random>

#include "calib/geometric_model.h"
#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "runner/run/run_context.h"
#include "runner/world/feature_docs.h"
#include "sim/actual_geometry.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct RandomErrors {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
  double joint_offset_rad = 0.0;
  double base_translation_m = 0.0;
  double base_rotation_rad = 0.0;
  double reflector_m = 0.0;
};

struct GeometryErrorsConfig {
  std::string robot;
  std::map<std::string, double> table;  ///< "d3" → +0.00316 m, "alpha2" → rad, …
  Eigen::VectorXd joint_offsets_rad;    ///< empty: none
  Eigen::Vector3d base_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_rpy_rad = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> reflector_offsets_m;
  std::optional<RandomErrors> random;
};

// Nominal reflector positions in the flange frame, from the loaded model.
std::vector<Eigen::Vector3d> ReflectorsInFlange(const sim::World& world,
                                                const sim::RobotBinding& robot) {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Isometry3d X_WF = world.FlangePose(robot);
  for (const std::string& name : robot.description->reflector_sites) {
    const int site = mj_name2id(world.model(), mjOBJ_SITE, name.c_str());
    if (site < 0) throw std::runtime_error("model has no reflector site '" + name + "'");
    const Eigen::Vector3d p_W(world.data()->site_xpos[3 * site],
                              world.data()->site_xpos[3 * site + 1],
                              world.data()->site_xpos[3 * site + 2]);
    out.push_back(X_WF.inverse() * p_W);
  }
  return out;
}

// A table chain with the config's table entries and joint offsets.
models::KinematicChain TableWithErrors(const models::KinematicChain& nominal,
                                       const GeometryErrorsConfig& config,
                                       const Eigen::Isometry3d& X_WB) {
  std::vector<models::JointGeometry> joints = nominal.joints();
  for (const auto& [key, value] : config.table) {
    const size_t digit = key.find_first_of("0123456789");
    const std::string field = key.substr(0, digit);
    models::JointGeometry& j = joints[static_cast<size_t>(std::stoi(key.substr(digit)) - 1)];
    if (field == "a")
      j.a_m += value;
    else if (field == "d")
      j.d_m += value;
    else if (field == "alpha")
      j.alpha_rad += value;
    else if (field == "theta")
      j.theta_offset_rad += value;
    else if (field == "beta")
      j.beta_rad += value;
  }
  for (int i = 0; i < config.joint_offsets_rad.size(); ++i) {
    joints[static_cast<size_t>(i)].theta_offset_rad += config.joint_offsets_rad[i];
  }
  return models::KinematicChain(joints, X_WB, nominal.X_NT());
}

// A chain given as transforms (a URDF's, a calibrated export's) with joint
// offsets: it has no table to put errors on.
models::KinematicChain WithOffsets(const models::KinematicChain& nominal,
                                   const Eigen::VectorXd& offsets_rad,
                                   const Eigen::Isometry3d& X_WB) {
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<double> theta;
  for (int i = 0; i < nominal.num_joints(); ++i) {
    before.push_back(nominal.before_joint(i));
    after.push_back(nominal.after_joint(i));
    theta.push_back(nominal.theta_offset(i) + (i < offsets_rad.size() ? offsets_rad[i] : 0.0));
  }
  return models::KinematicChain::FromTransforms(before, after, theta, X_WB, nominal.X_NT());
}

class GeometryErrors : public WorldFeature {
 public:
  explicit GeometryErrors(GeometryErrorsConfig config) : config_(std::move(config)) {}

  void Apply(RunContext& context, std::mt19937_64& rng, Truth& truth) const override {
    sim::World& world = context.world();
    const sim::RobotBinding& robot = world.Robot(config_.robot);
    const models::RobotDescription& d = *robot.description;
    // 1. The nominal chain with its explicit errors: table entries (a table
    //    chain only, Parse checks), joint offsets and the base offset, which
    //    moves the chain's own base on its mounting body.
    const Eigen::Isometry3d X_WB =
        models::PoseFromXyzRpy(config_.base_position_m, config_.base_rpy_rad) * d.chain.X_WB();
    const models::KinematicChain chain =
        d.chain.joints().empty() ? WithOffsets(d.chain, config_.joint_offsets_rad, X_WB)
                                 : TableWithErrors(d.chain, config_, X_WB);
    sim::ActualGeometry actual{chain, {}};
    const std::vector<Eigen::Vector3d> reflectors = ReflectorsInFlange(world, robot);
    std::vector<Eigen::Vector3d> offsets(reflectors.size(), Eigen::Vector3d::Zero());
    for (size_t k = 0; k < config_.reflector_offsets_m.size() && k < offsets.size(); ++k) {
      offsets[k] = config_.reflector_offsets_m[k];
    }
    // 2. Random errors on every parameter of the irreducible model, applied
    //    on top through that model (so they are exactly representable).
    if (config_.random) {
      const RandomErrors& s = *config_.random;
      const int K = std::max<int>(1, static_cast<int>(reflectors.size()));
      const std::vector<calib::ModelParameter> params = calib::IrreducibleParameters(chain, K);
      std::vector<std::string> names;
      for (const calib::ModelParameter& p : params) names.push_back(p.name);
      std::vector<Eigen::Vector3d> nominal_reflectors = reflectors;
      if (nominal_reflectors.empty()) nominal_reflectors.push_back(Eigen::Vector3d::Zero());
      const calib::GeometricModel model(chain, nominal_reflectors, names, chain.X_WB());
      Eigen::VectorXd pi(model.num_parameters());
      std::normal_distribution<double> unit(0.0, 1.0);
      using Group = calib::ModelParameter::Group;
      for (int i = 0; i < pi.size(); ++i) {
        const calib::ModelParameter& p = params[static_cast<size_t>(i)];
        double sigma = 0.0;
        switch (p.group) {
          case Group::kBase:
            sigma = p.is_rotation() ? s.base_rotation_rad : s.base_translation_m;
            break;
          case Group::kJointOffset:
            sigma = s.joint_offset_rad;
            break;
          case Group::kLink:
            sigma = p.is_rotation() ? s.rotation_rad : s.translation_m;
            break;
          case Group::kReflector:
            sigma = s.reflector_m;
            break;
          case Group::kCompliance:  // not geometry
            break;
        }
        pi[i] = sigma * unit(rng);
      }
      actual.chain = model.ToChain(pi);
      const std::vector<Eigen::Vector3d> moved = model.Reflectors(pi);
      for (size_t k = 0; k < reflectors.size(); ++k) offsets[k] += moved[k] - reflectors[k];
    }
    for (size_t k = 0; k < reflectors.size(); ++k) {
      const int site = mj_name2id(world.model(), mjOBJ_SITE, d.reflector_sites[k].c_str());
      actual.site_offsets_F.push_back({site, offsets[k]});
    }
    sim::ApplyActualGeometry(world, robot, actual);
    truth.SetGeometry(config_.robot, actual);
  }

 private:
  GeometryErrorsConfig config_;
};

std::unique_ptr<WorldFeature> Parse(MapReader& r, const Scenario& scenario) {
  GeometryErrorsConfig c;
  c.robot = ReadScenarioRobot(r, scenario);
  const models::RobotDescription& d = scenario.ModelRobot(c.robot);
  const int n = d.num_joints();
  if (auto table = r.Optional("table")) {
    if (d.chain.joints().empty()) {
      table->Fail("table entries need a robot described by a joint table (dh, mdh, hayati); the " +
                  c.robot + "'s chain is given as transforms (a URDF's or a calibrated export's): " +
                  "use joint_offsets_rad, base or random");
    }
    MapReader t(*table);
    for (const auto& entry : table->node()) {
      const std::string key = entry.first.Scalar();
      const size_t digit = key.find_first_of("0123456789");
      const std::string field = digit == std::string::npos ? key : key.substr(0, digit);
      int joint = 0;
      if (digit != std::string::npos) joint = std::atoi(key.c_str() + digit);
      const YamlValue value = *t.Optional(key);
      const bool known_field =
          field == "a" || field == "d" || field == "alpha" || field == "theta" || field == "beta";
      if (!known_field || joint < 1 || joint > n) {
        value.Child(entry.first, value.key_path())
            .Fail("expected a table entry a<j>, d<j>, alpha<j>, theta<j> or beta<j> with j in 1.." +
                  std::to_string(n) + " (metres or radians), got '" + key + "'");
      }
      c.table[key] = value.AsNumber(Range::Between(-0.1, 0.1));
    }
  }
  c.joint_offsets_rad =
      r.Vector("joint_offsets_rad", Eigen::VectorXd::Zero(n), Range::Between(-0.1, 0.1));
  if (auto base = r.Optional("base")) {
    MapReader b(*base);
    if (auto p = b.Optional("position_m"))
      c.base_position_m = p->AsVector(3, Range::Between(-0.1, 0.1));
    if (auto p = b.Optional("rpy_deg"))
      c.base_rpy_rad = p->AsVector(3, Range::Between(-5, 5)) * kDeg;
    b.Finish();
  }
  if (auto reflectors = r.Optional("reflectors_m")) {
    const std::vector<YamlValue> items = reflectors->AsSequence();
    if (items.size() > d.reflector_sites.size()) {
      reflectors->Fail("the " + c.robot + " has " + std::to_string(d.reflector_sites.size()) +
                       " reflectors");
    }
    for (const YamlValue& item : items)
      c.reflector_offsets_m.push_back(item.AsVector(3, Range::Between(-0.01, 0.01)));
  }
  if (auto random = r.Optional("random")) {
    MapReader s(*random);
    RandomErrors e;
    e.translation_m = s.Number("translation_m", 0.0, Range::Between(0, 0.01));
    e.rotation_rad = s.Number("rotation_rad", 0.0, Range::Between(0, 0.01));
    e.joint_offset_rad = s.Number("joint_offset_rad", 0.0, Range::Between(0, 0.01));
    e.base_translation_m = s.Number("base_translation_m", 0.0, Range::Between(0, 0.01));
    e.base_rotation_rad = s.Number("base_rotation_rad", 0.0, Range::Between(0, 0.01));
    e.reflector_m = s.Number("reflector_m", 0.0, Range::Between(0, 0.01));
    s.Finish();
    c.random = e;
    // The random part is drawn through the irreducible model of the
    // table-perturbed chain, whose elimination rules need the nominal's
    // aligned axes: a tilt would stop every run later with an obscure
    // message, so it is refused here.
    for (const auto& [key, value] : c.table) {
      if (key.rfind("alpha", 0) == 0 || key.rfind("beta", 0) == 0) {
        r.Required("table").Fail(
            "table entry '" + key +
            "' tilts a joint axis, which random: cannot be drawn on (its irreducible model "
            "needs the nominal's aligned axes): give axis tilts through random.rotation_rad, or "
            "the table errors without random");
      }
    }
  }
  return std::make_unique<GeometryErrors>(std::move(c));
}

}  // namespace

WorldFeatureType RobotGeometryErrorsType() {
  return {
      "robot_geometry",
      "static geometric errors: table entries, joint offsets, base, reflectors, random irreducible",
      &Parse,
      {"", RobotGeometryErrorsKeys()}};
}

}  // namespace testbed::runner
