#pragma once
// Collision checking for joint-space planning with FCL: the robot's capsules
// (taken from the MJCF collision geometry and attached to the kinematic
// chain's link frames), static obstacles (the scenario's objects, the table),
// self-collision of non-adjacent links, and distance queries for clearance.
// Seed 001 plans a point around a sphere; here the whole arm is checked.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "models/kinematics/kinematic_chain.h"
#include "models/kinematics/robot_description.h"

namespace fcl {
template <typename S>
class CollisionObject;
}  // namespace fcl

namespace testbed::planning {

/// Primitive shapes, sized in MuJoCo's convention.
enum class ShapeType { kSphere, kCapsule, kCylinder, kBox };

/// One primitive in some frame F. `size_m`: sphere {r}, capsule / cylinder
/// {r, half length of the segment along z}, box {half x, half y, half z}
/// (unused entries 0), exactly as mjModel::geom_size.
struct Shape {
  ShapeType type = ShapeType::kSphere;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_FS = Eigen::Isometry3d::Identity();  ///< shape pose in F
};

/// A static obstacle in the world frame.
struct Obstacle {
  std::string name;
  Shape shape;  ///< X_FS is X_WS
};

/// The robot's collision geometry per link. Link 0 is the base (frame X_WB
/// of the chain); link i ≥ 1 is the body turned by joint i, whose frame is
/// L_i = X_WJ[i−1] · Rz(q_{i−1} + θ0), i.e. the chain's joint frame after
/// its rotation (see LinkFrames).
struct RobotCollisionModel {
  std::string robot;
  std::vector<std::string> link_bodies;         ///< MJCF body of each link
  std::vector<std::vector<Shape>> link_shapes;  ///< shapes in link frames
  /// Pose of each MJCF link body in its link frame (X_W_Body = X_WL · X_LBody).
  std::vector<Eigen::Isometry3d> X_LBody;
  /// Pose of the nominal MJCF's base body in its world (the chain base the
  /// nominal model places the robot at).
  Eigen::Isometry3d X_WB_nominal = Eigen::Isometry3d::Identity();

  int num_links() const { return static_cast<int>(link_shapes.size()); }
};

/// Reads the collision geoms (every geom with contype or conaffinity ≠ 0) of
/// `robot`'s base and link bodies from a compiled nominal model, and maps
/// them onto the link frames of the catalog's nominal chain. The mapping
/// X_L_Body is computed from MuJoCo's and the chain's kinematics at two
/// configurations; throws std::runtime_error if they disagree (the MJCF and
/// the chain describe different robots) or a geom type is unsupported.
RobotCollisionModel RobotCollisionModelFromMjcf(const mjModel* model,
                                                const models::RobotDescription& robot);

/// Link frames L_0 … L_n of `chain` at q (see RobotCollisionModel); `X_WL`
/// must have num_joints()+1 entries. Non-allocating given a sized `data`.
void LinkFrames(const models::KinematicChain& chain, const Eigen::VectorXd& q,
                models::ChainData* data, std::vector<Eigen::Isometry3d>* X_WL);

class CollisionWorld {
 public:
  struct Options {
    /// Check pairs of links i < j with j − i ≥ this (2: every non-adjacent
    /// pair, base included). 0 disables self-collision.
    int self_collision_min_separation = 2;
    /// Safety margin (m) added to every robot shape for IsCollisionFree
    /// against obstacles; self-collision and distance queries use the exact
    /// shapes.
    double padding_m = 0.0;
    /// Whether the base link (static) is tested against obstacles.
    bool base_vs_obstacles = false;
    /// If set, pairs whose shapes touch (closer than 1 mm) at this configuration are never
    /// checked: they overlap by construction (e.g. links 1 and 3 around the
    /// Panda's shoulder), the "default" rule of MoveIt's setup assistant.
    Eigen::VectorXd reference_q;

    bool IsValid(std::string* why) const;
  };

  /// `chain` places the links (nominal or calibrated model); its joint count
  /// must be model.num_links() − 1. Throws std::invalid_argument otherwise.
  CollisionWorld(RobotCollisionModel model, models::KinematicChain chain,
                 std::vector<Obstacle> obstacles, const Options& options);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const models::KinematicChain& chain() const { return chain_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  int num_links() const { return model_.num_links(); }
  /// Self-collision pairs checked (link indices).
  const std::vector<std::pair<int, int>>& self_pairs() const { return self_pairs_; }
  /// Non-adjacent pairs excluded because they touch at Options::reference_q.
  const std::vector<std::pair<int, int>>& disabled_pairs() const { return disabled_pairs_; }

  /// True if no padded robot shape touches an obstacle and no checked pair of
  /// links touches. Counts one check.
  bool IsCollisionFree(const Eigen::VectorXd& q);
  /// Smallest distance (m) between the exact shapes of moving links and any
  /// obstacle; ≤ 0 when touching (FCL's signed distance where available).
  double ObstacleDistance(const Eigen::VectorXd& q);
  /// Smallest distance (m) between checked pairs of links.
  double SelfDistance(const Eigen::VectorXd& q);

  /// As above, with the links placed directly (e.g. the simulated robot's
  /// true body poses when scoring): `X_WL` has num_links() entries.
  void SetLinkPoses(const std::vector<Eigen::Isometry3d>& X_WL);
  bool IsCollisionFreeAtCurrent();
  double ObstacleDistanceAtCurrent();
  double SelfDistanceAtCurrent();

  /// Number of IsCollisionFree calls so far.
  long num_checks() const { return num_checks_; }

 private:
  struct Part;  // one FCL object pair (padded, exact) on a link
  void PlaceAt(const Eigen::VectorXd& q);

  RobotCollisionModel model_;
  models::KinematicChain chain_;
  std::vector<Obstacle> obstacles_;
  Options options_;
  models::ChainData data_;
  std::vector<Eigen::Isometry3d> X_WL_;
  std::vector<std::vector<Part>> parts_;  // per link
  std::vector<std::shared_ptr<fcl::CollisionObject<double>>> obstacle_objects_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<std::pair<int, int>> disabled_pairs_;
  long num_checks_ = 0;
};

}  // namespace testbed::planning
