#include "control/head_follow_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/quaternion_error.h"

namespace testbed::control {
namespace {

AxisKalman::Options WithPeriod(AxisKalman::Options o, double h) {
  o.h_s = h;
  return o;
}

DiscretePd3::Options PdOptions(double pole, double N, double factor, double h) {
  DiscretePd3::Options o;
  o.gains = PolePlacementGains(pole, N, factor);
  o.h_s = h;
  return o;
}

}  // namespace

bool HeadFollowController::Options::IsValid(std::string* why) const {
  if (!(h_s > 0.0)) {
    *why = "h_s must be positive";
    return false;
  }
  if (!(position_pole_rad_s > 0.0) || !(orientation_pole_rad_s > 0.0)) {
    *why = "pole magnitudes must be positive";
    return false;
  }
  if (!(derivative_filter_N > 0.0) || !(midrange_gain_per_s >= 0.0) || init_samples < 1 ||
      median_window < 1 || !(sigma.array() > 0.0).all()) {
    *why = "need N > 0, midrange gain >= 0, init_samples >= 1, median_window >= 1, sigma > 0";
    return false;
  }
  if (!WithPeriod(kalman_position, h_s).IsValid(why)) return false;
  if (!WithPeriod(kalman_orientation, h_s).IsValid(why)) return false;
  return safety.IsValid(why);
}

HeadFollowController::HeadFollowController(const models::RobotDescription& arm,
                                           const models::CameraPlatformDesign& design,
                                           Options options)
    : arm_(arm),
      design_(design),
      options_([&] {
        std::string why;
        if (!options.IsValid(&why)) throw std::invalid_argument("HeadFollowController: " + why);
        return options;
      }()),
      chain_(arm.chain),
      resolver_(arm.num_joints()),
      supervisor_(options_.safety),
      pd_position_(
          PdOptions(options_.position_pole_rad_s, options_.derivative_filter_N, 1.0, options_.h_s)),
      pd_orientation_(PdOptions(options_.orientation_pole_rad_s, options_.derivative_filter_N, 2.0,
                                options_.h_s)) {
  if (options_.midrange_joint < 0 || options_.midrange_joint >= arm.num_joints()) {
    throw std::invalid_argument("HeadFollowController: midrange_joint out of range");
  }
  chain_.set_tool(arm.chain.X_NT() * design.X_FP);
  chain_data_ = chain_.MakeData();
  for (int i = 0; i < 6; ++i) {
    MovingMedianRejector::Options m;
    m.window = options_.median_window;
    m.k_sigma = options_.median_k_sigma;
    m.sigma = options_.sigma[i];
    medians_.emplace_back(m);
    kalman_.emplace_back(
        WithPeriod(i < 3 ? options_.kalman_position : options_.kalman_orientation, options_.h_s));
  }
  const int n = arm.num_joints();
  q_ref_.setZero(n);
  dq_ref_.setZero(n);
  dq_stop_from_.setZero(n);
  b_.setZero(n);
  dq_retreat_.setZero(n);
  init_buffer_.reserve(static_cast<size_t>(options_.init_samples));
  scratch_.resize(static_cast<size_t>(options_.init_samples));
}

void HeadFollowController::Start(const Eigen::VectorXd& q) {
  q_ref_ = q;
  dq_ref_.setZero();
  xi_.setZero();
  u_.setZero();
  init_buffer_.clear();
  for (auto& m : medians_) m.Reset();
  pd_position_.Reset();
  pd_orientation_.Reset();
  mode_ = Mode::kInitialising;
}

void HeadFollowController::Step(const std::array<TofSample, 7>& tof, double now_s,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                double external_force_N) {
  if (mode_ == Mode::kIdle) return;
  if (mode_ == Mode::kInitialising || mode_ == Mode::kTracking) {
    SafetySupervisor::Fault fault = supervisor_.CheckContact(external_force_N);
    if (fault == SafetySupervisor::Fault::kNone) fault = supervisor_.CheckSensors(tof, now_s);
    if (fault != SafetySupervisor::Fault::kNone) supervisor_.Trip(fault, now_s);
  }
  if (supervisor_.tripped()) {
    Stop(now_s, q, dq);
    return;
  }
  // A new pose only when some sensor delivered a new sample: the sensors
  // deliver at ~13-50 Hz, the controller ticks at 250 Hz, and a held sample
  // must not be judged again by the median filter (an outlier held for more
  // than half its window would outvote the truth).
  bool fresh = false;
  for (size_t i = 0; i < 7; ++i) {
    ranges_[i] = tof[i].range_m;
    fresh = fresh || tof[i].stamp_s != last_stamp_s_[i];
    last_stamp_s_[i] = tof[i].stamp_s;
  }
  measured_ = PoseFromRanges(design_, ranges_);
  fresh_ = fresh;
  if (mode_ == Mode::kInitialising) {
    Initialise(tof);
    return;
  }
  Track(now_s, q, dq);
}

void HeadFollowController::Initialise(const std::array<TofSample, 7>& /*tof*/) {
  // §3.3: the reference is the head's pose when the program starts, the
  // median of several measurements.
  init_buffer_.push_back(measured_);
  accepted_.fill(true);
  if (static_cast<int>(init_buffer_.size()) < options_.init_samples) return;
  for (int a = 0; a < 6; ++a) {
    for (size_t k = 0; k < init_buffer_.size(); ++k) scratch_[k] = init_buffer_[k][a];
    const auto mid = scratch_.begin() + static_cast<long>(scratch_.size() / 2);
    std::nth_element(scratch_.begin(), mid, scratch_.end());
    reference_[a] = *mid;
  }
  q_reference_ = QuaternionFromAngles(reference_.tail<3>());
  for (int a = 0; a < 6; ++a) kalman_[static_cast<size_t>(a)].Reset(reference_[a], 0.0);
  estimate_ = reference_;
  mode_ = Mode::kTracking;
}

void HeadFollowController::Track(double now_s, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& dq) {
  const double h = options_.h_s;
  chain_.Jacobian(q, &chain_data_);
  const Eigen::Matrix3d R_BP = chain_data_.X_WT.linear();
  // Measured platform velocity: J·q̇ (eq. 2.32) in the base frame, rotated
  // into the platform frame with R_0^7 = (R_7^0)ᵀ (§3.3).
  xi_measured_.noalias() = chain_data_.J_WT * dq;
  Eigen::Matrix<double, 6, 1> velocity_P;
  velocity_P.head<3>() = R_BP.transpose() * xi_measured_.head<3>();
  velocity_P.tail<3>() = R_BP.transpose() * xi_measured_.tail<3>();

  for (int a = 0; a < 6; ++a) {
    const size_t i = static_cast<size_t>(a);
    // A held pose keeps the verdict it got when it was new.
    if (fresh_ && options_.median_enabled) {
      accepted_[i] = medians_[i].Push(measured_[a]);
      ++tested_samples_;
      if (!accepted_[i]) ++rejected_samples_;
    } else if (!options_.median_enabled) {
      accepted_[i] = true;
    }
    estimate_[a] = kalman_[i].pose();
  }
  const SafetySupervisor::Fault fault = supervisor_.CheckEstimate(estimate_, reference_);
  if (fault != SafetySupervisor::Fault::kNone) {
    supervisor_.Trip(fault, now_s);
    Stop(now_s, q, dq);
    return;
  }

  // PD on acceleration (position) and on log(q·q̄_r) (orientation), P frame.
  const Eigen::Vector3d e_position = estimate_.head<3>() - reference_.head<3>();
  const Eigen::Vector3d e_orientation =
      QuaternionLogError(QuaternionFromAngles(estimate_.tail<3>()), q_reference_);
  u_.head<3>() = pd_position_.Update(e_position);
  u_.tail<3>() = pd_orientation_.Update(e_orientation);

  // Observer step x̂_{k+1} from x_k and u_k (eq. 2.22).
  for (int a = 0; a < 6; ++a) {
    const size_t i = static_cast<size_t>(a);
    kalman_[i].Update(measured_[a], accepted_[i], velocity_P[a], u_[a]);
  }

  // Integrate the acceleration to the Cartesian velocity (base frame).
  xi_.head<3>() += h * (R_BP * u_.head<3>());
  xi_.tail<3>() += h * (R_BP * u_.tail<3>());

  if (!resolver_.Compute(chain_data_.J_WT)) {
    supervisor_.Trip(SafetySupervisor::Fault::kSingularJacobian, now_s);
    Stop(now_s, q, dq);
    return;
  }
  // Mid-ranging: a P controller on ABB joint 7, projected onto the null space.
  b_.setZero();
  const int m = options_.midrange_joint;
  b_[m] = options_.midrange_gain_per_s * (options_.midrange_reference_rad - q[m]);
  resolver_.Solve(xi_, b_, &dq_ref_);
  IntegrateAndSaturate();
}

void HeadFollowController::IntegrateAndSaturate() {
  const int n = arm_.num_joints();
  // Joint speed limits: scale the whole vector so the direction is kept.
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    scale = std::max(scale, std::abs(dq_ref_[i]) / arm_.dq_max_rad_s[i]);
  }
  bool clipped = scale > 1.0;
  if (scale > 1.0) dq_ref_ /= scale;
  // Table 3.2: the internal controller shuts down on a reference outside the
  // allowed range, so the reference is saturated before it is sent.
  bool hit = false;
  for (int i = 0; i < n; ++i) {
    const double next = q_ref_[i] + options_.h_s * dq_ref_[i];
    if (next > arm_.q_max_rad[i] || next < arm_.q_min_rad[i]) {
      q_ref_[i] = std::clamp(next, arm_.q_min_rad[i], arm_.q_max_rad[i]);
      dq_ref_[i] = 0.0;
      hit = true;
    } else {
      q_ref_[i] = next;
    }
  }
  if (hit) ++joint_limit_hits_;
  // Anti-windup: the velocity integrator keeps only what the arm can do.
  if (hit || clipped) xi_.noalias() = chain_data_.J_WT * dq_ref_;
}

