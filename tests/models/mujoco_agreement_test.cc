// The MJCF models (models/*.xml, written by models/tools/write_frames.py) and
// the project's nominal chains (the description files models/robots/*.yaml)
// describe the same robots: MuJoCo's flange poses, joint axes and Jacobians
// must equal KinematicChain's to kKinematicsAgreementTol, in every model file
// the description lists (its own file and, for most, the combined scene). Also checks names,
// limits, actuators, masses, contact filtering, base poses and a few poses computed by hand from
// the tables.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "models/kinematics/elementary_transforms.h"
#include "models/kinematics/kinematic_chain.h"
#include "models/description/robot_catalog.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "tests/test_helpers.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed {
namespace {

using models::RobotDescription;
using testbed::testing::kKinematicsAgreementTol;
using testbed::testing::MatricesNear;
using testbed::testing::UrdfPose;

constexpr int kRandomConfigurations = 1000;
constexpr std::uint64_t kSeed = 0x5eed2024u;
// MJCF joint limits are written with round-trip precision; 1e-12 rad leaves
// room only for the text round trip.
constexpr double kLimitTol = 1e-12;

std::string ModelPath(const std::string& file) {
  return std::string(TESTBED_MODELS_DIR) + "/" + file;
}

// Every model file some description lists, each once, in catalog order.
const std::vector<std::string>& AllModelFiles() {
  static const std::vector<std::string> files = [] {
    std::vector<std::string> out;
    for (const RobotDescription* robot : models::AllRobots()) {
      for (const std::string& file : robot->model_files) {
        if (std::find(out.begin(), out.end(), file) == out.end()) out.push_back(file);
      }
    }
    return out;
  }();
  return files;
}

Eigen::Isometry3d PoseFrom(const mjtNum* xpos, const mjtNum* xmat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(xpos[0], xpos[1], xpos[2]);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = xmat[3 * r + c];
  }
  return X;
}

Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  return PoseFrom(d->xpos + 3 * body, d->xmat + 9 * body);
}

Eigen::Isometry3d SitePose(const mjData* d, int site) {
  return PoseFrom(d->site_xpos + 3 * site, d->site_xmat + 9 * site);
}

// Ids of the chain's hinges in chain order; fails the test if one is missing.
std::vector<int> JointIds(const mjModel* m, const RobotDescription& robot) {
  std::vector<int> ids;
  for (const std::string& name : robot.joint_names) {
    const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    EXPECT_GE(id, 0) << "no joint " << name;
    ids.push_back(id);
  }
  return ids;
}

void SetChainQ(const mjModel* m, mjData* d, const std::vector<int>& joint_ids,
               const Eigen::VectorXd& q) {
  for (size_t i = 0; i < joint_ids.size(); ++i) {
    d->qpos[m->jnt_qposadr[joint_ids[i]]] = q[static_cast<Eigen::Index>(i)];
  }
}

Eigen::VectorXd RandomQ(const RobotDescription& robot, std::mt19937_64* rng) {
  Eigen::VectorXd q(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    std::uniform_real_distribution<double> u(robot.q_min_rad[i], robot.q_max_rad[i]);
    q[i] = u(*rng);
  }
  return q;
}

// Fails on any MuJoCo warning raised during the test.
class MujocoModelTest : public testbed::testing::MujocoTest {
 protected:
  // Loads a model file and makes its data; fails the test on a load error.
  void Load(const std::string& file) {
    ASSERT_NO_THROW(model_ = sim::LoadModel(ModelPath(file))) << file;
    data_.reset(mj_makeData(model_.get()));
    ASSERT_NE(data_, nullptr);
  }

  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
};

// ---------------------------------------------------------------------------
// Per (robot, model file) tests.

struct RobotInFile {
  const RobotDescription* robot;
  std::string file;
};

void PrintTo(const RobotInFile& c, std::ostream* os) { *os << c.robot->name << " in " << c.file; }

std::vector<RobotInFile> AllRobotsInFiles() {
  std::vector<RobotInFile> cases;
  for (const RobotDescription* robot : models::AllRobots()) {
    for (const std::string& file : robot->model_files) cases.push_back({robot, file});
  }
  return cases;
}

