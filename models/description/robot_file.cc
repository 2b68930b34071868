#include "models/description/robot_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "models/description/element_names.h"
#include "models/description/shortest_decimal.h"
#include "models/description/text_file.h"
#include "models/description/urdf_reader.h"
#include "models/description/yaml_fields.h"
#include "models/kinematics/elementary_transforms.h"

namespace testbed::models {
namespace {

// The catalog's degrees: x · (π / 180), the same double as the former C++
// tables' `x * kDeg` (and, for 90, 45 and 135, as π/2, π/4 and 3π/4).
constexpr double kDeg = std::numbers::pi / 180.0;

double Scale(const std::string& suffix) { return suffix.starts_with("_deg") ? kDeg : 1.0; }

void RequirePositive(const Field& where, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(v[i] > 0.0))
      where.Fail("expected positive values, entry " + std::to_string(i) + " is not");
  }
}

// Beyond a kilometre a length is a typo, and the URDF export (whose reader
// holds the same bound) would refuse the robot.
constexpr double kMaxLength_m = 1000.0;

double Length(const Field& v) {
  const double x = v.Number();
  if (!(std::abs(x) <= kMaxLength_m)) {
    v.Fail("expected a length within 1000 m, got " + ShortestDecimal(x));
  }
  return x;
}

Eigen::Vector3d Position(const Field& v) {
  const Eigen::Vector3d p = v.Vector(3);
  if (!(p.cwiseAbs().maxCoeff() <= kMaxLength_m)) {
    v.Fail("expected coordinates within 1000 m");
  }
  return p;
}

// An angle given as `key_deg` or `key_rad`.
double Angle(Fields& f, const std::string& key) {
  std::string suffix;
  const Field v = f.OneOf(key, "_deg", "_rad", &suffix);
  return v.Number() * Scale(suffix);
}

// A per-joint angle vector given as `key_deg` or `key_rad` (`per` is "" or
// "_s", "_s2" for rates), optionally required to be positive.
Eigen::VectorXd Angles(Fields& f, const std::string& key, const std::string& per, int n,
                       bool positive = false) {
  std::string suffix;
  const Field v = f.OneOf(key, "_deg" + per, "_rad" + per, &suffix);
  const Eigen::VectorXd out = v.Vector(n) * Scale(suffix);
  if (positive) RequirePositive(v, out);
  return out;
}

// X from {position_m: [x, y, z], rpy_deg | rpy_rad: [r, p, y]}, applied as
// Rx(r)·Ry(p)·Rz(y) (PoseFromXyzRpy). Zero angles give exactly the
// translation, so that a tool offset is the same matrix as TransZ(d).
Eigen::Isometry3d ReadPose(const Field& value) {
  Fields f(value);
  const Eigen::Vector3d p = Position(f.Required("position_m"));
  std::string suffix;
  const Field angles = f.OneOf("rpy", "_deg", "_rad", &suffix);
  const Eigen::Vector3d rpy = angles.Vector(3) * Scale(suffix);
  f.Finish();
  if (rpy.isZero(0.0)) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = p;
    return X;
  }
  return PoseFromXyzRpy(p, rpy);
}

// One row of the joint table: a convention row (dh, mdh, hayati) or a general
// `transforms` row, A_i(q) = before · Rz(q + θ) · after, the form of the
// identified chains (KinematicChain::FromTransforms) a calibration exports.
struct JointRow {
  bool transforms = false;
  JointGeometry table;
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();
};

JointRow ReadJoint(const Field& row) {
  Fields f(row);
  JointRow out;
  JointGeometry& j = out.table;
  const Field convention = f.Required("convention");
  const std::string c = convention.String();
  if (c == "transforms") {
    out.transforms = true;
    out.before = ReadPose(f.Required("before"));
    out.after = ReadPose(f.Required("after"));
    j.theta_offset_rad = Angle(f, "theta");
    f.Finish();
    return out;
  }
  if (c == "dh") {
    j.convention = JointConvention::kDenavitHartenberg;
  } else if (c == "mdh") {
    j.convention = JointConvention::kModifiedDenavitHartenberg;
  } else if (c == "hayati") {
    j.convention = JointConvention::kHayati;
  } else {
    convention.Fail("expected dh, mdh, hayati or transforms, got '" + c + "'");
  }
  j.a_m = Length(f.Required("a_m"));
  j.alpha_rad = Angle(f, "alpha");
  j.d_m = Length(f.Required("d_m"));
  j.theta_offset_rad = Angle(f, "theta");
  if (j.convention == JointConvention::kHayati) j.beta_rad = Angle(f, "beta");
  f.Finish();
  return out;
}

