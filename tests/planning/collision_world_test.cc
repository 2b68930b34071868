// The FCL collision world: distances against closed-form geometry, the MJCF
// capsules riding on the chain's link frames exactly where MuJoCo puts them,
// and self-collision that actually fires.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "planning/collision_world.h"
#include "planning/seed_task.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::planning {
namespace {

// FCL's primitive distances (sphere–capsule, sphere–box, capsule–capsule via
// its closed forms or GJK with 1e-6 tolerance). FCL is templates compiled
// into our code: under GCC the errors stay below 1e-5 m, under Clang (the
// sanitizer build) sphere–capsule reached 1.7e-5 m. 0.1 mm still catches any
// wrong frame, size or padding, which are off by millimetres or more.
constexpr double kDistanceTol = 1e-4;

double SegmentPointDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// A one-joint "robot": link 1 carries a capsule of radius 0.05 along x from
// 0.1 to 0.5 m; the joint turns it about the world z axis.
struct OneLink {
  RobotCollisionModel model;
  models::KinematicChain chain{{models::JointGeometry{}}};
  OneLink() {
    model.robot = "one_link";
    model.link_bodies = {"base", "link1"};
    model.X_LBody = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
    Shape capsule{ShapeType::kCapsule, Eigen::Vector3d(0.05, 0.2, 0),
                  Eigen::Isometry3d::Identity()};
    capsule.X_FS.translation() = Eigen::Vector3d(0.3, 0, 0);
    capsule.X_FS.linear() = models::RotY(M_PI / 2).linear();  // capsule z along link x
    model.link_shapes = {{}, {capsule}};
  }
};

// Fails the test on any MuJoCo warning.
class CollisionWorldTest : public testbed::testing::MujocoTest {};

TEST_F(CollisionWorldTest, SphereCapsuleDistanceMatchesClosedForm) {
  OneLink robot;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    Obstacle ball{"ball",
                  {ShapeType::kSphere, Eigen::Vector3d(0.04, 0, 0), Eigen::Isometry3d::Identity()}};
    ball.shape.X_FS.translation() = c;
    CollisionWorld world(robot.model, robot.chain, {ball}, {});
    const double q = u(rng) * 3.0;
    Eigen::VectorXd qv(1);
    qv << q;
    const Eigen::Vector3d dir(std::cos(q), std::sin(q), 0);
    const double expected = SegmentPointDistance(0.1 * dir, 0.5 * dir, c) - 0.05 - 0.04;
    if (expected <= 1e-3) {
      EXPECT_FALSE(world.IsCollisionFree(qv)) << "expected " << expected;
      // Overlapping shapes: minus the penetration depth.
      if (expected < 0.0) {
        EXPECT_NEAR(world.ObstacleDistance(qv), expected, kDistanceTol);
      }
      continue;
    }
    EXPECT_TRUE(world.IsCollisionFree(qv));
    EXPECT_NEAR(world.ObstacleDistance(qv), expected, kDistanceTol);
  }
}

// A Panda link capsule overlapping the ball by 0.4 mm, where a Monte Carlo
// trial of panda_dynamics_errors left it: FCL's signed-distance query threw
// here ("The origin is outside of the polytope"); the distance must be the
// closed form's minus the depth.
TEST_F(CollisionWorldTest, ShallowOverlapGivesPenetrationDepthWithoutThrowing) {
  RobotCollisionModel model;
  model.robot = "one_link";
  model.link_bodies = {"base", "link1"};
  model.X_LBody = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  Shape capsule{ShapeType::kCapsule, Eigen::Vector3d(0.04, 0.04, 0), Eigen::Isometry3d::Identity()};
  Eigen::Matrix3d R;
  R << 0.62900959352593988072, 0.77391248442384341644, 0.07352821026821115824,
      -0.77641812690944100872, 0.63014709085102338371, 0.009462351633047772978,
      -0.039010555735171592584, -0.063040545245950943554, 0.99724824702594827563;
  capsule.X_FS.linear() = R;
  capsule.X_FS.translation() =
      Eigen::Vector3d(0.53524294925987170313, 0.056662368549002438411, 0.60218700485358833685);
  model.link_shapes = {{}, {capsule}};
  models::KinematicChain chain{{models::JointGeometry{}}};
  Obstacle ball{"ball",
                {ShapeType::kSphere, Eigen::Vector3d(0.05, 0, 0), Eigen::Isometry3d::Identity()}};
  ball.shape.X_FS.translation() = Eigen::Vector3d(0.5, 0, 0.5);
  CollisionWorld world(model, chain, {ball}, {});
  const Eigen::Vector3d axis = R.col(2);
  const Eigen::Vector3d c = capsule.X_FS.translation();
  const double expected =
      SegmentPointDistance(c - 0.04 * axis, c + 0.04 * axis, ball.shape.X_FS.translation()) - 0.04 -
      0.05;
  ASSERT_LT(expected, 0.0);
  ASSERT_GT(expected, -1e-3);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  EXPECT_NEAR(world.ObstacleDistance(q), expected, 1e-6);
}

