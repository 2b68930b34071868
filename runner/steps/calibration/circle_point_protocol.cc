#include "runner/steps/calibration/circle_point_protocol.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "calib/circle_point.h"
#include "control/joint_trajectory.h"
#include "runner/run/run_context.h"
#include "runner/steps/calibration/candidate_poses.h"
#include "runner/steps/calibration/measurement_frames.h"
#include "runner/steps/calibration/pose_tour.h"
#include "runner/world/laser_tracker_sensor.h"
#include "sim/laser_tracker.h"

namespace testbed::runner {

int MeasuredCirclePoint::lost() const {
  return std::accumulate(lost_per_joint.begin(), lost_per_joint.end(), 0);
}

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// What a rendered run shows: the tracker's beam while the robot settles for
// a reading, and the reading's number and residual against the nominal
// model (once the base nests have registered it in the tracker frame).
struct ReadingFrames {
  MeasurementFrames* frames;
  std::optional<models::KinematicChain> nominal_M;
  Eigen::Vector3d target_nominal_F = Eigen::Vector3d::Zero();

  void Show(const std::string& what, int index, int total, const Eigen::VectorXd& q,
            const sim::TrackerReading* reading) const {
    if (!frames->on()) return;
    double residual_mm = -1.0;
    if (reading != nullptr && reading->ok() && nominal_M) {
      residual_mm = 1e3 * (calib::ModelPoints(*nominal_M, {q}, target_nominal_F).front() -
                           reading->Cartesian())
                              .norm();
    }
    frames->SetStatus(PoseStatus(what, index, total, residual_mm));
  }
};

class Protocol {
 public:
  Protocol(const CirclePointConfig& c, const std::string& step, RunContext& context)
      : c_(c),
        step_(step),
        context_(context),
        world_(context.world()),
        robot_(world_.Robot(c.robot)),
        d_(context.scenario().Robot(c.robot)),
        sensor_(FindTrackerSensor(context, c.tracker)),
        tracker_(*sensor_.tracker) {}

  MeasuredCirclePoint Run(const Eigen::Vector3d& target_nominal_F);

 private:
  void MoveTo(const Eigen::VectorXd& q, double fraction, MeasurementFrames* frames = nullptr,
              const std::vector<int>& beam_sites = {});
  void MeasureNests(MeasuredCirclePoint& out, ReadingFrames& shown);
  // Runs `sweeps` (`runs` times each), reporting progress from
  // `progress_from` to `progress_to`; the true positions go to `true_W`
  // (per sweep) and the lost readings to `lost_per_joint` when given.
  std::vector<calib::JointSweep> MeasureSweeps(const std::vector<SweepSpec>& sweeps, int runs,
                                               double progress_from, double progress_to,
                                               const ReadingFrames& shown, int* total,
                                               std::vector<int>* lost_per_joint,
                                               std::vector<std::vector<Eigen::Vector3d>>* true_W);
  calib::PosePoints MeasurePoseSet(const std::optional<PoseSetSpec>& spec, const std::string& key,
                                   const std::string& stream, const ReadingFrames& shown,
                                   std::vector<Eigen::Vector3d>* true_W);
  Eigen::Vector3d SiteW(int site) const {
    return Eigen::Map<const Eigen::Vector3d>(world_.data()->site_xpos + 3 * site);
  }