std::string CaseName(const ::testing::TestParamInfo<RobotInFile>& info) {
  std::string file = info.param.file;
  file = file.substr(0, file.find('.'));
  return info.param.robot->name + "_in_" + file;
}

class RobotModelTest : public MujocoModelTest, public ::testing::WithParamInterface<RobotInFile> {
 protected:
  void SetUp() override {
    MujocoModelTest::SetUp();
    Load(GetParam().file);
  }
  const RobotDescription& robot() const { return *GetParam().robot; }
};

TEST_P(RobotModelTest, FlangePoseJointAxesAndJacobianAgreeWithChain) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const std::vector<int> joints = JointIds(m, robot());
  const int base = mj_name2id(m, mjOBJ_BODY, robot().base_body.c_str());
  const int site = mj_name2id(m, mjOBJ_SITE, robot().flange_site.c_str());
  ASSERT_GE(base, 0) << "no body " << robot().base_body;
  ASSERT_GE(site, 0) << "no site " << robot().flange_site;
  ASSERT_EQ(static_cast<int>(joints.size()), robot().num_joints());

  models::KinematicChain chain = robot().chain;
  models::ChainData chain_data = chain.MakeData();
  std::vector<mjtNum> jacp(3 * static_cast<size_t>(m->nv));
  std::vector<mjtNum> jacr(3 * static_cast<size_t>(m->nv));
  std::mt19937_64 rng(kSeed);

  double max_position_error = 0.0;
  double max_angle_error = 0.0;
  double max_axis_error = 0.0;
  double max_jacobian_error = 0.0;
  for (int sample = 0; sample < kRandomConfigurations; ++sample) {
    const Eigen::VectorXd q = RandomQ(robot(), &rng);
    mj_resetData(m, d);
    SetChainQ(m, d, joints, q);
    mj_kinematics(m, d);
    mj_comPos(m, d);  // for mj_jacSite

    chain.set_base(BodyPose(d, base));
    chain.Jacobian(q, &chain_data);

    const Eigen::Isometry3d X_mj = SitePose(d, site);
    const Eigen::Isometry3d& X_chain = chain_data.X_WT;
    const double position_error = (X_mj.translation() - X_chain.translation()).norm();
    const double angle_error = models::RotationAngleBetween(X_mj.linear(), X_chain.linear());
    max_position_error = std::max(max_position_error, position_error);
    max_angle_error = std::max(max_angle_error, angle_error);
    ASSERT_LE(position_error, kKinematicsAgreementTol)
        << "sample " << sample << ", q = " << q.transpose();
    ASSERT_LE(angle_error, kKinematicsAgreementTol)
        << "sample " << sample << ", q = " << q.transpose();

    // Each hinge sits at the chain's joint frame origin, about its z axis.
    for (int i = 0; i < robot().num_joints(); ++i) {
      const int j = joints[static_cast<size_t>(i)];
      const Eigen::Vector3d anchor(d->xanchor[3 * j], d->xanchor[3 * j + 1], d->xanchor[3 * j + 2]);
      const Eigen::Vector3d axis(d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]);
      max_axis_error = std::max({max_axis_error, (anchor - chain_data.X_WJ[i].translation()).norm(),
                                 (axis - chain_data.X_WJ[i].linear().col(2)).norm()});
    }

    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J_mj(6, robot().num_joints());
    for (int i = 0; i < robot().num_joints(); ++i) {
      const int dof = m->jnt_dofadr[joints[static_cast<size_t>(i)]];
      for (int r = 0; r < 3; ++r) {
        J_mj(r, i) = jacp[static_cast<size_t>(r * m->nv + dof)];
        J_mj(3 + r, i) = jacr[static_cast<size_t>(r * m->nv + dof)];
      }
    }
    max_jacobian_error =
        std::max(max_jacobian_error, (J_mj - chain_data.J_WT).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max_axis_error, kKinematicsAgreementTol);
  EXPECT_LE(max_jacobian_error, kKinematicsAgreementTol);

  std::ostringstream os;
  os.precision(3);
  os << robot().name << " in " << GetParam().file << ": max flange error " << max_position_error
     << " m, " << max_angle_error << " rad; joint anchor/axis " << max_axis_error << "; Jacobian "
     << max_jacobian_error << " over " << kRandomConfigurations << " configurations";
  RecordProperty("agreement", os.str());
  std::printf("[ agreement] %s\n", os.str().c_str());
}

