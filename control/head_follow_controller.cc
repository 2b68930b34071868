#include "control/head_follow_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// Returning after a trip: the tracking loops see at most this error, and
// the plausibility allowance keeps this margin above the deviation.
constexpr double kReturnError_m = 0.005;
constexpr double kReturnError_rad = 0.035;

Pose6 ReturnMargin() {
  return (Pose6() << 0.01, 0.01, 0.01, 0.1, 0.1, 0.1).finished();
}

// The share of `command` that `achieved` realises: its component along the
// command over the command's length, in [0, 1] (0 for no command).
double ShareAlong(const Eigen::Vector3d& achieved, const Eigen::Vector3d& command) {
  const double c2 = command.squaredNorm();
  if (!(c2 > 0.0)) return 0.0;
  return std::clamp(achieved.dot(command) / c2, 0.0, 1.0);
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
  if (!(max_joint_accel_rad_s2 > 0.0)) {
    *why = "max_joint_accel_rad_s2 must be positive";
    return false;
  }
  if (!guard.IsValid(why)) return false;
  if (!(derivative_filter_N > 0.0) || !(midrange_gain_per_s >= 0.0) || init_samples < 1 ||
      median_window < 1 || !(sigma.array() > 0.0).all()) {
    *why = "need N > 0, midrange gain >= 0, init_samples >= 1, median_window >= 1, sigma > 0";
    return false;
  }
  if (!WithPeriod(kalman_position, h_s).IsValid(why)) return false;
  if (!WithPeriod(kalman_orientation, h_s).IsValid(why)) return false;
  if (!position_band.IsValid(why) || !orientation_band.IsValid(why)) return false;
  if (!head_fit.IsValid(why)) return false;
  if (!(max_inconsistent_s > 0.0)) {
    *why = "max_inconsistent_s must be > 0";
    return false;
  }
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
      saturated_(arm.num_joints()),
      supervisor_(options_.safety),
      guard_(options_.guard),
      approach_(options_.safety.approach_baseline_s > 0.0 ? options_.safety.approach_baseline_s
                                                          : 0.1),
      pd_position_(
          PdOptions(options_.position_pole_rad_s, options_.derivative_filter_N, 1.0, options_.h_s)),
      pd_orientation_(PdOptions(options_.orientation_pole_rad_s, options_.derivative_filter_N, 2.0,
                                options_.h_s)),
      position_band_(options_.position_band),
      orientation_band_(options_.orientation_band),
      estimator_(design, options_.head_shape, options_.head_fit) {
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
  dq_ref_last_.setZero(n);
  dq_stop_from_.setZero(n);
  b_.setZero(n);
  dq_guard_.setZero(n);
  guard_lower_.setZero(n);
  guard_upper_.setZero(n);
  allowance_ = options_.safety.max_deviation;
  init_buffer_.reserve(static_cast<size_t>(options_.init_samples));
  scratch_.resize(static_cast<size_t>(options_.init_samples));
}

void HeadFollowController::Start(const Eigen::VectorXd& q) {
  q_ref_ = q;
  dq_ref_.setZero();
  dq_ref_last_.setZero();
  xi_.setZero();
  u_.setZero();
  init_buffer_.clear();
  for (auto& m : medians_) m.Reset();
  pd_position_.Reset();
  pd_orientation_.Reset();
  position_band_.Reset();
  orientation_band_.Reset();
  mode_ = Mode::kInitialising;
}

void HeadFollowController::Step(const std::array<TofSample, 7>& tof, double now_s,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                const Eigen::Vector3d& external_force_N,
                                const Eigen::Vector3d& external_moment_Nm) {
  if (mode_ == Mode::kIdle) return;
  external_force_N_ = external_force_N;
  external_moment_Nm_ = external_moment_Nm;
  // The sensors are checked on every tick, tripped or not: the guard and
  // the resume conditions read the supervisor's sensor history, and the
  // head's approach is followed all along, so that it is known at a trip.
  // The chain at q, once per tick: Track, Stop and IntegrateAndSaturate
  // use its pose and Jacobian.
  sensor_fault_ = supervisor_.CheckSensors(tof, now_s);
  chain_.Jacobian(q, &chain_data_);
  for (int i = 0; i < 7; ++i) {
    const size_t k = static_cast<size_t>(i);
    const models::TofMount& sensor = design_.sensors[k];
    approach_.Update(i, tof[k].range_m, tof[k].stamp_s, supervisor_.sensor_valid(i),
                     chain_data_.X_WT * sensor.p_PS, chain_data_.X_WT.linear() * sensor.ray_P);
  }
  if (!supervisor_.tripped()) {
    SafetySupervisor::Fault fault = supervisor_.CheckContact(external_force_N.norm());
    if (fault == SafetySupervisor::Fault::kNone) fault = sensor_fault_;
    if (fault != SafetySupervisor::Fault::kNone) supervisor_.Trip(fault, now_s);
  }
  if (supervisor_.tripped()) {
    Stop(now_s, q, dq);
    if (mode_ != Mode::kStopping && mode_ != Mode::kInitialising) {
      // The resume conditions: besides the guard's own, no sensor fault
      // now and a reference to return to.
      const bool consistent = MeasurePose(tof, now_s);
      const bool ok = sensor_fault_ == SafetySupervisor::Fault::kNone && have_reference_ &&
                      consistent && measured_.allFinite();
      if (guard_.ReadyToResume(guard_inputs_, ok, options_.h_s)) Resume(q);
    }
    return;
  }
  // A new pose only when some sensor delivered a new sample: the sensors
  // deliver at ~13-50 Hz, the controller ticks at 250 Hz, and a held sample
  // must not be judged again by the median filter (an outlier held for more
  // than half its window would outvote the truth).
  bool fresh = false;
  for (size_t i = 0; i < 7; ++i) {
    fresh = fresh || tof[i].stamp_s != last_stamp_s_[i];
    last_stamp_s_[i] = tof[i].stamp_s;
  }
  fresh_ = fresh;
  sample_consistent_ = MeasurePose(tof, now_s);
  if (!sample_consistent_ && mode_ == Mode::kTracking &&
      now_s - inconsistent_since_s_ > options_.max_inconsistent_s) {
    supervisor_.Trip(SafetySupervisor::Fault::kInconsistentEstimate, now_s);
    Stop(now_s, q, dq);
    return;
  }
  if (mode_ == Mode::kInitialising) {
    Initialise(tof);
    return;
  }
  Track(now_s, q, dq);
}

void HeadFollowController::Initialise(const std::array<TofSample, 7>& /*tof*/) {
  // §3.3: the reference is the head's pose when the program starts, the
  // median of several measurements.
  if (!sample_consistent_) return;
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
  have_reference_ = true;
  mode_ = Mode::kTracking;
}

void HeadFollowController::Resume(const Eigen::VectorXd& q) {
  // Track again from rest at q towards the reference taken at the start:
  // the filters restart at the head's measured pose (the old history
  // belongs to before the trip), the loops at zero.
  supervisor_.Rearm();
  q_ref_ = q;
  dq_ref_.setZero();
  dq_ref_last_.setZero();
  xi_.setZero();
  u_.setZero();
  for (auto& m : medians_) m.Reset();
  pd_position_.Reset();
  pd_orientation_.Reset();
  position_band_.Reset();
  orientation_band_.Reset();
  for (int a = 0; a < 6; ++a) kalman_[static_cast<size_t>(a)].Reset(measured_[a], 0.0);
  estimate_ = measured_;
  // The guard may have left the head farther from the reference than the
  // plausibility check allows: the allowance starts above the deviation
  // now and ratchets down to max_deviation as the platform returns.
  allowance_ = options_.safety.max_deviation.cwiseMax(
      (measured_ - reference_).cwiseAbs() + ReturnMargin());
  ++resumes_;
  mode_ = Mode::kTracking;
}

void HeadFollowController::Track(double now_s, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& dq) {
  const double h = options_.h_s;
  const Eigen::Matrix3d R_BP = chain_data_.X_WT.linear();
  // Measured platform velocity: J·q̇ (eq. 2.32) in the base frame, rotated
  // into the platform frame with R_0^7 = (R_7^0)ᵀ (§3.3).
  xi_measured_.noalias() = chain_data_.J_WT * dq;
  Eigen::Matrix<double, 6, 1> velocity_P;
  // The loops move the rotation centre C (xi_ holds its velocity and the
  // angular velocity): the observer gets the platform's velocity at C,
  // v_C = v_P − ω × (P − C).
  const Eigen::Vector3d r_CP = R_BP * (-options_.rotation_center_P);
  velocity_P.head<3>() =
      R_BP.transpose() * (xi_measured_.head<3>() - xi_measured_.tail<3>().cross(r_CP));
  velocity_P.tail<3>() = R_BP.transpose() * xi_measured_.tail<3>();
  const SafetySupervisor::Fault motion = supervisor_.CheckMotion(xi_measured_.head<3>(), now_s);
  if (motion != SafetySupervisor::Fault::kNone) {
    supervisor_.Trip(motion, now_s);
    Stop(now_s, q, dq);
    return;
  }

  for (int a = 0; a < 6; ++a) {
    const size_t i = static_cast<size_t>(a);
    // A held pose keeps the verdict it got when it was new.
    if (fresh_ && !sample_consistent_) {
      accepted_[i] = false;  // no pose explains it: the observer predicts
    } else if (fresh_ && options_.median_enabled) {
      accepted_[i] = medians_[i].Push(measured_[a]);
      ++tested_samples_;
      if (!accepted_[i]) ++rejected_samples_;
    } else if (!options_.median_enabled) {
      accepted_[i] = true;
    }
    estimate_[a] = kalman_[i].pose();
  }
  allowance_ = options_.safety.max_deviation.cwiseMax(
      allowance_.cwiseMin((estimate_ - reference_).cwiseAbs() + ReturnMargin()));
  const SafetySupervisor::Fault fault =
      supervisor_.CheckEstimate(estimate_, reference_, allowance_);
  if (fault != SafetySupervisor::Fault::kNone) {
    supervisor_.Trip(fault, now_s);
    Stop(now_s, q, dq);
    return;
  }

  // PD on acceleration (position) and on log(q·q̄_r) (orientation), P frame.
  Eigen::Vector3d e_position = estimate_.head<3>() - reference_.head<3>();
  Eigen::Vector3d e_orientation =
      QuaternionLogError(QuaternionFromAngles(estimate_.tail<3>()), q_reference_);
  // Returning after a trip (the allowance still above max_deviation): the
  // error the loops see is bounded, so the platform comes back slowly
  // (≈ c·e/2: 5 mm/s for position) instead of lunging at the head.
  if ((allowance_.array() > options_.safety.max_deviation.array()).any()) {
    if (e_position.norm() > kReturnError_m) e_position *= kReturnError_m / e_position.norm();
    if (e_orientation.norm() > kReturnError_rad)
      e_orientation *= kReturnError_rad / e_orientation.norm();
  }
  // Inside a tolerance band the loop holds: its velocity command is damped
  // to rest (at the loop's own rate 2c) and its PD restarts when it tracks
  // again (no derivative kick from the errors it ignored).
  const Eigen::Vector3d xi_lin_P = R_BP.transpose() * xi_.head<3>();
  const Eigen::Vector3d xi_rot_P = R_BP.transpose() * xi_.tail<3>();
  if (position_band_.Hold(e_position.norm())) {
    u_.head<3>() = -2.0 * options_.position_pole_rad_s * xi_lin_P;
    pd_position_.Reset();
  } else {
    u_.head<3>() = pd_position_.Update(e_position);
  }
  // The quaternion log is half the rotation angle; the band is on the angle.
  if (orientation_band_.Hold(2.0 * e_orientation.norm())) {
    u_.tail<3>() = -2.0 * options_.orientation_pole_rad_s * xi_rot_P;
    pd_orientation_.Reset();
  } else {
    u_.tail<3>() = pd_orientation_.Update(e_orientation);
  }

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
  // The platform turns about C: its velocity at P is v_C + ω × (P − C).
  Eigen::Matrix<double, 6, 1> xi_P = xi_;
  xi_P.head<3>() += xi_.tail<3>().cross(r_CP);
  resolver_.Solve(xi_P, b_, &dq_ref_);
  IntegrateAndSaturate();
}

bool HeadFollowController::MeasurePose(const std::array<TofSample, 7>& tof, double now_s) {
  for (size_t i = 0; i < 7; ++i) ranges_[i] = tof[i].range_m;
  if (!options_.fit_head_shape) {
    measured_ = PoseFromRanges(design_, ranges_);
    return true;
  }
  // One fit per new sample (the tracking and the tripped paths both ask on
  // every tick).
  bool fresh = false;
  for (size_t i = 0; i < 7; ++i) {
    if (tof[i].stamp_s == fit_stamp_s_[i]) continue;
    fresh = true;
    previous_stamp_s_[i] = fit_stamp_s_[i];
    fit_stamp_s_[i] = tof[i].stamp_s;
  }
  if (!fresh) return fit_.consistent;
  std::array<bool, 7> valid{};
  for (size_t i = 0; i < 7; ++i) valid[i] = tof[i].status == TofSample::Status::kOk;
  fit_ = estimator_.Fit(ranges_, valid);
  std::array<bool, 7> held{};
  if (!fit_.consistent) HoldOneOutlier(valid, &held);
  if (fit_.consistent) {
    estimator_.Accept(fit_);
    for (size_t i = 0; i < 7; ++i) {
      good_range_m_[i] = ranges_[i];
      if (!held[i]) good_stamp_s_[i] = fit_stamp_s_[i];
    }
  } else {
    if (inconsistent_since_s_ < 0.0) inconsistent_since_s_ = now_s;
    ++inconsistent_total_;
    return false;
  }
  inconsistent_since_s_ = -1.0;
  // The fit's angles always (less noisy than the pairs' formulas: all seven
  // ranges inform them). Its position couples the extrusion sensor's z with
  // the pitch noise (2.2 mm against the formulas' 0.75 mm per sample), so
  // near the reference, where the formulas are exact to first order, the
  // position is theirs, blended into the fit's between 4° and 8° of
  // estimated orientation error, where the formulas' errors grow.
  const Pose6 flat = PoseFromRanges(design_, ranges_);
  if (!options_.use_fitted_pose) {
    measured_ = flat;
    return true;
  }
  constexpr double kBlendFrom = 4.0 * 3.14159265358979323846 / 180.0;
  constexpr double kBlendTo = 2.0 * kBlendFrom;
  const double off = have_reference_ ? (estimate_ - reference_).tail<3>().cwiseAbs().maxCoeff() : 0.0;
  const double w = std::clamp((off - kBlendFrom) / (kBlendTo - kBlendFrom), 0.0, 1.0);
  measured_.head<3>() = (1.0 - w) * flat.head<3>() + w * fit_.pose.head<3>();
  measured_.tail<3>() = fit_.pose.tail<3>();
  return true;
}

void HeadFollowController::HoldOneOutlier(const std::array<bool, 7>& valid,
                                          std::array<bool, 7>* held) {
  // A sample no pose explains is most often one sensor's outlier (ST's
  // gross errors), held until that sensor's next sample while the others
  // update. If putting back one sensor's preceding sample — the one the last
  // consistent fit used, and only that one, never an older one — explains
  // the rest, the new sample of that sensor is the outlier.
  double best_rms = std::numeric_limits<double>::infinity();
  int best = -1;
  HeadFit best_fit;
  for (size_t i = 0; i < 7; ++i) {
    if (!valid[i] || fit_stamp_s_[i] == good_stamp_s_[i] ||
        good_stamp_s_[i] != previous_stamp_s_[i])
      continue;
    std::array<double, 7> r = ranges_;
    r[i] = good_range_m_[i];
    const HeadFit f = estimator_.Fit(r, valid);
    if (f.consistent && f.residual_rms_m < best_rms) {
      best_rms = f.residual_rms_m;
      best = static_cast<int>(i);
      best_fit = f;
    }
  }
  if (best < 0) return;
  const size_t b = static_cast<size_t>(best);
  ranges_[b] = good_range_m_[b];
  (*held)[b] = true;
  fit_ = best_fit;
  ++held_samples_;
}

double BrakingSpeed(double room_rad, double accel_rad_s2, double h_s) {
  // A reference slowing by a·h per tick from v covers h·(v + (v − a·h) +
  // …) ≈ v²/(2a) + v·h/2 before it stops, so v ≤ a·h·(√(1/4 + 2·room/(a·h²))
  // − 1/2) stops inside `room`; one more half tick off (− 1 instead of
  // − 1/2) lets a reference that follows the envelope tick by tick slow by
  // at most a·h per tick (the continuous √(2·a·room), clamped, needs more
  // near the limit: 0.094 rad/s to 0 in one tick before). Within the last
  // tick v ≤ room/h, so the reference lands on the limit, never past it.
  if (!(room_rad > 0.0)) return 0.0;
  const double ah = accel_rad_s2 * h_s;
  const double v = ah * (std::sqrt(0.25 + 2.0 * room_rad / (ah * h_s)) - 1.0);
  return std::clamp(v, 0.0, room_rad / h_s);
}

void HeadFollowController::IntegrateAndSaturate() {
  const int n = arm_.num_joints();
  const double h = options_.h_s;
  const double a = options_.max_joint_accel_rad_s2;
  // Joint speed limits: scale the whole vector so the direction is kept.
  double scale = 1.0;
  for (int i = 0; i < n; ++i) {
    scale = std::max(scale, std::abs(dq_ref_[i]) / arm_.dq_max_rad_s[i]);
  }
  bool clipped = scale > 1.0;
  if (scale > 1.0) dq_ref_ /= scale;
  // Bounded change, again keeping the direction of the change.
  double over = 1.0;
  for (int i = 0; i < n; ++i) over = std::max(over, std::abs(dq_ref_[i] - dq_ref_last_[i]) / (a * h));
  if (over > 1.0) {
    dq_ref_ = dq_ref_last_ + (dq_ref_ - dq_ref_last_) / over;
    clipped = true;
  }
  // Table 3.2: the internal controller shuts down on a reference outside the
  // allowed range, so the reference brakes before a limit (the speed from
  // which it can still stop at a) and is saturated at it.
  bool hit = false;
  for (int i = 0; i < n; ++i) {
    const double up = BrakingSpeed(arm_.q_max_rad[i] - q_ref_[i], a, h);
    const double down = BrakingSpeed(q_ref_[i] - arm_.q_min_rad[i], a, h);
    if (dq_ref_[i] > up || dq_ref_[i] < -down) {
      dq_ref_[i] = std::clamp(dq_ref_[i], -down, up);
      clipped = true;
    }
    const double next = q_ref_[i] + h * dq_ref_[i];
    if (next > arm_.q_max_rad[i] || next < arm_.q_min_rad[i]) {
      q_ref_[i] = std::clamp(next, arm_.q_min_rad[i], arm_.q_max_rad[i]);
      dq_ref_[i] = 0.0;
      hit = true;
    } else {
      q_ref_[i] = next;
    }
  }
  if (hit) ++joint_limit_hits_;
  dq_ref_last_ = dq_ref_;
  // Anti-windup: the velocity integrator keeps only what the arm can do of
  // what the loops asked for. The arm's velocity J·q̇_ref is projected onto
  // the command, linear and angular parts each: taking it whole would turn
  // a bounded or braked joint into a velocity the loops never asked for,
  // and the integrator would hold it (near a singular pose the rate limit
  // bent a 20° nod's command into 120 mm/s sideways).
  if (hit || clipped) {
    xi_achieved_.noalias() = chain_data_.J_WT * dq_ref_;
    xi_.head<3>() *= ShareAlong(xi_achieved_.head<3>(), xi_.head<3>());
    xi_.tail<3>() *= ShareAlong(xi_achieved_.tail<3>(), xi_.tail<3>());
  }
}

void HeadFollowController::Stop(double now_s, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
  if (mode_ == Mode::kInitialising || mode_ == Mode::kTracking) {
    // Stop from where the arm is, at the speed it has: restarting from the
    // reference would let the internal controller catch up its tracking lag
    // after the ramp (a second motion); the measured state needs none.
    q_ref_ = q;
    dq_stop_from_ = dq;
    guard_.Begin(chain_data_.X_WT.translation());
  }
  const bool ramping = supervisor_.StopScale(now_s) > 0.0;
  // A stop-type fault first ramps down, then guards; contact and approach
  // guard at once (the head is known to be coming).
  const bool guard_now =
      supervisor_.reaction() == SafetySupervisor::Reaction::kRetreat || !ramping;
  dq_ref_ = supervisor_.StopScale(now_s) * dq_stop_from_;
  FillGuardInputs();
  Eigen::Matrix<double, 6, 1> xi = Eigen::Matrix<double, 6, 1>::Zero();
  if (guard_now) {
    xi.head<3>() = guard_.Step(guard_inputs_, options_.h_s);
    xi.tail<3>() = guard_.angular_velocity();
  }
  const Eigen::Vector3d v = xi.head<3>();
  dq_guard_.setZero();
  if (xi.squaredNorm() > 0.0) {
    // The guard's share of each joint's bounds (speed, braking before the
    // limit, the limit itself) is what the stop ramp leaves of them; a joint
    // at its limit is then left out and the others carry the retreat.
    const double a = options_.max_joint_accel_rad_s2;
    for (int i = 0; i < arm_.num_joints(); ++i) {
      const double up =
          std::min(arm_.dq_max_rad_s[i], BrakingSpeed(arm_.q_max_rad[i] - q_ref_[i], a, options_.h_s));
      const double down =
          std::min(arm_.dq_max_rad_s[i], BrakingSpeed(q_ref_[i] - arm_.q_min_rad[i], a, options_.h_s));
      guard_upper_[i] = std::max(0.0, up - dq_ref_[i]);
      guard_lower_[i] = std::min(0.0, -down - dq_ref_[i]);
    }
    saturated_.Solve(chain_data_.J_WT, v, xi.tail<3>(), guard_lower_, guard_upper_, &dq_guard_);
    dq_ref_ += dq_guard_;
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
  // Below 1 mm/s the guard counts as standing (its bounded deceleration
  // leaves a residue that would otherwise keep it "retreating").
  constexpr double kStandingSpeed_m_s = 1e-3;
  if (ramping && !guard_now) {
    mode_ = Mode::kStopping;
  } else if (v.norm() > kStandingSpeed_m_s || guard_.angular_velocity().norm() > 1e-3 ||
             ramping) {
    mode_ = Mode::kRetreating;
  } else {
    mode_ = Mode::kStopped;
  }
}

void HeadFollowController::FillGuardInputs() {
  // chain_data_ holds the chain at the measured q (Step computed it).
  const Eigen::Matrix3d R_BP = chain_data_.X_WT.linear();
  for (int i = 0; i < 7; ++i) {
    const size_t k = static_cast<size_t>(i);
    guard_inputs_.valid[k] = supervisor_.sensor_valid(i);
    guard_inputs_.range_m[k] = supervisor_.median_range_m(i);
    guard_inputs_.ray[k] = R_BP * design_.sensors[k].ray_P;
    guard_inputs_.closing_m_s[k] = approach_.closing_m_s(i);
    guard_inputs_.weight[k] = options_.safety.partner[k] >= 0 ? 0.5 : 1.0;
  }
  guard_inputs_.external_force_N = external_force_N_;
  guard_inputs_.external_moment_Nm = external_moment_Nm_;
  guard_inputs_.position_m = chain_data_.X_WT.translation();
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
    case HeadFollowController::Mode::kRetreating:
      return "retreating";
  }
  return "unknown";
}

}  // namespace testbed::control