TEST_F(CollisionWorldTest, BoxDistanceAndPaddingMatchClosedForm) {
  OneLink robot;
  // Box below the arm: top face at z = −0.2; the capsule's lowest point is
  // at z = −0.05, so the gap is 0.15 m whatever the joint angle.
  Obstacle table{"table",
                 {ShapeType::kBox, Eigen::Vector3d(1.0, 1.0, 0.1), Eigen::Isometry3d::Identity()}};
  table.shape.X_FS.translation() = Eigen::Vector3d(0, 0, -0.3);
  for (double q : {0.0, 0.7, -2.0}) {
    Eigen::VectorXd qv(1);
    qv << q;
    CollisionWorld exact(robot.model, robot.chain, {table}, {});
    EXPECT_NEAR(exact.ObstacleDistance(qv), 0.15, kDistanceTol);
    CollisionWorld::Options padded;
    padded.padding_m = 0.149;
    EXPECT_TRUE(CollisionWorld(robot.model, robot.chain, {table}, padded).IsCollisionFree(qv));
    padded.padding_m = 0.151;
    CollisionWorld too_fat(robot.model, robot.chain, {table}, padded);
    EXPECT_FALSE(too_fat.IsCollisionFree(qv));
    // Distances ignore the padding.
    EXPECT_NEAR(too_fat.ObstacleDistance(qv), 0.15, kDistanceTol);
  }
}

TEST_F(CollisionWorldTest, PandaCapsulesSitWhereMujocoPutsThem) {
  sim::InstallMujocoErrorHandlers();
  const models::RobotDescription& panda = models::Panda();
  const sim::MjModelPtr model = sim::LoadModel(std::string(TESTBED_MODELS_DIR) + "/panda.xml");
  const RobotCollisionModel robot = RobotCollisionModelFromMjcf(model.get(), panda);
  ASSERT_EQ(robot.num_links(), 8);
  int shapes = 0;
  for (const auto& link : robot.link_shapes) shapes += static_cast<int>(link.size());
  EXPECT_EQ(shapes, 14);  // the capsules of models/panda/chain.xml

  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(model.get()), mj_deleteData);
  models::KinematicChain chain = panda.chain;
  chain.set_base(robot.X_WB_nominal);
  models::ChainData chain_data = chain.MakeData();
  std::vector<Eigen::Isometry3d> X_WL(8);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = panda.q_min_rad[i] + u(rng) * (panda.q_max_rad[i] - panda.q_min_rad[i]);
    for (int i = 0; i < 7; ++i) {
      data->qpos[model->jnt_qposadr[mj_name2id(model.get(), mjOBJ_JOINT,
                                               panda.joint_names[i].c_str())]] = q[i];
    }
    mj_kinematics(model.get(), data.get());
    LinkFrames(chain, q, &chain_data, &X_WL);
    // Walk the geoms in MJCF order, as RobotCollisionModelFromMjcf does.
    std::vector<size_t> next(8, 0);
    for (int g = 0; g < model->ngeom; ++g) {
      const std::string body = mj_id2name(model.get(), mjOBJ_BODY, model->geom_bodyid[g]);
      const auto it = std::find(robot.link_bodies.begin(), robot.link_bodies.end(), body);
      if (it == robot.link_bodies.end()) continue;
      const size_t l = static_cast<size_t>(it - robot.link_bodies.begin());
      const Shape& s = robot.link_shapes[l][next[l]++];
      const Eigen::Isometry3d X_WS = X_WL[l] * s.X_FS;
      const Eigen::Vector3d p_mj(data->geom_xpos[3 * g], data->geom_xpos[3 * g + 1],
                                 data->geom_xpos[3 * g + 2]);
      EXPECT_LT((X_WS.translation() - p_mj).norm(), 1e-9) << body << " geom " << g;
      Eigen::Matrix3d R_mj;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R_mj(r, c) = data->geom_xmat[9 * g + 3 * r + c];
      EXPECT_LT(models::RotationAngleBetween(X_WS.linear(), R_mj), 1e-9) << body << " geom " << g;
    }
  }
}

TEST_F(CollisionWorldTest, SelfCollisionOfNonAdjacentLinks) {
  SeedTask task = MakeSeedTask(0.0);
  CollisionWorld& world = *task.world;
  // Links 1 and 3 meet tangentially around the shoulder by construction and
  // are the only pair the home-pose rule disables.
  ASSERT_EQ(world.disabled_pairs().size(), 1u);
  EXPECT_EQ(world.disabled_pairs()[0], std::make_pair(1, 3));
  for (const auto& [i, j] : world.self_pairs()) EXPECT_GE(j - i, 2);
  EXPECT_TRUE(world.IsCollisionFree(models::Panda().q_home_rad));
  // Over random configurations, self distance > 0 and free of obstacles
  // agree with the boolean check.
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int self_hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = task.q_min[i] + u(rng) * (task.q_max[i] - task.q_min[i]);
    const double self = world.SelfDistance(q);
    const double obstacles = world.ObstacleDistanceAtCurrent();
    if (std::abs(self) < 1e-4 || std::abs(obstacles) < 1e-4) continue;  // tangent: either answer
    EXPECT_EQ(world.IsCollisionFree(q), self > 0 && obstacles > 0)
        << "self " << self << " obst " << obstacles;
    self_hits += self <= 0;
  }
  // Self-collision does fire (links folding onto each other), and only for
  // pairs at least two links apart (asserted above).
  EXPECT_GT(self_hits, 10);
}

}  // namespace
}  // namespace testbed::planning