TEST_P(RobotModelTest, JointsAreLimitedHingesWithTheCatalogRanges) {
  const mjModel* m = model_.get();
  const std::vector<int> joints = JointIds(m, robot());
  for (int i = 0; i < robot().num_joints(); ++i) {
    const int j = joints[static_cast<size_t>(i)];
    if (j < 0) continue;
    SCOPED_TRACE(robot().joint_names[static_cast<size_t>(i)]);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_NEAR(m->jnt_range[2 * j], robot().q_min_rad[i], kLimitTol);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], robot().q_max_rad[i], kLimitTol);
    EXPECT_EQ(m->qpos0[m->jnt_qposadr[j]], 0.0) << "q = 0 must be the model pose";
    // Joint i moves body i+1, whose parent carries joint i-1 (or is the base).
    const int body = m->jnt_bodyid[j];
    const int parent = m->body_parentid[body];
    if (i == 0) {
      EXPECT_STREQ(mj_id2name(m, mjOBJ_BODY, parent), robot().base_body.c_str());
    } else {
      EXPECT_EQ(parent, m->jnt_bodyid[joints[static_cast<size_t>(i - 1)]]);
    }
    EXPECT_EQ(m->body_jntnum[body], 1);
  }
}

TEST_P(RobotModelTest, EachJointHasATorqueMotorWithTheCatalogLimit) {
  const mjModel* m = model_.get();
  const std::vector<int> joints = JointIds(m, robot());
  for (int i = 0; i < robot().num_joints(); ++i) {
    const std::string& name = robot().actuator_names[static_cast<size_t>(i)];
    SCOPED_TRACE(name);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    ASSERT_GE(a, 0) << "no actuator " << name;
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_trnid[2 * a], joints[static_cast<size_t>(i)]);
    // A motor: force = gear * ctrl, no dynamics, no bias.
    EXPECT_EQ(m->actuator_dyntype[a], mjDYN_NONE);
    EXPECT_EQ(m->actuator_gaintype[a], mjGAIN_FIXED);
    EXPECT_EQ(m->actuator_biastype[a], mjBIAS_NONE);
    EXPECT_EQ(m->actuator_gainprm[a * mjNGAIN], 1.0);
    EXPECT_EQ(m->actuator_gear[6 * a], 1.0);
    for (int k = 1; k < 6; ++k) EXPECT_EQ(m->actuator_gear[6 * a + k], 0.0);
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a], -robot().tau_max_Nm[i], kLimitTol);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * a + 1], robot().tau_max_Nm[i], kLimitTol);
  }
}

INSTANTIATE_TEST_SUITE_P(AllRobots, RobotModelTest, ::testing::ValuesIn(AllRobotsInFiles()),
                         CaseName);

// ---------------------------------------------------------------------------
// Per model file tests.

class ModelFileTest : public MujocoModelTest, public ::testing::WithParamInterface<std::string> {
 protected:
  void SetUp() override {
    MujocoModelTest::SetUp();
    Load(GetParam());
  }
};

std::string FileCaseName(const ::testing::TestParamInfo<std::string>& info) {
  return info.param.substr(0, info.param.find('.'));
}

TEST_P(ModelFileTest, EveryBodyWithGeometryOrJointsHasMassAndInertia) {
  const mjModel* m = model_.get();
  for (int b = 1; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m, mjOBJ_BODY, b);
    SCOPED_TRACE(name);
    if (m->body_geomnum[b] == 0 && m->body_jntnum[b] == 0) {
      // Only scene.xml's static wrappers that place a robot's base are empty.
      EXPECT_TRUE(name.ends_with("_mount")) << "empty body";
      EXPECT_EQ(m->body_weldid[b], 0) << "empty bodies must be static";
      continue;
    }
    EXPECT_GT(m->body_mass[b], 0.0);
    for (int k = 0; k < 3; ++k) EXPECT_GT(m->body_inertia[3 * b + k], 0.0);
  }
}