void HeadFollowController::Stop(double now_s, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  if (mode_ != Mode::kStopping && mode_ != Mode::kStopped) {
    // Stop from where the arm is, at the speed it has: restarting from the
    // reference would let the internal controller catch up its tracking lag
    // after the ramp (a second motion); the measured state needs none.
    q_ref_ = q;
    dq_stop_from_ = dq;
    mode_ = Mode::kStopping;
    // Retreat: away from the head, against the ray of the closest sensor.
    retreat_direction_P_ =
        -design_.sensors[static_cast<size_t>(supervisor_.closest_sensor())].ray_P;
  }
  const double scale = supervisor_.StopScale(now_s);
  dq_ref_ = scale * dq_stop_from_;
  bool retreating = false;
  if (supervisor_.reaction() == SafetySupervisor::Reaction::kRetreat) {
    RetreatVelocity(now_s, q);
    dq_ref_ += dq_retreat_;
    retreating = dq_retreat_.squaredNorm() > 0.0;
  }
  // Joint speed limits: scale the whole vector so the direction is kept.
  double over = 1.0;
  for (int i = 0; i < arm_.num_joints(); ++i) {
    over = std::max(over, std::abs(dq_ref_[i]) / arm_.dq_max_rad_s[i]);
  }
  dq_ref_ /= over;
  for (int i = 0; i < arm_.num_joints(); ++i) {
    q_ref_[i] =
        std::clamp(q_ref_[i] + options_.h_s * dq_ref_[i], arm_.q_min_rad[i], arm_.q_max_rad[i]);
  }
  if (scale == 0.0 && !retreating) {
    dq_ref_.setZero();
    mode_ = Mode::kStopped;
  }
}

