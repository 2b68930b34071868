#include "calib/geometric_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::calib {
namespace {

using Group = ModelParameter::Group;

constexpr double kAlignedTol = 1e-9;

const char* MotionSuffix(Motion m) {
  switch (m) {
    case Motion::kTx:
      return "tx";
    case Motion::kTy:
      return "ty";
    case Motion::kTz:
      return "tz";
    case Motion::kRx:
      return "rx";
    case Motion::kRy:
      return "ry";
    case Motion::kRz:
      return "rz";
  }
  return "?";
}

Eigen::Vector3d MotionAxis(Motion m) {
  switch (m) {
    case Motion::kTx:
    case Motion::kRx:
      return Eigen::Vector3d::UnitX();
    case Motion::kTy:
    case Motion::kRy:
      return Eigen::Vector3d::UnitY();
    case Motion::kTz:
    case Motion::kRz:
      return Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::Zero();
}

Motion Translation(int axis) {
  return axis == 0 ? Motion::kTx : axis == 1 ? Motion::kTy : Motion::kTz;
}
Motion Rotation(int axis) {
  return axis == 0 ? Motion::kRx : axis == 1 ? Motion::kRy : Motion::kRz;
}

// C_{j+1} = after_j · before_{j+1}: the constant transform from the frame
// right after joint j's rotation to joint j+1's axis frame.
Eigen::Isometry3d Between(const models::KinematicChain& chain, int j) {
  return chain.after_joint(j) * chain.before_joint(j + 1);
}

// Index (0, 1, 2) of the axis of the link frame aligned with direction d.
int AlignedAxis(const Eigen::Vector3d& d, const std::string& what) {
  for (int a = 0; a < 3; ++a) {
    if (std::abs(std::abs(d[a]) - 1.0) < kAlignedTol) return a;
  }
  throw std::invalid_argument(what +
                              " is not aligned with an axis of the link frame; the "
                              "elimination rules need axis-aligned nominal geometry");
}

// Link j's rotations in model order: the one about the next joint axis last,
// so that eliminating it is exact (it sits next to C_{j+1}).
std::vector<Motion> LinkMotions(const models::KinematicChain& chain, int j) {
  std::vector<Motion> motions = {Motion::kRz, Motion::kTz, Motion::kTx, Motion::kTy};
  int next = 0;  // rotation about x first unless y is the next axis
  if (j + 1 < chain.num_joints()) {
    const Eigen::Vector3d e_next = Between(chain, j).linear().col(2);
    const int a = AlignedAxis(e_next, "joint " + std::to_string(j + 2) + "'s axis");
    if (a < 2) next = a;
  }
  motions.push_back(Rotation(1 - next));
  motions.push_back(Rotation(next));
  return motions;
}

std::string LinkName(int j, Motion m) {
  return "link" + std::to_string(j + 1) + "_" + MotionSuffix(m);
}

}  // namespace

Eigen::Isometry3d ElementaryTransform(Motion motion, double v) {
  switch (motion) {
    case Motion::kTx:
      return models::TransX(v);
    case Motion::kTy:
      return models::TransY(v);
    case Motion::kTz:
      return models::TransZ(v);
    case Motion::kRx:
      return models::RotX(v);
    case Motion::kRy:
      return models::RotY(v);
    case Motion::kRz:
      return models::RotZ(v);
  }
  return Eigen::Isometry3d::Identity();
}

std::vector<ModelParameter> CompleteParameters(const models::KinematicChain& nominal,
                                               int num_reflectors) {
  std::vector<ModelParameter> params;
  for (Motion m : {Motion::kTx, Motion::kTy, Motion::kTz, Motion::kRx, Motion::kRy, Motion::kRz}) {
    params.push_back({std::string("base_") + MotionSuffix(m), Group::kBase, -1, m});
  }
  for (int j = 0; j < nominal.num_joints(); ++j) {
    params.push_back({"dq" + std::to_string(j + 1), Group::kJointOffset, j, Motion::kRz});
    for (Motion m : LinkMotions(nominal, j)) params.push_back({LinkName(j, m), Group::kLink, j, m});
  }
  for (int k = 0; k < num_reflectors; ++k) {
    for (Motion m : {Motion::kTx, Motion::kTy, Motion::kTz}) {
      params.push_back(
          {"reflector" + std::to_string(k + 1) + "_" + MotionSuffix(m), Group::kReflector, k, m});
    }
  }
  return params;
}

std::vector<ModelParameter> IrreducibleParameters(const models::KinematicChain& nominal,
                                                  int num_reflectors,
                                                  std::vector<Elimination>* eliminated) {
  if (num_reflectors < 1) throw std::invalid_argument("at least one reflector is needed");
  const int n = nominal.num_joints();
  std::map<std::string, std::string> why;
  auto drop = [&](const std::string& name, const std::string& reason) {
    why.emplace(name, reason);  // the first rule that applies names the reason
  };
  drop("dq1",
       "joint 1's offset is a rotation of everything about axis 1 at the base: absorbed by B");
  for (int j = 0; j < n; ++j) {
    const std::string joint = std::to_string(j + 1);
    drop(LinkName(j, Motion::kRz),
         "rotation about joint " + joint + "'s own axis right after it: merges with dq" + joint);
    drop(LinkName(j, Motion::kTz), "translation along joint " + joint +
                                       "'s own axis commutes with its rotation: merges with " +
                                       (j == 0 ? std::string("B") : "link" + std::to_string(j)));
    if (j + 1 >= n) continue;
    const Eigen::Isometry3d C = Between(nominal, j);
    const Eigen::Vector3d e_next = C.linear().col(2);
    const int a = AlignedAxis(e_next, "joint " + std::to_string(j + 2) + "'s axis");
    const std::string next = std::to_string(j + 2);
    if (a < 2) {  // e_{j+1} ⊥ e_j
      drop(LinkName(j, Rotation(a)), "rotation about joint " + next + "'s axis (⊥ joint " + joint +
                                         "'s): merges with dq" + next);
    } else {  // e_{j+1} ∥ e_j: the next axis may slide round this one
      const Eigen::Vector3d link = C.translation();
      const int along = std::abs(link.x()) >= std::abs(link.y()) ? 0 : 1;
      drop(LinkName(j, Translation(1 - along)),
           "joints " + joint + " and " + next +
               " are parallel: the translation orthogonal to both "
               "axes and to the link merges with dq" +
               joint);
    }
  }
  // The reflector positions are free: they absorb the last link, the last
  // offset and the previous link's translation along the last axis.
  const std::string last = std::to_string(n);
  for (Motion m : LinkMotions(nominal, n - 1)) {
    drop(LinkName(n - 1, m), "the last link is absorbed by the free reflector positions");
  }
  drop("dq" + last,
       "a rotation of the reflectors about the last axis is absorbed by their positions");
  if (n >= 2) {
    const int a = AlignedAxis(Between(nominal, n - 2).linear().col(2), "the last joint's axis");
    drop(LinkName(n - 2, Translation(a)),
         "translation along the last joint's axis commutes with "
         "it: absorbed by the reflector positions");
  }

  std::vector<ModelParameter> kept;
  for (const ModelParameter& p : CompleteParameters(nominal, num_reflectors)) {
    const auto it = why.find(p.name);
    if (it == why.end()) {
      kept.push_back(p);
    } else if (eliminated != nullptr) {
      eliminated->push_back({p.name, it->second});
    }
  }
  return kept;
}

GeometricModel::GeometricModel(const models::KinematicChain& nominal,
                               std::vector<Eigen::Vector3d> nominal_reflectors_F,
                               const std::vector<std::string>& free, const Eigen::Isometry3d& X_TB0,
                               bool allow_eliminated)
    : chain_(nominal), reflectors_(std::move(nominal_reflectors_F)), X_TB0_(X_TB0) {
  std::vector<Elimination> eliminated;
  const std::vector<ModelParameter> irreducible =
      allow_eliminated ? CompleteParameters(nominal, num_reflectors())
                       : IrreducibleParameters(nominal, num_reflectors(), &eliminated);
  std::map<std::string, int> position;  // name → index in free_
  std::vector<ModelParameter> compliances;
  for (const std::string& name : free) {
    if (name.size() > 1 && name[0] == 'c' &&
        name.find_first_not_of("0123456789", 1) == std::string::npos) {
      const int j = std::stoi(name.substr(1)) - 1;
      if (j < 0 || j >= nominal.num_joints()) {
        throw std::invalid_argument("compliance '" + name + "' of a joint the chain lacks (1.." +
                                    std::to_string(nominal.num_joints()) + ")");
      }
      if (std::any_of(compliances.begin(), compliances.end(),
                      [&](const ModelParameter& c) { return c.name == name; })) {
        throw std::invalid_argument("parameter '" + name + "' listed twice");
      }
      compliances.push_back({name, Group::kCompliance, j, Motion::kRz});
      continue;
    }
    const auto p = std::find_if(irreducible.begin(), irreducible.end(),
                                [&](const ModelParameter& x) { return x.name == name; });
    if (p == irreducible.end()) {
      for (const Elimination& e : eliminated) {
        if (e.parameter == name) {
          throw std::invalid_argument("parameter '" + name + "' is not identifiable: " + e.reason);
        }
      }
      std::string known;
      for (const ModelParameter& x : irreducible) known += (known.empty() ? "" : ", ") + x.name;
      throw std::invalid_argument("unknown parameter '" + name + "' (identifiable: " + known + ")");
    }
    if (position.count(name)) throw std::invalid_argument("parameter '" + name + "' listed twice");
    position[name] = 0;
  }
  // Keep model order, whatever order the caller listed them in.
  for (const ModelParameter& p : irreducible) {
    if (position.count(p.name)) {
      position[p.name] = static_cast<int>(free_.size());
      free_.push_back(p);
    }
  }
  std::sort(compliances.begin(), compliances.end(),
            [](const ModelParameter& a, const ModelParameter& b) { return a.index < b.index; });
  std::vector<int> compliance_of(static_cast<size_t>(nominal.num_joints()), -1);
  for (const ModelParameter& c : compliances) {
    compliance_of[static_cast<size_t>(c.index)] = static_cast<int>(free_.size());
    free_.push_back(c);
  }
  // Which free parameter, if any, moves reflector k along axis a.
  reflector_param_.assign(static_cast<size_t>(3 * num_reflectors()), -1);
  for (size_t i = 0; i < free_.size(); ++i) {
    if (free_[i].group == ModelParameter::Group::kReflector) {
      reflector_param_[static_cast<size_t>(
          3 * free_[i].index + static_cast<int>(free_[i].motion))] = static_cast<int>(i);
    }
  }
  auto param_index = [&](const std::string& name) {
    const auto it = position.find(name);
    return it == position.end() ? -1 : it->second;
  };
  auto add_params = [&](const std::vector<ModelParameter>& group) {
    for (const ModelParameter& p : group) {
      const int i = param_index(p.name);
      if (i >= 0) elements_.push_back({Element::Kind::kParameter, {}, -1, -1, -1, i, -1});
    }
  };

  const std::vector<ModelParameter> complete = CompleteParameters(nominal, num_reflectors());
  std::vector<ModelParameter> base(complete.begin(), complete.begin() + 6);
  add_params(base);
  elements_.push_back({Element::Kind::kConstant, X_TB0_, -1, -1, -1, -1, -1});  // replaced per call
  const int n = chain_.num_joints();
  for (int j = 0; j < n; ++j) {
    elements_.push_back({Element::Kind::kConstant,
                         j == 0 ? chain_.before_joint(0) : Between(chain_, j - 1), -1, -1, -1, -1,
                         -1});
    elements_.push_back({Element::Kind::kJoint,
                         {},
                         j,
                         param_index("dq" + std::to_string(j + 1)),
                         compliance_of[static_cast<size_t>(j)],
                         -1,
                         -1});
    std::vector<ModelParameter> link;
    for (Motion m : LinkMotions(chain_, j)) link.push_back({LinkName(j, m), Group::kLink, j, m});
    add_params(link);
  }
  elements_.push_back(
      {Element::Kind::kConstant, chain_.after_joint(n - 1) * chain_.X_NT(), -1, -1, -1, -1, -1});
  for (int k = 0; k < num_reflectors(); ++k) {
    elements_.push_back({Element::Kind::kReflector, {}, -1, -1, -1, -1, k});
  }
}

void GeometricModel::Points(const Eigen::VectorXd& q, const Eigen::VectorXd& pi, Eigen::VectorXd* p,
                            const Eigen::VectorXd* tau) const {
  Evaluate(q, pi, p, nullptr, tau);
}

void GeometricModel::PointsAndJacobian(const Eigen::VectorXd& q, const Eigen::VectorXd& pi,
                                       Eigen::VectorXd* p, Eigen::MatrixXd* J,
                                       const Eigen::VectorXd* tau) const {
  Evaluate(q, pi, p, J, tau);
}

Eigen::VectorXd GeometricModel::Deflections(const Eigen::VectorXd& pi,
                                            const Eigen::VectorXd* tau) const {
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(num_joints());
  if (tau == nullptr || tau->size() == 0) return delta;
  for (int i = 0; i < num_parameters(); ++i) {
    const ModelParameter& param = free_[static_cast<size_t>(i)];
    if (param.group == Group::kCompliance) delta[param.index] = pi[i] * (*tau)[param.index];
  }
  return delta;
}

void GeometricModel::Evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& pi,
                              Eigen::VectorXd* p, Eigen::MatrixXd* J,
                              const Eigen::VectorXd* tau) const {
  if (tau != nullptr && tau->size() == 0) tau = nullptr;
  if (tau != nullptr && tau->size() != num_joints()) {
    throw std::invalid_argument("GeometricModel: tau has " + std::to_string(tau->size()) +
                                " entries (expected " + std::to_string(num_joints()) + ")");
  }
  const int K = num_reflectors();
  const int P = num_parameters();
  if (q.size() != num_joints() || pi.size() != P) {
    throw std::invalid_argument("GeometricModel: q has " + std::to_string(q.size()) +
                                " entries (expected " + std::to_string(num_joints()) +
                                "), pi has " + std::to_string(pi.size()) + " (expected " +
                                std::to_string(P) + ")");
  }
  p->resize(3 * K);
  // Frames in front of each parameter's elementary transform (R1·a and o1).
  struct Front {
    Eigen::Vector3d axis_T;
    Eigen::Vector3d origin_T;
  };
  std::vector<Front> fronts(static_cast<size_t>(P));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_flange = Eigen::Isometry3d::Identity();
  bool seen_base_constant = false;
  for (const Element& e : elements_) {
    switch (e.kind) {
      case Element::Kind::kConstant:
        if (!seen_base_constant) {
          X = X * X_TB0_;
          seen_base_constant = true;
        } else {
          X = X * e.constant;
        }
        break;
      case Element::Kind::kJoint: {
        const double dq = e.offset_param >= 0 ? pi[e.offset_param] : 0.0;
        const double deflection = e.compliance_param >= 0 && tau != nullptr
                                      ? pi[e.compliance_param] * (*tau)[e.joint]
                                      : 0.0;
        X = X * models::RotZ(q[e.joint] + chain_.theta_offset(e.joint) + dq + deflection);
        if (e.offset_param >= 0)
          fronts[static_cast<size_t>(e.offset_param)] = {X.linear().col(2), X.translation()};
        if (e.compliance_param >= 0)
          fronts[static_cast<size_t>(e.compliance_param)] = {X.linear().col(2), X.translation()};
        break;
      }
      case Element::Kind::kParameter: {
        const ModelParameter& param = free_[static_cast<size_t>(e.param)];
        fronts[static_cast<size_t>(e.param)] = {X.linear() * MotionAxis(param.motion),
                                                X.translation()};
        X = X * ElementaryTransform(param.motion, pi[e.param]);
        break;
      }
      case Element::Kind::kReflector:
        X_flange = X;
        break;
    }
  }
  // Reflector translations are the last factors; each acts on its own point.
  if (J != nullptr) J->setZero(3 * K, P);
  for (int k = 0; k < K; ++k) {
    Eigen::Vector3d t = reflectors_[static_cast<size_t>(k)];
    for (int a = 0; a < 3; ++a) {
      const int i = reflector_param_[static_cast<size_t>(3 * k + a)];
      if (i >= 0) t[a] += pi[i];
    }
    const Eigen::Vector3d p_k = X_flange * t;
    p->segment<3>(3 * k) = p_k;
    if (J == nullptr) continue;
    for (int i = 0; i < P; ++i) {
      const ModelParameter& param = free_[static_cast<size_t>(i)];
      if (param.group == Group::kReflector) {
        if (param.index == k)
          J->block<3, 1>(3 * k, i) = X_flange.linear().col(static_cast<int>(param.motion));
        continue;
      }
      const Front& f = fronts[static_cast<size_t>(i)];
      J->block<3, 1>(3 * k, i) =
          param.is_rotation() ? Eigen::Vector3d(f.axis_T.cross(p_k - f.origin_T)) : f.axis_T;
      // ∂(c_j·τ_j)/∂c_j = τ_j: the joint's rotation column, scaled.
      if (param.group == Group::kCompliance) {
        J->block<3, 1>(3 * k, i) *= tau != nullptr ? (*tau)[param.index] : 0.0;
      }
    }
  }
}