TEST_P(ModelFileTest, OnlyTorqueMotorsOneForEachHinge) {
  const mjModel* m = model_.get();
  std::vector<int> motors_per_joint(static_cast<size_t>(m->njnt), 0);
  for (int a = 0; a < m->nu; ++a) {
    ASSERT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_biastype[a], mjBIAS_NONE);
    ++motors_per_joint[static_cast<size_t>(m->actuator_trnid[2 * a])];
  }
  for (int j = 0; j < m->njnt; ++j) {
    EXPECT_EQ(motors_per_joint[static_cast<size_t>(j)], 1) << mj_id2name(m, mjOBJ_JOINT, j);
  }
  int catalog_joints = 0;
  for (const RobotDescription* robot : models::AllRobots()) {
    const auto& files = robot->model_files;
    if (std::find(files.begin(), files.end(), GetParam()) != files.end()) {
      catalog_joints += robot->num_joints();
    }
  }
  EXPECT_EQ(m->njnt, catalog_joints) << "joints not in the catalog";
}

TEST_P(ModelFileTest, FollowsTheContactFilteringConvention) {
  const mjModel* m = model_.get();
  for (int g = 0; g < m->ngeom; ++g) {
    const bool world = m->geom_bodyid[g] == 0;
    SCOPED_TRACE(::testing::Message()
                 << "geom " << g << " in body " << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]));
    EXPECT_EQ(m->geom_contype[g], world ? 1 : 2);
    EXPECT_EQ(m->geom_conaffinity[g], world ? 3 : 1);
    if (!world) {
      EXPECT_EQ(m->geom_type[g], mjGEOM_CAPSULE);
    }
  }
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "overview"), 0);
}

// The catalog's robots whose base body is in the loaded model.
std::vector<const RobotDescription*> RobotsIn(const mjModel* m) {
  std::vector<const RobotDescription*> robots;
  for (const RobotDescription* robot : models::AllRobots()) {
    if (mj_name2id(m, mjOBJ_BODY, robot->base_body.c_str()) >= 0) robots.push_back(robot);
  }
  return robots;
}

void SetHome(const mjModel* m, mjData* d) {
  for (const RobotDescription* robot : RobotsIn(m)) {
    SetChainQ(m, d, JointIds(m, *robot), robot->q_home_rad);
  }
}

// Runs start at the catalog's home poses: there the capsules must touch
// nothing (robot-robot contacts are filtered, so this is robot vs floor).
TEST_P(ModelFileTest, HomePosesAreInsideTheLimitsAndTouchNothing) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  ASSERT_FALSE(RobotsIn(m).empty());
  for (const RobotDescription* robot : RobotsIn(m)) {
    const std::vector<int> joints = JointIds(m, *robot);
    for (int i = 0; i < robot->num_joints(); ++i) {
      const int j = joints[static_cast<size_t>(i)];
      EXPECT_GE(robot->q_home_rad[i], m->jnt_range[2 * j]) << robot->joint_names[i];
      EXPECT_LE(robot->q_home_rad[i], m->jnt_range[2 * j + 1]) << robot->joint_names[i];
    }
  }
  mj_resetData(m, d);
  SetHome(m, d);
  mj_forward(m, d);
  for (int c = 0; c < d->ncon; ++c) {
    ADD_FAILURE() << "contact at home between "
                  << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[d->contact[c].geom1]) << " and "
                  << mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[d->contact[c].geom2]);
  }
}

// A few hundred steps with zero torque from q = 0, from mid-range and from
// home: the arms fall onto the floor; nothing may blow up or warn.
TEST_P(ModelFileTest, ZeroTorqueSimulationStaysFinite) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  for (const int start : {0, 1, 2}) {
    mj_resetData(m, d);
    if (start == 1) {
      for (int j = 0; j < m->njnt; ++j) {
        d->qpos[m->jnt_qposadr[j]] = 0.5 * (m->jnt_range[2 * j] + m->jnt_range[2 * j + 1]);
      }
    } else if (start == 2) {
      SetHome(m, d);
    }
    for (int step = 0; step < 500; ++step) mj_step(m, d);
    for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i]));
    for (int i = 0; i < m->nv; ++i) ASSERT_TRUE(std::isfinite(d->qvel[i]));
  }
}