ControllerAngles ReadControllerAngles(const Field& value, int n) {
  Fields f(value);
  ControllerAngles c;
  const Field sign = f.Required("sign");
  c.sign = sign.Vector(n);
  for (int i = 0; i < n; ++i) {
    if (c.sign[i] != 1.0 && c.sign[i] != -1.0) sign.Fail("expected +1 or -1 per joint");
  }
  c.offset_rad = Angles(f, "offset", "", n);
  f.Finish();
  return c;
}

// kinematics: the joint table and the base and tool transforms.
KinematicChain ReadKinematics(const Field& value) {
  Fields f(value);
  const std::vector<Field> rows = f.Required("joints").Sequence();
  std::vector<JointRow> joints;
  for (const Field& row : rows) joints.push_back(ReadJoint(row));
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_NT = Eigen::Isometry3d::Identity();
  if (auto base = f.Optional("base")) X_WB = ReadPose(*base);
  if (auto tool = f.Optional("tool")) X_NT = ReadPose(*tool);
  f.Finish();
  // A chain is either a convention table or general transforms throughout:
  // a table chain keeps its joints() (which Table3Rows and the circle point
  // method need), a transforms chain has none.
  const bool transforms = joints.front().transforms;
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].transforms != transforms) {
      Fields(rows[i])
          .Required("convention")
          .Fail("expected every row to be 'transforms' or none (row 1 " +
                std::string(transforms ? "is" : "is not") + ")");
    }
  }
  if (!transforms) {
    std::vector<JointGeometry> table;
    for (const JointRow& j : joints) table.push_back(j.table);
    return KinematicChain(std::move(table), X_WB, X_NT);
  }
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<double> theta;
  for (const JointRow& j : joints) {
    before.push_back(j.before);
    after.push_back(j.after);
    theta.push_back(j.table.theta_offset_rad);
  }
  return KinematicChain::FromTransforms(std::move(before), std::move(after), std::move(theta), X_WB,
                                        X_NT);
}

// A per-joint angle vector as Angles, or, absent, the URDF's (which must
// then give every joint one: `what` names the URDF's attribute).
Eigen::VectorXd AnglesOr(Fields& f, const std::string& key, const std::string& per, int n,
                         const Eigen::VectorXd* urdf, const std::string& what,
                         bool positive = false) {
  if (urdf == nullptr || f.Optional(key + "_deg" + per) || f.Optional(key + "_rad" + per)) {
    return Angles(f, key, per, n, positive);
  }
  for (int i = 0; i < n; ++i) {
    if (std::isnan((*urdf)[i])) {
      f.self().Fail("the URDF gives joint " + std::to_string(i + 1) + " no " + what + ": give " +
                    key + "_deg" + per + " or " + key + "_rad" + per);
    }
  }
  return *urdf;
}

// limits: every key required, or with a URDF every key but the
// accelerations (URDF has none) optional, taken from its <limit>s.
void ReadLimits(const Field& value, const UrdfChain* urdf, RobotDescription* r) {
  const int n = r->num_joints();
  Fields f(value);
  r->q_min_rad = AnglesOr(f, "q_min", "", n, urdf ? &urdf->q_min_rad : nullptr, "lower limit");
  r->q_max_rad = AnglesOr(f, "q_max", "", n, urdf ? &urdf->q_max_rad : nullptr, "upper limit");
  r->dq_max_rad_s =
      AnglesOr(f, "dq_max", "_s", n, urdf ? &urdf->dq_max_rad_s : nullptr, "velocity limit", true);
  r->ddq_max_rad_s2 = Angles(f, "ddq_max", "_s2", n, true);
  const std::optional<Field> tau =
      urdf ? f.Optional("tau_max_Nm") : std::optional<Field>(f.Required("tau_max_Nm"));
  if (tau) {
    r->tau_max_Nm = tau->Vector(n);
    RequirePositive(*tau, r->tau_max_Nm);
  } else {
    for (int i = 0; i < n; ++i) {
      if (std::isnan(urdf->tau_max_Nm[i])) {
        value.Fail("the URDF gives joint " + std::to_string(i + 1) +
                   " no effort limit: give tau_max_Nm");
      }
    }
    r->tau_max_Nm = urdf->tau_max_Nm;
  }
  f.Finish();
  for (int i = 0; i < n; ++i) {
    if (!(r->q_min_rad[i] < r->q_max_rad[i])) {
      value.Fail("joint " + std::to_string(i + 1) + ": q_min must be below q_max");
    }
  }
}

