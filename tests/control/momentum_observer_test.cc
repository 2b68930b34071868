// The generalised-momentum observer (control/momentum_observer.h) on the
// YuMi's right arm of models/yumi_head.xml, simulated by MuJoCo: a joint PD
// servo with gravity feedforward at 250 Hz holds its torques over four 1 kHz
// physics steps, and the observer sees only what a real controller has — the
// torques the motors gave (qfrc_actuator at the arm's dofs), q, q̇ and the
// nominal model. Contacts are disabled in the simulated world (free space),
// so the tests hold whatever the head of the scene is. The nominal model is
// the simulated one here: what is tested is the observer, not a model error.

#include "control/momentum_observer.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "control/joint_pd_controller.h"
#include "control/joint_trajectory.h"
#include "models/description/robot_catalog.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/test_helpers.h"

namespace testbed::control {
namespace {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

constexpr double kControlStep_s = 0.004;  // 250 Hz, the YuMi controller's rate

std::string YumiHeadPath() { return std::string(TESTBED_MODELS_DIR) + "/yumi_head.xml"; }

class MomentumObserverTest : public testbed::testing::MujocoTest {};

// MuJoCo addresses of one robot's joints and motors.
struct Binding {
  std::vector<int> qpos, dof, actuator;
};

Binding Bind(const mjModel* m, const models::RobotDescription& robot) {
  Binding b;
  for (const std::string& name : robot.joint_names) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    EXPECT_GE(j, 0) << name;
    b.qpos.push_back(m->jnt_qposadr[j]);
    b.dof.push_back(m->jnt_dofadr[j]);
  }
  for (const std::string& name : robot.actuator_names) {
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    EXPECT_GE(a, 0) << name;
    b.actuator.push_back(a);
  }
  return b;
}

// The simulated YuMi: the right arm driven by the caller's torques, the left
// one held at home by a plain PD so that it stays out of the way.
class SimulatedYumi {
 public:
  SimulatedYumi() : model_(sim::LoadModel(YumiHeadPath())) {
    model_->opt.disableflags |= mjDSBL_CONTACT;  // free space: no head, floor or table
    data_.reset(mj_makeData(model_.get()));
    right_ = Bind(model_.get(), models::YumiRight());
    left_ = Bind(model_.get(), models::YumiLeft());
    platform_ = mj_name2id(model_.get(), mjOBJ_BODY, "yumi_r_platform");
    EXPECT_GE(platform_, 0);
    steps_per_tick_ = static_cast<int>(std::lround(kControlStep_s / model_->opt.timestep));
    EXPECT_EQ(steps_per_tick_, 4);  // 1 kHz physics
    SetPose(right_, models::YumiRight().q_home_rad);
    SetPose(left_, models::YumiLeft().q_home_rad);
    mj_forward(model_.get(), data_.get());
  }

  void ReadState(Eigen::VectorXd* q, Eigen::VectorXd* dq) const {
    for (size_t i = 0; i < right_.dof.size(); ++i) {
      (*q)[static_cast<Eigen::Index>(i)] = data_->qpos[right_.qpos[i]];
      (*dq)[static_cast<Eigen::Index>(i)] = data_->qvel[right_.dof[i]];
    }
  }

  /// Holds `tau` on the right arm's motors over one control tick and returns
  /// the torques they gave (qfrc_actuator: gear-1 motors, so the command
  /// clipped to ctrlrange, the same on every physics step of the tick).
  void Tick(const Eigen::VectorXd& tau, Eigen::VectorXd* tau_applied) {
    for (size_t i = 0; i < right_.actuator.size(); ++i)
      data_->ctrl[right_.actuator[i]] = tau[static_cast<Eigen::Index>(i)];
    const Eigen::VectorXd& home = models::YumiLeft().q_home_rad;
    for (int s = 0; s < steps_per_tick_; ++s) {
      for (size_t i = 0; i < left_.actuator.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        data_->ctrl[left_.actuator[i]] =
            200.0 * (home[k] - data_->qpos[left_.qpos[i]]) - 10.0 * data_->qvel[left_.dof[i]];
      }
      mj_step(model_.get(), data_.get());
    }
    for (size_t i = 0; i < right_.dof.size(); ++i)
      (*tau_applied)[static_cast<Eigen::Index>(i)] = data_->qfrc_actuator[right_.dof[i]];
  }

