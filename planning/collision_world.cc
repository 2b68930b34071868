#include "planning/collision_world.h"
#include "mujoco_adapter/mujoco_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "models/kinematics/elementary_transforms.h"

namespace testbed::planning {
namespace {

using FclObject = fcl::CollisionObject<double>;
using sim::PoseFromPosQuat;

// Pairs closer than this at the reference configuration count as touching:
// shapes that meet tangentially by construction (the Panda's link 1 and 3
// capsules end 0.12 m apart around the shoulder, exactly r1 + r3) would
// otherwise flip between colliding and free on rounding.
constexpr double kTouchingTolerance_m = 1e-3;

// Radius of a sphere about the shape's origin that contains it: a cheap lower
// bound on distances that skips most narrow-phase calls.
double BoundingRadius(const Shape& s) {
  switch (s.type) {
    case ShapeType::kSphere:
      return s.size_m[0];
    case ShapeType::kCapsule:
      return s.size_m[0] + s.size_m[1];
    case ShapeType::kCylinder:
      return std::hypot(s.size_m[0], s.size_m[1]);
    case ShapeType::kBox:
      return s.size_m.norm();
  }
  return 0.0;
}

std::shared_ptr<fcl::CollisionGeometry<double>> MakeGeometry(const Shape& s, double pad) {
  switch (s.type) {
    case ShapeType::kSphere:
      return std::make_shared<fcl::Sphere<double>>(s.size_m[0] + pad);
    case ShapeType::kCapsule:
      return std::make_shared<fcl::Capsule<double>>(s.size_m[0] + pad, 2.0 * s.size_m[1]);
    case ShapeType::kCylinder:
      return std::make_shared<fcl::Cylinder<double>>(s.size_m[0] + pad, 2.0 * (s.size_m[1] + pad));
    case ShapeType::kBox:
      return std::make_shared<fcl::Box<double>>(
          2.0 * (s.size_m[0] + pad), 2.0 * (s.size_m[1] + pad), 2.0 * (s.size_m[2] + pad));
  }
  throw std::invalid_argument("unknown shape type");
}

void CheckShape(const Shape& s, const std::string& what) {
  const int n = s.type == ShapeType::kSphere ? 1 : s.type == ShapeType::kBox ? 3 : 2;
  for (int i = 0; i < n; ++i) {
    if (!(s.size_m[i] > 0.0) || !std::isfinite(s.size_m[i])) {
      throw std::invalid_argument(what + ": size entry " + std::to_string(i) + " = " +
                                  std::to_string(s.size_m[i]) + " must be positive");
    }
  }
}

bool Collide(const FclObject& a, const FclObject& b) {
  fcl::CollisionRequest<double> request;
  fcl::CollisionResult<double> result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

// Signed distance: the gap when apart, minus the penetration depth when the
// shapes overlap. FCL 0.7's own signed-distance query runs libccd's GJK/EPA
// for every pair, which throws ("The origin is outside of the polytope") on
// shapes that overlap by a fraction of a millimetre, as an arm sagging onto
// an obstacle does. The unsigned query uses FCL's closed forms (sphere,
// capsule pairs) or plain GJK, and the depth comes from the contact query.
double Distance(const FclObject& a, const FclObject& b) {
  fcl::DistanceRequest<double> request;
  fcl::DistanceResult<double> result;
  const double gap = fcl::distance(&a, &b, request, result);
  if (gap > 0.0) return gap;
  fcl::CollisionRequest<double> contact_request;
  contact_request.enable_contact = true;
  fcl::CollisionResult<double> contacts;
  fcl::collide(&a, &b, contact_request, contacts);
  double depth = 0.0;  // touching without overlap
  for (size_t i = 0; i < contacts.numContacts(); ++i) {
    depth = std::max(depth, contacts.getContact(i).penetration_depth);
  }
  return -depth;
}

}  // namespace

struct CollisionWorld::Part {
  Eigen::Isometry3d X_LS;
  double bound_radius = 0.0;  // exact shape
  std::shared_ptr<FclObject> padded;
  std::shared_ptr<FclObject> exact;
};

void LinkFrames(const models::KinematicChain& chain, const Eigen::VectorXd& q,
                models::ChainData* data, std::vector<Eigen::Isometry3d>* X_WL) {
  chain.ForwardKinematics(q, data);
  (*X_WL)[0] = chain.X_WB();
  for (int i = 0; i < chain.num_joints(); ++i) {
    (*X_WL)[i + 1] = data->X_WJ[i] * models::RotZ(q[i] + chain.theta_offset(i));
  }
}

RobotCollisionModel RobotCollisionModelFromMjcf(const mjModel* model,
                                                const models::RobotDescription& robot) {
  if (model == nullptr) throw std::invalid_argument("RobotCollisionModelFromMjcf: null model");
  const int n = robot.num_joints();
  RobotCollisionModel out;
  out.robot = robot.name;
  std::vector<int> bodies(n + 1, -1);
  bodies[0] = mj_name2id(model, mjOBJ_BODY, robot.base_body.c_str());
  if (bodies[0] < 0) throw std::runtime_error("MJCF has no body '" + robot.base_body + "'");
  std::vector<int> qpos(n);
  for (int i = 0; i < n; ++i) {
    const int j = mj_name2id(model, mjOBJ_JOINT, robot.joint_names[i].c_str());
    if (j < 0) throw std::runtime_error("MJCF has no joint '" + robot.joint_names[i] + "'");
    bodies[i + 1] = model->jnt_bodyid[j];
    qpos[i] = model->jnt_qposadr[j];
  }
  for (int b : bodies) out.link_bodies.push_back(mj_id2name(model, mjOBJ_BODY, b));

  // Link-frame offsets X_L_Body from the kinematics of both descriptions at
  // two configurations; they must agree (a constant offset).
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(model), mj_deleteData);
  models::KinematicChain chain = robot.chain;
  models::ChainData chain_data = chain.MakeData();
  std::vector<Eigen::Isometry3d> X_WL(n + 1);
  std::vector<Eigen::Isometry3d> X_LB[2];
  for (int trial = 0; trial < 2; ++trial) {
    Eigen::VectorXd q = robot.q_home_rad;
    if (trial == 1) {
      for (int i = 0; i < n; ++i) q[i] = 0.3 * robot.q_min_rad[i] + 0.7 * robot.q_max_rad[i];
    }
    mj_resetData(model, data.get());
    for (int i = 0; i < n; ++i) data->qpos[qpos[i]] = q[i];
    mj_kinematics(model, data.get());
    const Eigen::Isometry3d X_WBase =
        PoseFromPosQuat(data->xpos + 3 * bodies[0], data->xquat + 4 * bodies[0]);
    chain.set_base(X_WBase);
    out.X_WB_nominal = X_WBase;
    LinkFrames(chain, q, &chain_data, &X_WL);
    for (int l = 0; l <= n; ++l) {
      const int b = bodies[l];
      X_LB[trial].push_back(X_WL[l].inverse() *
                            PoseFromPosQuat(data->xpos + 3 * b, data->xquat + 4 * b));
    }
  }
  for (int l = 0; l <= n; ++l) {
    const double diff = (X_LB[0][l].matrix() - X_LB[1][l].matrix()).cwiseAbs().maxCoeff();
    if (diff > 1e-7) {
      throw std::runtime_error("MJCF body '" + out.link_bodies[l] +
                               "' does not move rigidly with link " + std::to_string(l) +
                               " of the " + robot.name + "'s chain (offset changes by " +
                               std::to_string(diff) + "): the MJCF and the description " +
                               robot.source_file + " describe different arms");
    }
  }