// urdf: {file, base_link, tip_link}: the chain, limits and masses from a
// URDF (models/description/urdf_reader.h); the file is relative to the
// description's folder.
UrdfChain ReadUrdf(const Field& value) {
  Fields f(value);
  const Field file = f.Required("file");
  UrdfChainOptions options;
  if (auto base = f.Optional("base_link")) options.base_link = base->String();
  if (auto tip = f.Optional("tip_link")) options.tip_link = tip->String();
  f.Finish();
  std::filesystem::path urdf = file.String();
  if (urdf.is_relative()) urdf = std::filesystem::path(value.file()).parent_path() / urdf;
  if (!IsRegularFile(urdf.string())) file.Fail("no such file: " + urdf.string());
  return ReadUrdfChain(urdf.string(), options);
}

void ReadServo(const Field& value, RobotDescription* r) {
  Fields f(value);
  const Field kp = f.Required("kp_Nm_per_rad");
  const Field kd = f.Required("kd_Nms_per_rad");
  r->kp_Nm_per_rad = kp.Vector(r->num_joints());
  r->kd_Nms_per_rad = kd.Vector(r->num_joints());
  RequirePositive(kp, r->kp_Nm_per_rad);
  RequirePositive(kd, r->kd_Nms_per_rad);
  f.Finish();
}

// The names an MJCF written from a URDF-based description gets unless its
// mjcf: block names them: the URDF's links and joints, `<joint>_motor`,
// `<robot>_flange`; masses from the URDF's inertials when every link has one.
void UrdfMjcfDefaults(const UrdfChain& urdf, RobotDescription* r) {
  r->base_body = urdf.base_link;
  r->flange_site = r->name + "_flange";
  r->link_bodies = urdf.link_names;
  r->joint_names = urdf.joint_names;
  r->actuator_names.clear();
  for (const std::string& j : urdf.joint_names) r->actuator_names.push_back(j + "_motor");
  if (urdf.link_masses_kg.allFinite()) r->link_masses_kg = urdf.link_masses_kg;
}

void RequireElementName(const Field& where, const std::string& name) {
  if (!IsElementName(name)) {
    where.Fail(std::string("expected a name of ") + kElementNameRule + ", got " + QuotedName(name));
  }
}

// MJCF elements of one kind share one namespace, and the URDF export names
// its links and joints by them: a name given twice would merge two bodies
// (joints, actuators, sites) into one, so it is refused at its key. `others`
// are the names the list must not repeat either (the base body for the
// links, the flange site for the reflectors), with what they are.
void RequireDistinct(const Field& where, const std::vector<std::string>& names,
                     const std::vector<std::pair<std::string, std::string>>& others = {}) {
  for (size_t i = 0; i < names.size(); ++i) {
    RequireElementName(where, names[i]);
    for (size_t j = 0; j < i; ++j) {
      if (names[j] == names[i]) {
        where.Fail("expected distinct names, got '" + names[i] + "' twice");
      }
    }
    for (const auto& [other, what] : others) {
      if (other == names[i])
        where.Fail("expected names other than the " + what + " '" + other + "'");
    }
  }
}