void HeadFollowController::RetreatVelocity(double now_s, const Eigen::VectorXd& q) {
  // A smooth bump v(t) = V·(1 − cos(2πt/T))/2 over T = 2·d/V: it starts and
  // ends at rest with continuous acceleration and covers exactly d.
  constexpr double kPi = 3.14159265358979323846;
  const SafetySupervisor::Options& s = options_.safety;
  const double T = 2.0 * s.retreat_distance_m / s.retreat_speed_m_s;
  const double t = now_s - supervisor_.trip_time_s();
  dq_retreat_.setZero();
  if (t < 0.0 || t >= T) return;
  const double v = s.retreat_speed_m_s * 0.5 * (1.0 - std::cos(2.0 * kPi * t / T));
  chain_.Jacobian(q, &chain_data_);
  if (!resolver_.Compute(chain_data_.J_WT)) return;  // singular: stop only
  Eigen::Matrix<double, 6, 1> xi = Eigen::Matrix<double, 6, 1>::Zero();
  xi.head<3>() = v * (chain_data_.X_WT.linear() * retreat_direction_P_);
  b_.setZero();
  resolver_.Solve(xi, b_, &dq_retreat_);
}

const char* ModeName(HeadFollowController::Mode mode) {
  switch (mode) {
    case HeadFollowController::Mode::kIdle:
      return "idle";
    case HeadFollowController::Mode::kInitialising:
      return "initialising";
    case HeadFollowController::Mode::kTracking:
      return "tracking";
    case HeadFollowController::Mode::kStopping:
      return "stopping";
    case HeadFollowController::Mode::kStopped:
      return "stopped";
  }
  return "unknown";
}

}  // namespace testbed::control