  /// A force (N, world frame) on yumi_r_platform; MuJoCo applies
  /// xfrc_applied at the body's centre of mass.
  void SetPlatformForce(const Eigen::Vector3d& F_W) {
    for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * platform_ + i] = F_W[i];
  }

  /// The 6×7 Jacobian of the platform's centre of mass (rows 0–2 linear),
  /// at the current state: where the applied force acts.
  Jacobian PlatformComJacobian() const {
    const int nv = model_->nv;
    std::vector<mjtNum> jacp(static_cast<size_t>(3 * nv)), jacr(static_cast<size_t>(3 * nv));
    mj_jacBodyCom(model_.get(), data_.get(), jacp.data(), jacr.data(), platform_);
    Jacobian J(6, static_cast<Eigen::Index>(right_.dof.size()));
    for (size_t c = 0; c < right_.dof.size(); ++c) {
      for (int r = 0; r < 3; ++r) {
        const auto k = static_cast<size_t>(r * nv + right_.dof[c]);
        J(r, static_cast<Eigen::Index>(c)) = jacp[k];
        J(r + 3, static_cast<Eigen::Index>(c)) = jacr[k];
      }
    }
    return J;
  }

 private:
  void SetPose(const Binding& b, const Eigen::VectorXd& q) {
    for (size_t i = 0; i < b.qpos.size(); ++i)
      data_->qpos[b.qpos[i]] = q[static_cast<Eigen::Index>(i)];
  }

  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
  Binding right_, left_;
  int platform_ = -1;
  int steps_per_tick_ = 0;
};

// A fast rest-to-rest tour from home, at up to 85–95 % of the YuMi's rated
// joint speeds (Table 3.2) and peak accelerations above its assumed limits:
// the harshest motion the observer must stay quiet in.
QuinticWaypointTrajectory FastTour() {
  const Eigen::VectorXd home = models::YumiRight().q_home_rad;
  const double deg = M_PI / 180.0;
  Eigen::VectorXd a(7), b(7);
  a << 50, 30, -50, 35, 90, -40, 90;
  b << -35, -20, 40, -30, -90, 30, -90;
  return QuinticWaypointTrajectory({home, home + deg * a, home + deg * b, home}, {0.7, 1.0, 0.6});
}

// The servo and the observer in the loop, one control tick per call.
class ServoLoop {
 public:
  explicit ServoLoop(MomentumObserver::Options options = {})
      : dynamics_(YumiHeadPath()),
        arm_(dynamics_.AddArm(models::YumiRight())),
        observer_(&dynamics_, arm_, options),
        pd_(PdOptions()) {
    const Eigen::Index n = 7;
    q_.setZero(n);
    dq_.setZero(n);
    zero_.setZero(n);
    gravity_.setZero(n);
    tau_.setZero(n);
    tau_applied_.setZero(n);
    reference_ = {models::YumiRight().q_home_rad, zero_, zero_};
  }

  /// One tick at time t: measure, update the observer (or start it on the
  /// first tick), command the servo towards `trajectory` (or hold home).
  const Eigen::VectorXd& Tick(double t_s, const QuinticWaypointTrajectory* trajectory) {
    world_.ReadState(&q_, &dq_);
    if (ticks_++ == 0) {
      observer_.Reset(q_, dq_);
    } else {
      observer_.Update(tau_applied_, q_, dq_, kControlStep_s);  // the torque of the tick just ended
    }
    if (trajectory != nullptr) trajectory->Sample(t_s, &reference_);
    dynamics_.InverseDynamics(arm_, q_, zero_, zero_, &gravity_);  // gravity feedforward
    pd_.Compute(reference_, q_, dq_, gravity_, &tau_);
    world_.Tick(tau_, &tau_applied_);
    return observer_.external_torque();
  }