  out.X_LBody = X_LB[0];
  out.link_shapes.assign(n + 1, {});
  for (int g = 0; g < model->ngeom; ++g) {
    const auto it = std::find(bodies.begin(), bodies.end(), model->geom_bodyid[g]);
    if (it == bodies.end()) continue;
    if (model->geom_contype[g] == 0 && model->geom_conaffinity[g] == 0) continue;  // visual only
    const int l = static_cast<int>(it - bodies.begin());
    Shape s;
    switch (model->geom_type[g]) {
      case mjGEOM_SPHERE:
        s.type = ShapeType::kSphere;
        break;
      case mjGEOM_CAPSULE:
        s.type = ShapeType::kCapsule;
        break;
      case mjGEOM_CYLINDER:
        s.type = ShapeType::kCylinder;
        break;
      case mjGEOM_BOX:
        s.type = ShapeType::kBox;
        break;
      default:
        throw std::runtime_error("geom " + std::to_string(g) + " of body '" + out.link_bodies[l] +
                                 "' has a type the collision world does not support (" +
                                 std::to_string(model->geom_type[g]) + ")");
    }
    s.size_m = Eigen::Vector3d(model->geom_size[3 * g], model->geom_size[3 * g + 1],
                               model->geom_size[3 * g + 2]);
    s.X_FS = X_LB[0][l] * PoseFromPosQuat(model->geom_pos + 3 * g, model->geom_quat + 4 * g);
    out.link_shapes[l].push_back(s);
  }
  return out;
}

bool CollisionWorld::Options::IsValid(std::string* why) const {
  if (self_collision_min_separation < 0) {
    *why = "self_collision_min_separation must be ≥ 0";
    return false;
  }
  if (!(padding_m >= 0.0) || !std::isfinite(padding_m)) {
    *why = "padding_m must be ≥ 0, got " + std::to_string(padding_m);
    return false;
  }
  return true;
}

CollisionWorld::CollisionWorld(RobotCollisionModel model, models::KinematicChain chain,
                               std::vector<Obstacle> obstacles, const Options& options)
    : model_(std::move(model)),
      chain_(std::move(chain)),
      obstacles_(std::move(obstacles)),
      options_(options),
      data_(chain_.MakeData()) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("CollisionWorld: " + why);
  if (chain_.num_joints() + 1 != model_.num_links()) {
    throw std::invalid_argument("CollisionWorld: chain has " + std::to_string(chain_.num_joints()) +
                                " joints but the collision model has " +
                                std::to_string(model_.num_links()) + " links");
  }
  X_WL_.assign(model_.num_links(), Eigen::Isometry3d::Identity());
  parts_.resize(model_.num_links());
  for (int l = 0; l < model_.num_links(); ++l) {
    for (const Shape& s : model_.link_shapes[l]) {
      CheckShape(s, "link " + std::to_string(l) + " shape");
      Part p;
      p.X_LS = s.X_FS;
      p.bound_radius = BoundingRadius(s);
      p.padded = std::make_shared<FclObject>(MakeGeometry(s, options_.padding_m));
      p.exact = std::make_shared<FclObject>(MakeGeometry(s, 0.0));
      parts_[l].push_back(std::move(p));
    }
  }
  for (const Obstacle& o : obstacles_) {
    CheckShape(o.shape, "obstacle '" + o.name + "'");
    auto object = std::make_shared<FclObject>(MakeGeometry(o.shape, 0.0), o.shape.X_FS);
    obstacle_objects_.push_back(std::move(object));
  }
  if (options_.self_collision_min_separation > 0) {
    for (int i = 0; i < model_.num_links(); ++i) {
      for (int j = i + options_.self_collision_min_separation; j < model_.num_links(); ++j) {
        if (!parts_[i].empty() && !parts_[j].empty()) self_pairs_.emplace_back(i, j);
      }
    }
  }
  if (options_.reference_q.size() > 0) {
    PlaceAt(options_.reference_q);
    std::vector<std::pair<int, int>> kept;
    for (const auto& [i, j] : self_pairs_) {
      bool touching = false;
      for (const Part& a : parts_[i]) {
        for (const Part& b : parts_[j])
          touching = touching || Distance(*a.exact, *b.exact) < kTouchingTolerance_m;
      }
      (touching ? disabled_pairs_ : kept).emplace_back(i, j);
    }
    self_pairs_ = std::move(kept);
  }
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::PlaceAt(const Eigen::VectorXd& q) {
  LinkFrames(chain_, q, &data_, &X_WL_);
  SetLinkPoses(X_WL_);
}

void CollisionWorld::SetLinkPoses(const std::vector<Eigen::Isometry3d>& X_WL) {
  if (static_cast<int>(X_WL.size()) != model_.num_links()) {
    throw std::invalid_argument("SetLinkPoses: expected " + std::to_string(model_.num_links()) +
                                " link poses, got " + std::to_string(X_WL.size()));
  }
  for (int l = 0; l < model_.num_links(); ++l) {
    if (&X_WL != &X_WL_) X_WL_[l] = X_WL[l];
    for (Part& p : parts_[l]) {
      const Eigen::Isometry3d X_WS = X_WL[l] * p.X_LS;
      p.padded->setTransform(X_WS);
      p.exact->setTransform(X_WS);
    }
  }
}

bool CollisionWorld::IsCollisionFree(const Eigen::VectorXd& q) {
  PlaceAt(q);
  return IsCollisionFreeAtCurrent();
}

double CollisionWorld::ObstacleDistance(const Eigen::VectorXd& q) {
  PlaceAt(q);
  return ObstacleDistanceAtCurrent();
}

double CollisionWorld::SelfDistance(const Eigen::VectorXd& q) {
  PlaceAt(q);
  return SelfDistanceAtCurrent();
}

bool CollisionWorld::IsCollisionFreeAtCurrent() {
  ++num_checks_;
  const double pad = options_.padding_m;
  const int first = options_.base_vs_obstacles ? 0 : 1;
  for (size_t o = 0; o < obstacles_.size(); ++o) {
    const FclObject& obstacle = *obstacle_objects_[o];
    const double r_o = BoundingRadius(obstacles_[o].shape);
    for (int l = first; l < model_.num_links(); ++l) {
      for (const Part& p : parts_[l]) {
        const double gap = (p.padded->getTranslation() - obstacle.getTranslation()).norm() -
                           p.bound_radius - pad - r_o;
        if (gap > 0.0) continue;
        if (Collide(*p.padded, obstacle)) return false;
      }
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    for (const Part& a : parts_[i]) {
      for (const Part& b : parts_[j]) {
        const double gap = (a.exact->getTranslation() - b.exact->getTranslation()).norm() -
                           a.bound_radius - b.bound_radius;
        if (gap > 0.0) continue;
        if (Collide(*a.exact, *b.exact)) return false;
      }
    }
  }
  return true;
}

double CollisionWorld::ObstacleDistanceAtCurrent() {
  double best = std::numeric_limits<double>::infinity();
  const int first = options_.base_vs_obstacles ? 0 : 1;
  for (size_t o = 0; o < obstacles_.size(); ++o) {
    const FclObject& obstacle = *obstacle_objects_[o];
    const double r_o = BoundingRadius(obstacles_[o].shape);
    for (int l = first; l < model_.num_links(); ++l) {
      for (const Part& p : parts_[l]) {
        const double lower =
            (p.exact->getTranslation() - obstacle.getTranslation()).norm() - p.bound_radius - r_o;
        if (lower >= best) continue;
        best = std::min(best, Distance(*p.exact, obstacle));
      }
    }
  }
  return best;
}

double CollisionWorld::SelfDistanceAtCurrent() {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [i, j] : self_pairs_) {
    for (const Part& a : parts_[i]) {
      for (const Part& b : parts_[j]) {
        const double lower = (a.exact->getTranslation() - b.exact->getTranslation()).norm() -
                             a.bound_radius - b.bound_radius;
        if (lower >= best) continue;
        best = std::min(best, Distance(*a.exact, *b.exact));
      }
    }
  }
  return best;
}

}  // namespace testbed::planning