INSTANTIATE_TEST_SUITE_P(AllFiles, ModelFileTest, ::testing::ValuesIn(AllModelFiles()),
                         FileCaseName);

// ---------------------------------------------------------------------------
// Base poses and hand-computed poses (independent of KinematicChain).

class BasePoseTest : public MujocoModelTest {};

TEST_F(BasePoseTest, SceneBasesSitWhereTheScenarioConventionsExpect) {
  Load("scene.xml");
  mj_kinematics(model_.get(), data_.get());
  const struct {
    const char* body;
    Eigen::Vector3d position;
  } expected[] = {{"panda_link0", {0, 0, 0}},  // Panda base = world frame
                  {"kr5_base", {0, -1.5, 0}},
                  {"yumi_body", {0, 1.5, 0}}};
  for (const auto& e : expected) {
    const int b = mj_name2id(model_.get(), mjOBJ_BODY, e.body);
    ASSERT_GE(b, 0) << e.body;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = e.position;
    EXPECT_TRUE(
        MatricesNear(X.matrix(), BodyPose(data_.get(), b).matrix(), kKinematicsAgreementTol))
        << e.body;
  }
}

TEST_F(BasePoseTest, StandaloneBasesSitAtTheWorldOrigin) {
  const struct {
    const char* file;
    const char* body;
  } bases[] = {{"panda.xml", "panda_link0"},
               {"kr5.xml", "kr5_base"},
               {"yumi.xml", "yumi_body"},
               {"ur5e.xml", "ur5e_base"}};
  for (const auto& base : bases) {
    SCOPED_TRACE(base.file);
    Load(base.file);
    mj_kinematics(model_.get(), data_.get());
    const int b = mj_name2id(model_.get(), mjOBJ_BODY, base.body);
    ASSERT_GE(b, 0) << base.body;
    EXPECT_TRUE(MatricesNear(Eigen::Matrix4d::Identity(), BodyPose(data_.get(), b).matrix(),
                             kKinematicsAgreementTol));
  }
}

// ABB's description mounts the arms with URDF fixed-axis rpy (UrdfPose).

TEST_F(BasePoseTest, YumiArmBasesFollowAbbsMounting) {
  for (const char* file : {"yumi.xml", "scene.xml"}) {
    SCOPED_TRACE(file);
    Load(file);
    mj_kinematics(model_.get(), data_.get());
    const int torso = mj_name2id(model_.get(), mjOBJ_BODY, "yumi_body");
    const int right = mj_name2id(model_.get(), mjOBJ_BODY, "yumi_r_base");
    const int left = mj_name2id(model_.get(), mjOBJ_BODY, "yumi_l_base");
    ASSERT_GE(torso, 0);
    ASSERT_GE(right, 0);
    ASSERT_GE(left, 0);
    const Eigen::Isometry3d X_WT = BodyPose(data_.get(), torso);
    EXPECT_TRUE(MatricesNear(
        UrdfPose({0.05355, -0.0725, 0.41492}, {-0.9781, -0.5716, 2.3180}).matrix(),
        (X_WT.inverse() * BodyPose(data_.get(), right)).matrix(), kKinematicsAgreementTol));
    EXPECT_TRUE(MatricesNear(
        UrdfPose({0.05355, 0.07250, 0.41492}, {0.9781, -0.5682, -2.3180}).matrix(),
        (X_WT.inverse() * BodyPose(data_.get(), left)).matrix(), kKinematicsAgreementTol));
  }
}

// Flange pose in the base body's frame at q = 0, summed by hand from the
// tables (independent of KinematicChain).
struct HandPose {
  const char* robot;
  Eigen::Vector3d p_m;
  Eigen::Matrix3d R;  // columns: flange x, y, z in the base frame
};