  SimulatedYumi& world() { return world_; }
  NominalDynamics& dynamics() { return dynamics_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& dq() const { return dq_; }
  const MomentumObserver& observer() const { return observer_; }

 private:
  static JointPdController::Options PdOptions() {
    const models::RobotDescription& robot = models::YumiRight();
    return {robot.kp_Nm_per_rad, robot.kd_Nms_per_rad, robot.tau_max_Nm};
  }

  SimulatedYumi world_;
  NominalDynamics dynamics_;
  int arm_;
  MomentumObserver observer_;
  JointPdController pd_;
  JointReference reference_;
  Eigen::VectorXd q_, dq_, zero_, gravity_, tau_, tau_applied_;
  int ticks_ = 0;
};

// ---------------------------------------------------------------------------
// The nominal model's momentum terms.

struct State {
  Eigen::VectorXd q, dq;
};

State RandomState(std::mt19937_64& rng) {
  const models::RobotDescription& robot = models::YumiRight();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 2.0);
  State s{Eigen::VectorXd(7), Eigen::VectorXd(7)};
  for (int i = 0; i < 7; ++i) {
    s.q[i] = robot.q_min_rad[i] + (robot.q_max_rad[i] - robot.q_min_rad[i]) * u(rng);
    s.dq[i] = g(rng);
  }
  return s;
}

// An independent MuJoCo of the same nominal model at one arm state.
class ReferenceModel {
 public:
  ReferenceModel() : model_(sim::LoadModel(YumiHeadPath())) {
    model_->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_SENSOR;
    model_->opt.enableflags |= mjENBL_ENERGY;  // for mj_energyVel
    data_.reset(mj_makeData(model_.get()));
    arm_ = Bind(model_.get(), models::YumiRight());
  }
  void Forward(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    for (size_t i = 0; i < arm_.dof.size(); ++i) {
      data_->qpos[arm_.qpos[i]] = q[static_cast<Eigen::Index>(i)];
      data_->qvel[arm_.dof[i]] = dq[static_cast<Eigen::Index>(i)];
    }
    mj_forward(model_.get(), data_.get());
  }
  Eigen::MatrixXd ArmMass() const {
    const int nv = model_->nv;
    std::vector<mjtNum> full(static_cast<size_t>(nv * nv));
    mj_fullM(model_.get(), full.data(), data_->qM);
    Eigen::MatrixXd M(7, 7);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j)
        M(i, j) = full[static_cast<size_t>(arm_.dof[i] * nv + arm_.dof[j])];
    return M;
  }
  Eigen::VectorXd Arm(const mjtNum* field) const {
    Eigen::VectorXd v(7);
    for (int i = 0; i < 7; ++i) v[i] = field[arm_.dof[i]];
    return v;
  }
  const mjData* data() const { return data_.get(); }
  // Kinetic energy ½·q̇ᵀM(q)q̇ (armature included), MuJoCo's own.
  double KineticEnergy(const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    Forward(q, dq);
    mj_energyVel(model_.get(), data_.get());
    return data_->energy[1];
  }

 private:
  sim::MjModelPtr model_;
  sim::MjDataPtr data_;
  Binding arm_;
};

TEST_F(MomentumObserverTest, MassMatrixIsMujocosFullMassMatrix) {
  NominalDynamics dynamics(YumiHeadPath());
  const int arm = dynamics.AddArm(models::YumiRight());
  ReferenceModel reference;
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const State s = RandomState(rng);
    Eigen::MatrixXd M(7, 7);
    dynamics.MassMatrix(arm, s.q, &M);
    reference.Forward(s.q, s.dq);
    // The same CRB pass on the same numbers.
    EXPECT_TRUE(testing::MatricesNear(reference.ArmMass(), M, 1e-14));
    EXPECT_GT(M.diagonal().minCoeff(), 0.02);  // the wrist's armature at least
  }
}