models::KinematicChain GeometricModel::ToChain(const Eigen::VectorXd& pi) const {
  const int n = num_joints();
  std::vector<Eigen::Isometry3d> before(static_cast<size_t>(n), Eigen::Isometry3d::Identity());
  std::vector<Eigen::Isometry3d> after(static_cast<size_t>(n), Eigen::Isometry3d::Identity());
  std::vector<double> offsets(static_cast<size_t>(n), 0.0);
  Eigen::Isometry3d X_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  // Walk the elements, accumulating constants and parameters into the
  // chain's slots: everything before joint 0 → base·before[0]; between
  // joints j and j+1 → after[j]; after the last joint → after[n-1] and tool.
  int current = -1;  // last joint seen
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  bool seen_base_constant = false;
  for (const Element& e : elements_) {
    switch (e.kind) {
      case Element::Kind::kConstant:
        pending = pending * (seen_base_constant ? e.constant : X_TB0_);
        seen_base_constant = true;
        break;
      case Element::Kind::kParameter:
        pending =
            pending * ElementaryTransform(free_[static_cast<size_t>(e.param)].motion, pi[e.param]);
        break;
      case Element::Kind::kJoint:
        if (current < 0) {
          X_base = pending;
        } else {
          after[static_cast<size_t>(current)] = pending;
        }
        pending = Eigen::Isometry3d::Identity();
        current = e.joint;
        offsets[static_cast<size_t>(e.joint)] =
            chain_.theta_offset(e.joint) + (e.offset_param >= 0 ? pi[e.offset_param] : 0.0);
        break;
      case Element::Kind::kReflector:
        break;
    }
  }
  // The flange constant was folded into `pending`: split it so the tool keeps
  // the nominal flange offset after the identified last link.
  tool = chain_.after_joint(n - 1) * chain_.X_NT();
  after[static_cast<size_t>(current)] = pending * tool.inverse();
  return models::KinematicChain::FromTransforms(before, after, offsets, X_base, tool);
}

std::vector<Eigen::Vector3d> GeometricModel::Reflectors(const Eigen::VectorXd& pi) const {
  std::vector<Eigen::Vector3d> out = reflectors_;
  for (int i = 0; i < num_parameters(); ++i) {
    const ModelParameter& param = free_[static_cast<size_t>(i)];
    if (param.group == Group::kReflector) {
      out[static_cast<size_t>(param.index)][static_cast<int>(param.motion)] += pi[i];
    }
  }
  return out;
}

}  // namespace testbed::calib