std::vector<HandPose> HandComputedPoses() {
  std::vector<HandPose> poses;
  Eigen::Matrix3d R;
  // Panda (MDH): x = a4 + a5 + a7 = 0.0825 - 0.0825 + 0.088 = 0.088;
  // z = d1 + d3 + d5 - d_flange = 0.333 + 0.316 + 0.384 - 0.107 = 0.926 (the
  // two alpha = pi/2 of joints 6 and 7 turn z7 downwards). Standard Franka
  // result: x = (1, 0, 0), z = (0, 0, -1).
  R << 1, 0, 0,  //
      0, -1, 0,  //
      0, 0, -1;
  poses.push_back({"panda", {0.088, 0.0, 0.926}, R});
  // KR5 (DH, seed 002 Table 1): x = a1 + a2 + d4 + d6 = 0.075 + 0.270 + 0.295
  // + 0.080 = 0.720; z = d1 + a3 = 0.335 + 0.090 = 0.425 (theta3 = 90 deg
  // turns the a3 offset upwards). Rotations Rx(90)·Rz(90)Rx(90)·Rx(90)·
  // Rz(180)Rx(90) leave the flange z along +x, x along -z, y along +y.
  R << 0, 0, 1,  //
      0, 1, 0,   //
      -1, 0, 0;
  poses.push_back({"kr5", {0.720, 0.0, 0.425}, R});
  // YuMi arm (DH, seed 004 Table 3.1, physical order 1 2 7 3 4 5 6): the
  // alphas alternate -pi/2, +pi/2 and cancel pairwise, so R = I;
  // x = a1 + a2 + a7 + a3 + a4 + a5 = -0.030 + 0.030 + 0.0405 - 0.0405
  //     + 0.0135 - 0.027 = -0.0135;
  // z = d1 + d7 + d4 + d6 = 0.110 + 0.2465 + 0.265 + 0.032 = 0.6535.
  R.setIdentity();
  poses.push_back({"yumi_right", {-0.0135, 0.0, 0.6535}, R});
  poses.push_back({"yumi_left", {-0.0135, 0.0, 0.6535}, R});
  // UR5e (DH, Universal Robots' table): the arm lies stretched along -x,
  // x = a2 + a3 = -0.425 - 0.3922 = -0.8172; the wrist offsets go sideways
  // and down, y = -(d4 + d6) = -0.2329, z = d1 - d5 = 0.1625 - 0.0997 =
  // 0.0628; alpha1 = alpha4 = pi/2 and alpha5 = -pi/2 leave the flange x
  // along +x, y along +z and z along -y.
  R << 1, 0, 0,  //
      0, 0, -1,  //
      0, 1, 0;
  poses.push_back({"ur5e", {-0.8172, -0.2329, 0.0628}, R});
  return poses;
}

TEST_F(BasePoseTest, FlangeAtZeroMatchesHandComputedPoses) {
  for (const HandPose& pose : HandComputedPoses()) {
    const RobotDescription& robot = models::RobotByName(pose.robot);
    for (const std::string& file : robot.model_files) {
      SCOPED_TRACE(std::string(pose.robot) + " in " + file);
      Load(file);
      mj_resetData(model_.get(), data_.get());  // qpos = qpos0 = 0
      mj_kinematics(model_.get(), data_.get());
      const int base = mj_name2id(model_.get(), mjOBJ_BODY, robot.base_body.c_str());
      const int site = mj_name2id(model_.get(), mjOBJ_SITE, robot.flange_site.c_str());
      ASSERT_GE(base, 0);
      ASSERT_GE(site, 0);
      const Eigen::Isometry3d X_BF =
          BodyPose(data_.get(), base).inverse() * SitePose(data_.get(), site);
      EXPECT_TRUE(MatricesNear(pose.p_m, X_BF.translation(), kKinematicsAgreementTol));
      EXPECT_TRUE(MatricesNear(pose.R, X_BF.linear(), kKinematicsAgreementTol));
      // The catalog's chain agrees with the hand computation too.
      const Eigen::Isometry3d X_chain =
          robot.chain.ToolPose(Eigen::VectorXd::Zero(robot.num_joints()));
      EXPECT_TRUE(MatricesNear(pose.p_m, X_chain.translation(), kKinematicsAgreementTol));
      EXPECT_TRUE(MatricesNear(pose.R, X_chain.linear(), kKinematicsAgreementTol));
    }
  }
}

}  // namespace
}  // namespace testbed