// β = g − Cᵀq̇ − τ_passive, and Cᵀq̇ = ∂T/∂q for T = ½·q̇ᵀM(q)q̇ (from
// Lagrange's equations, c = Ṁq̇ − ∂T/∂q, whatever factorisation C takes):
// a route independent of MomentumTerms' Ṁq̇, by central differences of
// MuJoCo's kinetic energy in each joint.
TEST_F(MomentumObserverTest, MomentumTermsMatchTheGradientOfTheKineticEnergy) {
  NominalDynamics dynamics(YumiHeadPath());
  const int arm = dynamics.AddArm(models::YumiRight());
  ReferenceModel reference;
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 3; ++trial) {
    const State s = RandomState(rng);
    Eigen::MatrixXd M(7, 7);
    Eigen::VectorXd beta(7);
    dynamics.MomentumTerms(arm, s.q, s.dq, &M, &beta);

    reference.Forward(s.q, Eigen::VectorXd::Zero(7));
    const Eigen::VectorXd gravity = reference.Arm(reference.data()->qfrc_bias);
    reference.Forward(s.q, s.dq);
    const Eigen::VectorXd passive = reference.Arm(reference.data()->qfrc_passive);
    Eigen::VectorXd dT_dq(7);
    const double h = testing::kCentralDifferenceStep;
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd plus = s.q, minus = s.q;
      plus[i] += h;
      minus[i] -= h;
      dT_dq[i] =
          (reference.KineticEnergy(plus, s.dq) - reference.KineticEnergy(minus, s.dq)) / (2.0 * h);
    }
    const Eigen::VectorXd expected = gravity - dT_dq - passive;
    // T ≲ 5 J here: the differences' rounding ε·T/h ≈ 2e-10 and truncation
    // h²·|T'''| ≈ 1e-10 stay far below 1e-7 N·m, as do MomentumTerms' own.
    EXPECT_TRUE(testing::MatricesNear(expected, beta, 1e-7));
    EXPECT_GT(dT_dq.norm(), 0.1);  // the Coriolis part is really exercised
    reference.Forward(s.q, s.dq);
    EXPECT_TRUE(testing::MatricesNear(reference.ArmMass(), M, 1e-14));
  }
}

// The observer's terms live in an mjData of their own: evaluating them
// between SetMotion() and Solve() changes no feedforward torque.
TEST_F(MomentumObserverTest, MomentumTermsLeaveAPendingInverseDynamicsAlone) {
  NominalDynamics dynamics(YumiHeadPath());
  const int arm = dynamics.AddArm(models::YumiRight());
  std::mt19937_64 rng(13);
  const State a = RandomState(rng), b = RandomState(rng);
  const Eigen::VectorXd ddq = Eigen::VectorXd::Constant(7, 2.0);
  Eigen::VectorXd expected(7), actual(7), beta(7);
  Eigen::MatrixXd M(7, 7);
  dynamics.InverseDynamics(arm, a.q, a.dq, ddq, &expected);
  dynamics.SetMotion(arm, a.q, a.dq, ddq);
  dynamics.MomentumTerms(arm, b.q, b.dq, &M, &beta);
  dynamics.Solve();
  dynamics.Torques(arm, &actual);
  EXPECT_EQ(expected, actual);
}

// ---------------------------------------------------------------------------
// The observer in the loop.

// (a) No contact: the estimate stays near zero through the fast tour, with
// the servo's torques (saturating at times) as τ_m. What is left is the
// simulator's own time discretisation against the continuous model the
// observer integrates: MuJoCo's implicit Euler at 1 kHz evaluates damping
// and Coriolis forces at the step's end velocity, a difference of order
// ½·h_physics·|∂f/∂q̇|·|q̈| ≈ 0.0005 s × ~1 N·m·s/rad × 20 rad/s² ≈ 0.01 N·m
// (measured 0.017 N·m; with RK4 physics instead it falls to 0.0005 N·m, the
// observer's own trapezoidal β).
TEST_F(MomentumObserverTest, StaysNearZeroWithoutContactDuringFastMotion) {
  ServoLoop loop;
  const QuinticWaypointTrajectory tour = FastTour();
  const int ticks = static_cast<int>(std::lround((tour.duration_s() + 0.5) / kControlStep_s));
  Eigen::VectorXd worst = Eigen::VectorXd::Zero(7);
  double worst_force_N = 0.0, peak_speed = 0.0;
  for (int k = 0; k <= ticks; ++k) {
    const Jacobian J = loop.world().PlatformComJacobian();  // at the state this tick measures
    const Eigen::VectorXd& r = loop.Tick(k * kControlStep_s, &tour);
    worst = worst.cwiseMax(r.cwiseAbs());
    peak_speed = std::max(peak_speed, loop.dq().cwiseAbs().maxCoeff());
    worst_force_N = std::max(worst_force_N, ExternalForceAtFrame(J, r).norm());
  }
  std::cout << "[ measured ] no contact, peak joint speed " << peak_speed
            << " rad/s: max |r| per joint (N·m) " << worst.transpose() << "; max |F̂| "
            << worst_force_N << " N\n";
  EXPECT_GT(peak_speed, 4.0);  // a fast motion indeed
  // 0.05 N·m: five times the discretisation estimate above, and far below
  // the 8 N·m (norm over the joints) a 20 N push at the platform gives.
  EXPECT_LT(worst.maxCoeff(), 0.05);
  EXPECT_LT(worst_force_N, 1.0);
}