  const CirclePointConfig& c_;
  const std::string& step_;
  RunContext& context_;
  sim::World& world_;
  const sim::RobotBinding& robot_;
  const models::RobotDescription& d_;
  const TrackerSensor& sensor_;
  sim::LaserTracker& tracker_;
  int target_ = -1;
};

// Moves the servo's reference to `q` in a quintic at `fraction` of the
// robot's speed limits, then holds it for settle_s. With `frames` on and
// `beam_sites` given, the tracker's beam follows those sites while the
// robot settles (a reading is taken at the end).
void Protocol::MoveTo(const Eigen::VectorXd& q, double fraction, MeasurementFrames* frames,
                      const std::vector<int>& beam_sites) {
  RobotServo& servo = context_.Servo(c_.robot);
  const Eigen::VectorXd q0 = servo.reference().q;
  double duration = 0.05;
  for (int i = 0; i < q.size(); ++i) {
    duration = std::max(duration, 1.875 * std::abs(q[i] - q0[i]) / (fraction * d_.dq_max_rad_s[i]));
  }
  const control::QuinticWaypointTrajectory trajectory({q0, q}, {duration});
  const long steps = std::lround((duration + c_.settle_s) / world_.timestep_s());
  const long settle_from = std::lround(duration / world_.timestep_s());
  const bool beam = frames != nullptr && frames->on() && !beam_sites.empty();
  if (frames != nullptr) frames->HideBeams();
  const double t0 = world_.time_s();
  for (long k = 0; k < steps; ++k) {
    trajectory.Sample(world_.time_s() - t0, &servo.reference());
    if (beam && k >= settle_from) frames->AimAt(beam_sites);
    context_.StepPhysics(true);
  }
  servo.reference().q = q;
  servo.reference().dq.setZero();
  servo.reference().ddq.setZero();
}

// The target seated in each base nest, read nest_readings times (the beam
// shown on every nest while the robot settles at home).
void Protocol::MeasureNests(MeasuredCirclePoint& out, ReadingFrames& shown) {
  std::vector<int> nest_ids;
  for (const std::string& site_name : c_.nest_sites) {
    const int id = mj_name2id(world_.model(), mjOBJ_SITE, site_name.c_str());
    if (id >= 0) nest_ids.push_back(id);  // a missing one is reported below
  }
  shown.frames->SetStatus(PoseStatus("base nests:", static_cast<int>(nest_ids.size()),
                                     static_cast<int>(c_.nest_sites.size()), -1.0));
  MoveTo(d_.q_home_rad, c_.transfer_speed_fraction, shown.frames, nest_ids);
  shown.frames->HideBeams();
  std::vector<Eigen::Vector3d> nests_M;
  for (const std::string& site_name : c_.nest_sites) {
    const int site = mj_name2id(world_.model(), mjOBJ_SITE, site_name.c_str());
    if (site < 0) throw std::runtime_error("the model has no base nest site '" + site_name + "'");
    std::vector<Eigen::Vector3d> readings;
    world_.Forward();
    for (int k = 0; k < c_.nest_readings; ++k) {
      const sim::TrackerReading reading = tracker_.Measure(world_, site);
      if (reading.ok()) readings.push_back(reading.Cartesian());
    }
    if (readings.empty()) {
      throw std::runtime_error(
          "base nest '" + site_name +
          "' gave no tracker reading (line of sight blocked or out of range): move the tracker");
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : readings) sum += p;
    nests_M.push_back(sum / static_cast<double>(readings.size()));
    out.readings.nests.push_back(std::move(readings));
    out.nests_true_W.push_back(SiteW(site));
  }
  if (shown.frames->on()) {
    shown.nominal_M = d_.chain;
    shown.nominal_M->set_base(calib::FitFrameFromPoints(c_.nest_nominal_B, nests_M));
  }
}

std::vector<calib::JointSweep> Protocol::MeasureSweeps(
    const std::vector<SweepSpec>& sweeps, int runs, double progress_from, double progress_to,
    const ReadingFrames& shown, int* total, std::vector<int>* lost_per_joint,
    std::vector<std::vector<Eigen::Vector3d>>* true_W) {
  Eigen::VectorXd q(robot_.num_joints()), dq(robot_.num_joints());
  std::vector<calib::JointSweep> out;
  for (const SweepSpec& sw : sweeps) {
    calib::JointSweep sweep;
    sweep.joint = sw.joint;
    std::vector<Eigen::Vector3d> sweep_true_W;
    Eigen::VectorXd target_q = sw.hold_rad;
    for (int run = 0; run < runs; ++run) {
      for (int k = 0; k < sw.points; ++k) {
        // Seed Table 2: angle step = range / points, starting at the start angle.
        target_q[sw.joint] = sw.start_rad + (sw.end_rad - sw.start_rad) * k / sw.points;
        MoveTo(target_q, k == 0 ? c_.transfer_speed_fraction : c_.speed_fraction, shown.frames,
               {target_});
        world_.Forward();
        ++*total;
        const sim::TrackerReading reading = tracker_.Measure(world_, target_);
        if (shown.frames->on()) {
          world_.ReadJointState(robot_, &q, &dq);
          shown.Show("joint " + std::to_string(sw.joint + 1) + " sweep: reading", k + 1, sw.points,
                     q, &reading);
        }
        if (!reading.ok()) {
          if (lost_per_joint) ++(*lost_per_joint)[static_cast<size_t>(sw.joint)];
          continue;
        }
        world_.ReadJointState(robot_, &q, &dq);
        sweep.p_M.push_back(reading.Cartesian());
        sweep.q.push_back(q);
        sweep_true_W.push_back(SiteW(target_));
      }
    }
    out.push_back(std::move(sweep));
    if (true_W) true_W->push_back(std::move(sweep_true_W));
    MoveTo(d_.q_home_rad, c_.transfer_speed_fraction, shown.frames);
    context_.report_progress(progress_from + (progress_to - progress_from) *
                                                 static_cast<double>(out.size()) /
                                                 static_cast<double>(sweeps.size()));
  }
  return out;
}

// Multi-joint poses: drawn and ordered on the nominal cell, visited and
// read. A set the tracker mostly cannot see is an error, not a silently
// thin score.
calib::PosePoints Protocol::MeasurePoseSet(const std::optional<PoseSetSpec>& spec,
                                           const std::string& key, const std::string& stream,
                                           const ReadingFrames& shown,
                                           std::vector<Eigen::Vector3d>* true_W) {
  if (!spec) return {};
  const int n = d_.num_joints();
  Eigen::VectorXd lo(n), hi(n);
  if (spec->ranges == PoseSetSpec::Ranges::kSwept) {
    for (const SweepSpec& sw : c_.sweeps) {
      lo[sw.joint] = std::min(sw.start_rad, sw.end_rad);
      hi[sw.joint] = std::max(sw.start_rad, sw.end_rad);
    }
  } else {
    lo = d_.q_min_rad.array() + 2.0 * kDeg;
    hi = d_.q_max_rad.array() - 2.0 * kDeg;
  }
  // The estimator's view of the cell: nominal model, declared tracker pose.
  NominalCell cell(context_.scenario().world.model_path, context_.scenario().world.objects, d_, 1,
                   sensor_.X_WS_declared, sensor_.tracker->options());
  const PoseTour tour =
      PlanPoseTour(cell, spec->poses, lo, hi, context_.Servo(c_.robot).reference().q, d_.q_home_rad,
                   d_.dq_max_rad_s, context_.Rng("steps." + step_ + "." + stream),
                   "step '" + step_ + "': " + key);
  Eigen::VectorXd q(n), dq(n);
  calib::PosePoints out;
  int requested = 0;
  for (size_t k = 0; k < tour.poses.size(); ++k) {
    if (tour.via_home[k]) MoveTo(d_.q_home_rad, spec->speed_fraction, shown.frames);
    MoveTo(tour.poses[k], spec->speed_fraction, shown.frames, {target_});
    world_.Forward();
    ++requested;
    const sim::TrackerReading reading = tracker_.Measure(world_, target_);
    if (shown.frames->on()) {
      world_.ReadJointState(robot_, &q, &dq);
      shown.Show(stream + ": pose", static_cast<int>(k) + 1, static_cast<int>(tour.poses.size()), q,
                 &reading);
    }
    if (!reading.ok()) continue;
    world_.ReadJointState(robot_, &q, &dq);
    out.q.push_back(q);
    out.p_M.push_back(reading.Cartesian());
    true_W->push_back(SiteW(target_));
  }
  MoveTo(d_.q_home_rad, c_.transfer_speed_fraction, shown.frames);
  const int needed = std::max(10, requested / 2);
  if (static_cast<int>(out.p_M.size()) < needed) {
    throw std::runtime_error(
        "step '" + step_ + "': " + key + ": the tracker '" + c_.tracker + "' saw " +
        std::to_string(out.p_M.size()) + " of " + std::to_string(requested) + " poses (at least " +
        std::to_string(needed) + " needed): move the tracker or narrow the ranges");
  }
  return out;
}

MeasuredCirclePoint Protocol::Run(const Eigen::Vector3d& target_nominal_F) {
  tracker_.Reseed(context_.Rng("steps." + step_ + ".tracker." + c_.tracker)());
  target_ = mj_name2id(world_.model(), mjOBJ_SITE, c_.target_site.c_str());
  if (target_ < 0)
    throw std::runtime_error("the model has no target site '" + c_.target_site + "'");
  RobotServo& servo = context_.Servo(c_.robot);
  servo.Configure(Eigen::VectorXd(), Eigen::VectorXd(), Feedforward::kGravity);
  servo.HoldCurrent(world_);
  const double t_start = world_.time_s();
  const int blocked0 = tracker_.blocked_count(), outside0 = tracker_.outside_acceptance_count(),
            range0 = tracker_.out_of_range_count();
  // Frames at the render fps while the robot moves through the protocol.
  MeasurementFrames frames(context_, c_.render, sensor_.X_WS_declared.translation(), 0);
  ReadingFrames shown{&frames, std::nullopt, target_nominal_F};
  MeasuredCirclePoint out;
  MeasureNests(out, shown);
  // Progress: the protocol's sweeps, then the hold-out ones.
  const double share = static_cast<double>(c_.sweeps.size() * static_cast<size_t>(c_.runs)) /
                       static_cast<double>(c_.sweeps.size() * static_cast<size_t>(c_.runs) +
                                           c_.validation_sweeps.size());
  out.lost_per_joint.assign(static_cast<size_t>(robot_.num_joints()), 0);
  out.readings.sweeps = MeasureSweeps(c_.sweeps, c_.runs, 0.0, share, shown, &out.total,
                                      &out.lost_per_joint, &out.sweeps_true_W);
  if (!c_.validation_sweeps.empty()) {
    int total = 0;
    out.readings.validation =
        MeasureSweeps(c_.validation_sweeps, 1, share, 1.0, shown, &total, nullptr, nullptr);
    size_t kept = 0;
    for (const calib::JointSweep& s : out.readings.validation) kept += s.p_M.size();
    if (kept < 2) {
      throw std::runtime_error("validation_sweeps gave " + std::to_string(kept) + " of " +
                               std::to_string(total) +
                               " readings, too few for a pair distance: move the tracker");
    }
  }
  std::vector<Eigen::Vector3d> identification_W;
  out.readings.identification = MeasurePoseSet(c_.identification, "identification_poses",
                                               "identification", shown, &identification_W);
  out.readings.workspace = MeasurePoseSet(c_.workspace, "workspace_validation", "workspace", shown,
                                          &out.workspace_true_W);
  out.simulated_s = world_.time_s() - t_start;
  out.blocked = tracker_.blocked_count() - blocked0;
  out.outside_acceptance = tracker_.outside_acceptance_count() - outside0;
  out.out_of_range = tracker_.out_of_range_count() - range0;
  return out;
}

}  // namespace

MeasuredCirclePoint MeasureCirclePoint(const CirclePointConfig& config, const std::string& step,
                                       RunContext& context,
                                       const Eigen::Vector3d& target_nominal_F) {
  return Protocol(config, step, context).Run(target_nominal_F);
}

}  // namespace testbed::runner