// mjcf: the names, all required, or with a URDF all optional (defaults
// above; reflector sites then default to `<robot>_reflector<k>`).
void ReadMjcfNames(const Field& value, bool from_urdf, RobotDescription* r) {
  const int n = r->num_joints();
  Fields f(value);
  const auto key = [&](const std::string& k) {
    return from_urdf ? f.Optional(k) : std::optional<Field>(f.Required(k));
  };
  // The bundled MJCF files tests/models checks: none for a robot of one's own.
  if (auto files = f.Optional("model_files")) {
    for (const Field& file : files->Sequence()) {
      r->model_files.push_back(file.String());
      // A control character (a NUL above all) names no file, and no YAML
      // scalar writes it back.
      const std::string& name = r->model_files.back();
      if (name.empty() || std::any_of(name.begin(), name.end(), [](char c) {
            return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
          })) {
        file.Fail("expected a file name without control characters");
      }
    }
  }
  if (auto v = key("base_body")) {
    r->base_body = v->String();
    RequireElementName(*v, r->base_body);
  }
  if (auto v = key("flange_site")) {
    r->flange_site = v->String();
    RequireElementName(*v, r->flange_site);
  }
  if (auto v = key("link_bodies")) r->link_bodies = v->Strings(n);
  if (auto v = key("joints")) r->joint_names = v->Strings(n);
  if (auto v = key("actuators")) r->actuator_names = v->Strings(n);
  if (auto sites = f.Optional("reflector_sites")) {
    for (const Field& s : sites->Sequence()) r->reflector_sites.push_back(s.String());
    RequireDistinct(*sites, r->reflector_sites, {{r->flange_site, "flange_site"}});
  }
  if (auto v = f.Optional("link_bodies"))
    RequireDistinct(*v, r->link_bodies, {{r->base_body, "base_body"}});
  if (auto v = f.Optional("joints")) RequireDistinct(*v, r->joint_names);
  if (auto v = f.Optional("actuators")) RequireDistinct(*v, r->actuator_names);
  // What `testbed mjcf` needs beyond the names (models/description/mjcf_writer.h).
  if (auto positions = f.Optional("reflector_positions_m")) {
    if (from_urdf && r->reflector_sites.empty()) {
      for (size_t k = 0; k < positions->Sequence().size(); ++k) {
        r->reflector_sites.push_back(r->name + "_reflector" + std::to_string(k + 1));
      }
    }
    const int sites = static_cast<int>(r->reflector_sites.size());
    for (const Field& p : positions->Sequence(sites)) {
      r->reflector_positions_m.push_back(Position(p));
    }
  }
  if (auto radius = f.Optional("link_radius_m")) {
    r->link_radius_m = radius->Number();
    if (!(r->link_radius_m > 0.0 && r->link_radius_m < 1.0)) {
      radius->Fail("expected a radius in (0, 1) m");
    }
  }
  if (auto masses = f.Optional("link_masses_kg")) {
    r->link_masses_kg = masses->Vector(n);
    RequirePositive(*masses, r->link_masses_kg);
  }
  f.Finish();
}

}  // namespace

RobotDescription LoadRobotDescription(const std::string& path) {
  Fields top(LoadYaml(path));
  RobotDescription r;
  r.source_file = path;
  const Field name = top.Required("name");
  r.name = name.String();
  RequireElementName(name, r.name);
  // The chain from a joint table or from a URDF, one of the two.
  std::optional<UrdfChain> urdf;
  const std::optional<Field> kinematics = top.Optional("kinematics");
  if (const std::optional<Field> from = top.Optional("urdf")) {
    if (kinematics) kinematics->Fail("give either kinematics or urdf, not both");
    urdf = ReadUrdf(*from);
    r.chain = urdf->chain;
  } else if (kinematics) {
    r.chain = ReadKinematics(*kinematics);
  } else {
    top.self().Fail("missing required key kinematics (or urdf)");
  }
  const int n = r.num_joints();
  ReadLimits(top.Required("limits"), urdf ? &*urdf : nullptr, &r);

  std::string suffix;
  if (urdf && !top.Optional("home_deg") && !top.Optional("home_rad")) {
    // No home: the zero pose, each joint moved inside its range if need be.
    r.q_home_rad = Eigen::VectorXd::Zero(n).cwiseMax(r.q_min_rad).cwiseMin(r.q_max_rad);
  } else {
    const Field home = top.OneOf("home", "_deg", "_rad", &suffix);
    r.q_home_rad = home.Vector(n) * Scale(suffix);
    for (int i = 0; i < n; ++i) {
      if (r.q_home_rad[i] < r.q_min_rad[i] || r.q_home_rad[i] > r.q_max_rad[i]) {
        home.Fail("joint " + std::to_string(i + 1) + " is outside the limits");
      }
    }
  }

  ReadServo(top.Required("servo"), &r);
  if (urdf) UrdfMjcfDefaults(*urdf, &r);
  if (const std::optional<Field> mjcf = urdf ? top.Optional("mjcf") : top.Required("mjcf")) {
    ReadMjcfNames(*mjcf, urdf.has_value(), &r);
  }
  if (auto conventions = top.Optional("controller_angles")) {
    Fields named(*conventions);
    for (const std::string& key : conventions->Keys()) {
      r.controller_angles[key] = ReadControllerAngles(named.Required(key), n);
    }
    named.Finish();
  }
  top.Finish();
  return r;
}

}  // namespace testbed::models