// (b) A 20 N step at the platform's centre of mass while the servo holds
// home (and gives way under the push): F̂ follows the first-order response
// F·(1 − e^{−K_O·t}), reaches 63 % after 1/K_O, and settles on F; r settles
// on J_vᵀ·F.
TEST_F(MomentumObserverTest, StepForceAtThePlatformIsAFirstOrderResponse) {
  ServoLoop loop;
  const double K = loop.observer().gains_per_s()[0];
  const Eigen::Vector3d F = 20.0 * Eigen::Vector3d(1.0, -1.0, 0.5).normalized();
  const Eigen::Vector3d u = F.normalized();
  const int onset = 50;  // 0.2 s at rest first
  const int ticks = onset + static_cast<int>(0.5 / kControlStep_s);
  double worst_curve_N = 0.0, t63_s = -1.0, previous_fraction = 0.0;
  Eigen::VectorXd r_end;
  Jacobian J;
  for (int k = 0; k <= ticks; ++k) {
    if (k == onset) loop.world().SetPlatformForce(F);  // acts from this tick on
    J = loop.world().PlatformComJacobian();            // at the state this tick measures
    const Eigen::VectorXd& r = loop.Tick(k * kControlStep_s, nullptr);
    if (k <= onset) continue;
    const double t = (k - onset) * kControlStep_s;  // the force has acted this long
    const Eigen::Vector3d F_hat = ExternalForceAtFrame(J, r);
    const double fraction = F_hat.dot(u) / F.norm();
    worst_curve_N = std::max(worst_curve_N, (F_hat - F * (1.0 - std::exp(-K * t))).norm());
    if (t63_s < 0.0 && fraction >= 1.0 - std::exp(-1.0)) {  // interpolated between ticks
      const double target = 1.0 - std::exp(-1.0);
      t63_s = t - kControlStep_s * (fraction - target) / (fraction - previous_fraction);
    }
    previous_fraction = fraction;
    r_end = r;
  }
  const Eigen::Vector3d F_hat = ExternalForceAtFrame(J, r_end);
  const Eigen::VectorXd tau_ext = J.topRows<3>().transpose() * F;
  const double steady_error = (F_hat - F).norm() / F.norm();
  std::cout << "[ measured ] 20 N step, K_O = " << K << "/s: t63 " << 1e3 * t63_s
            << " ms (1/K_O = " << 1e3 / K << " ms); max |F̂ − F(1 − e^{−K t})| " << worst_curve_N
            << " N; steady |F̂ − F|/|F| " << steady_error << "; |r − J_vᵀF| "
            << (r_end - tau_ext).norm() << " of |J_vᵀF| " << tau_ext.norm() << " N·m\n";
  EXPECT_NEAR(t63_s, 1.0 / K, 0.1 / K);
  EXPECT_LT(worst_curve_N, 0.02 * F.norm());  // first order all along, within 2 %
  EXPECT_LT(steady_error, 0.01);
  EXPECT_TRUE(testing::MatricesNear(tau_ext, r_end, 0.01 * tau_ext.norm()));
}

// The same step during the fast tour: r follows the low-passed J_vᵀ·F of
// the moving arm within the no-contact floor. Mapped through the current
// Jacobian, that lagging r is off by about the change of J_vᵀ·F over the lag
// 1/K_O; through the Jacobian low-passed like r (FrameJacobianFilter) it
// gives F back once the rise is over.
TEST_F(MomentumObserverTest, StepForceDuringFastMotionIsSeenThroughTheMotion) {
  ServoLoop loop;
  const double a = std::exp(-loop.observer().gains_per_s()[0] * kControlStep_s);
  FrameJacobianFilter filter(loop.observer());
  const QuinticWaypointTrajectory tour = FastTour();
  const Eigen::Vector3d F(0.0, 0.0, -20.0);
  const int onset = 150;  // 0.6 s, near the first segment's end
  const int ticks = static_cast<int>(std::lround(tour.duration_s() / kControlStep_s));
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(7);
  Jacobian J_previous;
  double worst_Nm = 0.0, worst_current_N = 0.0, worst_filtered_N = 0.0;
  for (int k = 0; k <= ticks; ++k) {
    if (k == onset) loop.world().SetPlatformForce(F);       // acts from this tick on
    const Jacobian J = loop.world().PlatformComJacobian();  // at the state this tick measures
    const Eigen::VectorXd& r = loop.Tick(k * kControlStep_s, &tour);
    if (k == 0) {
      filter.Reset(J);  // with the observer, at the first measured state
    } else {
      filter.Update(J, kControlStep_s);
    }
    if (k > onset) {  // r covers the tick just ended, and the force acted over it
      const Eigen::VectorXd tau_ext = 0.5 * (J_previous + J).topRows<3>().transpose() * F;
      expected = a * expected + (1.0 - a) * tau_ext;
      worst_Nm = std::max(worst_Nm, (r - expected).cwiseAbs().maxCoeff());
      if (k > onset + 25) {  // five time constants on
        worst_current_N = std::max(worst_current_N, (ExternalForceAtFrame(J, r) - F).norm());
        worst_filtered_N =
            std::max(worst_filtered_N, (ExternalForceAtFrame(filter.filtered(), r) - F).norm());
      }
    }
    J_previous = J;
  }
  std::cout << "[ measured ] 20 N step during the tour: max |r − low-passed J_vᵀF| " << worst_Nm
            << " N·m; after 5/K_O max |F̂ − F| " << worst_current_N << " N through the current J, "
            << worst_filtered_N << " N through the filtered J\n";
  EXPECT_LT(worst_Nm, 0.05);  // the no-contact bound
  EXPECT_LT(worst_filtered_N, 0.02 * F.norm());
  EXPECT_GT(worst_current_N, 5.0 * worst_filtered_N);  // the filter is what makes it so
}

// ---------------------------------------------------------------------------
// The noise → threshold relation of the header, statistically, on an arm at
// rest: white torque noise on τ_m gives σ_r = σ_τ·√((1 − a)/(1 + a)) per
// joint and F̂ ExternalForceCovariance's covariance; white velocity noise
// gives ‖M_i‖·σ_q̇·(1 − a)/h·√(2/(1 + a)).
TEST_F(MomentumObserverTest, NoiseGivesThePredictedResidualAndForceNoise) {
  NominalDynamics dynamics(YumiHeadPath());
  const int arm = dynamics.AddArm(models::YumiRight());
  MomentumObserver observer(&dynamics, arm, {});
  const Eigen::VectorXd q = models::YumiRight().q_home_rad, dq = Eigen::VectorXd::Zero(7);
  Eigen::MatrixXd M(7, 7);
  Eigen::VectorXd holding(7);
  dynamics.MomentumTerms(arm, q, dq, &M, &holding);  // at rest β is what the motors hold
  const Jacobian J = SimulatedYumi().PlatformComJacobian();
  const double sigma_tau = 0.1;  // N·m
  std::mt19937_64 rng(21);
  std::normal_distribution<double> noise(0.0, sigma_tau);
  observer.Reset(q, dq);
  const int ticks = 40000;  // 160 s; r is correlated over ~(1 + a)/(1 − a) ≈ 11 ticks
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(7), tau(7);
  Eigen::Matrix3d force_sum_sq = Eigen::Matrix3d::Zero();
  for (int k = 0; k < ticks; ++k) {
    for (int i = 0; i < 7; ++i) tau[i] = holding[i] + noise(rng);
    const Eigen::VectorXd& r = observer.Update(tau, q, dq, kControlStep_s);
    if (k < 100) continue;  // past the start-up transient
    sum_sq += r.cwiseAbs2();
    const Eigen::Vector3d F_hat = ExternalForceAtFrame(J, r);
    force_sum_sq += F_hat * F_hat.transpose();
  }
  const double n = ticks - 100;
  const double predicted = ResidualNoiseStd(sigma_tau, observer.gains_per_s()[0], kControlStep_s);
  const Eigen::VectorXd measured = (sum_sq / n).cwiseSqrt();
  const Eigen::Matrix3d covariance =
      ExternalForceCovariance(J, Eigen::VectorXd::Constant(7, predicted));
  const Eigen::Vector3d force_std = (force_sum_sq / n).diagonal().cwiseSqrt();
  std::cout << "[ measured ] σ_τ " << sigma_tau << " N·m → σ_r " << measured.transpose()
            << " (predicted " << predicted << "); σ_F̂ " << force_std.transpose() << " N (predicted "
            << covariance.diagonal().cwiseSqrt().transpose() << ")\n";
  // ~3600 independent samples: the σ estimate's own spread is ≈ 1.2 %, so
  // 5 % is four of its standard deviations.
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(measured[i] / predicted, 1.0, 0.05) << i;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(force_std[i] / std::sqrt(covariance(i, i)), 1.0, 0.05) << i;

  // White velocity noise σ_q̇ instead: ‖M_i‖·σ_q̇·(1 − a)/h·√(2/(1 + a)), the
  // header's figure (β's damping and Coriolis parts add < 1 % of it here).
  const double sigma_dq = 0.002;  // rad/s
  const double a = std::exp(-observer.gains_per_s()[0] * kControlStep_s);
  std::normal_distribution<double> velocity_noise(0.0, sigma_dq);
  Eigen::VectorXd noisy_dq(7);
  observer.Reset(q, dq);
  sum_sq.setZero();
  for (int k = 0; k < ticks; ++k) {
    for (int i = 0; i < 7; ++i) noisy_dq[i] = velocity_noise(rng);
    const Eigen::VectorXd& r = observer.Update(holding, q, noisy_dq, kControlStep_s);
    if (k >= 100) sum_sq += r.cwiseAbs2();
  }
  const Eigen::VectorXd velocity_predicted =
      M.rowwise().norm() * sigma_dq * (1.0 - a) / kControlStep_s * std::sqrt(2.0 / (1.0 + a));
  const Eigen::VectorXd velocity_measured = (sum_sq / n).cwiseSqrt();
  std::cout << "[ measured ] σ_q̇ " << sigma_dq << " rad/s → σ_r " << velocity_measured.transpose()
            << " (predicted " << velocity_predicted.transpose() << ")\n";
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(velocity_measured[i] / velocity_predicted[i], 1.0, 0.05) << i;
}

TEST_F(MomentumObserverTest, LatencyAndNoiseFormulas) {
  // Half the force: ln 2 time constants.
  EXPECT_NEAR(DetectionLatency_s(10.0, 20.0, 50.0), std::log(2.0) / 50.0, 1e-15);
  EXPECT_TRUE(std::isinf(DetectionLatency_s(20.0, 20.0, 50.0)));
  // K_O·h → 0: σ_r → σ_τ·√(K_O·h/2).
  EXPECT_NEAR(ResidualNoiseStd(1.0, 1.0, 1e-4), std::sqrt(0.5e-4), 1e-9);
}

// A force at the frame comes back exactly; a direction the joints cannot
// feel gives zero instead of a huge number.
TEST_F(MomentumObserverTest, ForceAtFrameInvertsTheJacobianTranspose) {
  const Jacobian J = SimulatedYumi().PlatformComJacobian();
  const Eigen::Vector3d F(3.0, -7.0, 11.0);
  const Eigen::VectorXd tau = J.topRows<3>().transpose() * F;
  EXPECT_TRUE(testing::MatricesNear(F, ExternalForceAtFrame(J, tau), 1e-10));
  Jacobian planar = J;
  planar.row(2).setZero();  // no joint moves the frame along z
  const Eigen::Vector3d F_hat = ExternalForceAtFrame(planar, planar.topRows<3>().transpose() * F);
  EXPECT_TRUE(testing::MatricesNear(Eigen::Vector3d(3.0, -7.0, 0.0), F_hat, 1e-10));
  EXPECT_THROW(ExternalForceAtFrame(J, Eigen::VectorXd::Zero(6)), std::invalid_argument);
}

// (c) Options and inputs are checked.
TEST_F(MomentumObserverTest, RejectsInvalidOptionsAndInputs) {
  std::string why;
  MomentumObserver::Options o;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  for (const double bad : {0.0, -5.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.gain_per_s = bad;
    EXPECT_FALSE(o.IsValid(&why)) << bad;
  }
  o = {};
  o.joint_gains_per_s = Eigen::VectorXd::Constant(7, 30.0);
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.joint_gains_per_s[3] = -1.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("joint_gains_per_s[3]"), std::string::npos) << why;

  NominalDynamics dynamics(YumiHeadPath());
  const int arm = dynamics.AddArm(models::YumiRight());
  EXPECT_THROW((void)MomentumObserver(&dynamics, arm, o), std::invalid_argument);
  o.joint_gains_per_s = Eigen::VectorXd::Constant(6, 30.0);  // the arm has 7
  EXPECT_THROW((void)MomentumObserver(&dynamics, arm, o), std::invalid_argument);
  EXPECT_THROW((void)MomentumObserver(&dynamics, arm + 1, {}), std::out_of_range);
  EXPECT_THROW((void)MomentumObserver(nullptr, arm, {}), std::invalid_argument);
  o.joint_gains_per_s = Eigen::VectorXd::LinSpaced(7, 10.0, 70.0);
  EXPECT_EQ(MomentumObserver(&dynamics, arm, o).gains_per_s(), o.joint_gains_per_s);

  MomentumObserver observer(&dynamics, arm, {});
  const Eigen::VectorXd q = models::YumiRight().q_home_rad, zero = Eigen::VectorXd::Zero(7);
  EXPECT_FALSE(observer.is_reset());
  EXPECT_THROW(observer.Update(zero, q, zero, kControlStep_s), std::logic_error);
  observer.Reset(q, zero);
  EXPECT_TRUE(observer.is_reset());
  EXPECT_THROW(observer.Update(Eigen::VectorXd::Zero(6), q, zero, kControlStep_s),
               std::invalid_argument);
  EXPECT_THROW(observer.Update(zero, q, zero, 0.0), std::invalid_argument);
  EXPECT_THROW(observer.Update(zero, q, zero, std::nan("")), std::invalid_argument);
  EXPECT_THROW(observer.Reset(Eigen::VectorXd::Zero(3), zero), std::invalid_argument);
}

// A wrench at the frame maps to joint torques as τ = Jᵀ·w; for a 7-joint
// Jacobian away from a singularity the map back is exact, moment included
// (what ExternalForceAtFrame drops for a contact off the frame's origin).
TEST(ExternalWrenchAtFrameTest, RecoversForceAndMomentExactly) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Jacobian J(6, 7);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 7; ++c) J(r, c) = n(rng);
  }
  Eigen::Matrix<double, 6, 1> w;
  w << 12.0, -3.0, 4.5, 0.4, -0.25, 0.1;
  const Eigen::VectorXd tau = J.transpose() * w;
  EXPECT_LT((ExternalWrenchAtFrame(J, tau) - w).norm(), 1e-10);
  EXPECT_THROW(ExternalWrenchAtFrame(J, Eigen::VectorXd::Zero(6)), std::invalid_argument);
}

// At a pose where the joints cannot feel one moment (a row of J zero, J·Jᵀ
// singular) a little torque noise would come back unbounded from
// (J·Jᵀ)⁻¹·J·τ; damped, the force is still recovered to within the damping's
// bias and nothing blows up.
TEST(ExternalWrenchAtFrameTest, StaysBoundedWhereTheJointsCannotFeelAMoment) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  Jacobian J(6, 7);
  for (int c = 0; c < 7; ++c) {
    for (int r = 0; r < 3; ++r) J(r, c) = 0.3 * n(rng);
    for (int r = 3; r < 6; ++r) J(r, c) = n(rng);
  }
  J.row(5).setZero();
  Eigen::Matrix<double, 6, 1> w;
  w << 8.0, -4.0, 3.0, 0.2, -0.1, 0.0;
  Eigen::VectorXd tau = J.transpose() * w;
  for (int i = 0; i < 7; ++i) tau[i] += 0.05 * n(rng);
  const Eigen::Matrix<double, 6, 1> estimate = ExternalWrenchAtFrame(J, tau);
  ASSERT_TRUE(estimate.allFinite());
  EXPECT_LT((estimate.head<3>() - w.head<3>()).norm(), 0.1 * w.head<3>().norm());
  EXPECT_LT(std::abs(estimate[5]), 1.0);
  WrenchEstimateOptions no_arm;
  no_arm.moment_arm_m = 0.0;
  EXPECT_THROW(ExternalWrenchAtFrame(J, tau, no_arm), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::control
