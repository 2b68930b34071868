#include "runner/steps/follow_head_scores.h"

#include <algorithm>
#include <cmath>

#include "runner/run/run_context.h"
#include "runner/score/tracking_scores.h"
#include "runner/steps/follow_head_step.h"

namespace testbed::runner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double Median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
  std::nth_element(x.begin(), mid, x.end());
  return *mid;
}

std::vector<Eigen::Vector3d> Head(const std::vector<Eigen::Vector3d>& trace, size_t n) {
  return std::vector<Eigen::Vector3d>(trace.begin(),
                                      trace.begin() + static_cast<std::ptrdiff_t>(n));
}

// Mean and peak of |x| over a trace.
std::pair<double, double> MeanPeak(const std::vector<Eigen::Vector3d>& x) {
  double sum = 0.0, peak = 0.0;
  for (const Eigen::Vector3d& v : x) {
    sum += v.norm();
    peak = std::max(peak, v.norm());
  }
  return {x.empty() ? 0.0 : sum / static_cast<double>(x.size()), peak};
}

}  // namespace

void ScoreFollowRun(const FollowTraces& tr, const FollowRunFacts& f, const std::string& step,
                    RunContext& context) {
  auto set = [&](const char* name, double value) { context.SetMetric(step, name, value); };
  const size_t N = tr.t.size();
  const double h = f.h_s;
  // Following is scored until the safety event (after it the arm stops).
  size_t n_follow = N;
  for (size_t i = 0; i < N; ++i) {
    if (tr.t[i] >= f.follow_end_s) {
      n_follow = i;
      break;
    }
  }
  double sp = 0, sr = 0, sp0 = 0, sr0 = 0, sps = 0, srs = 0, maxp = 0, maxr = 0;
  std::vector<double> np, nr;
  for (size_t i = 0; i < n_follow; ++i) {
    sp += tr.e_pos[i].squaredNorm();
    sr += tr.e_rot[i].squaredNorm();
    sp0 += tr.e_pos0[i].squaredNorm();
    sr0 += tr.e_rot0[i].squaredNorm();
    sps += tr.e_pos_static[i].squaredNorm();
    srs += tr.e_rot_static[i].squaredNorm();
    np.push_back(tr.e_pos[i].norm());
    nr.push_back(tr.e_rot[i].norm());
    maxp = std::max(maxp, np.back());
    maxr = std::max(maxr, nr.back());
  }
  const double nf = static_cast<double>(std::max<size_t>(n_follow, 1));
  set("position_rms_mm", 1e3 * std::sqrt(sp / nf));
  set("position_max_mm", 1e3 * maxp);
  set("position_median_mm", 1e3 * Median(np));
  set("orientation_rms_deg", std::sqrt(sr / nf) / kDeg);
  set("orientation_max_deg", maxr / kDeg);
  set("orientation_median_deg", Median(nr) / kDeg);
  set("position_rms_vs_start_mm", 1e3 * std::sqrt(sp0 / nf));
  set("orientation_rms_vs_start_deg", std::sqrt(sr0 / nf) / kDeg);
  // Against a platform that stands still on the same motion (both vs the
  // head's true start pose, the target a user cares about): < 1 is better.
  set("position_rms_static_mm", 1e3 * std::sqrt(sps / nf));
  set("orientation_rms_static_deg", std::sqrt(srs / nf) / kDeg);
  // A ratio to a baseline that did not move (the head held still in
  // position or in orientation: under 1 µm or 1 µrad RMS) means nothing: it
  // is not produced (it read 1.9e20 on yumi_sensor_loss's still head).
  constexpr double kStillSquared = 1e-12;  // (1 µm)², (1 µrad)²
  if (sps / nf > kStillSquared) set("position_rms_vs_static_ratio", std::sqrt(sp0 / sps));
  if (srs / nf > kStillSquared) set("orientation_rms_vs_static_ratio", std::sqrt(sr0 / srs));
  set("reference_error_mm", 1e3 * f.reference_error_m);
  set("reference_error_deg", f.reference_error_rad / kDeg);

  const std::vector<Eigen::Vector3d> e_pos_f = Head(tr.e_pos, n_follow);
  const std::vector<Eigen::Vector3d> e_rot_f = Head(tr.e_rot, n_follow);
  // Lag: the shift τ ∈ [0, 1] s that best aligns where the platform is with
  // where it should be.
  set("lag_s",
      score::EstimateLag(Head(tr.p_target, n_follow), Head(tr.p_actual, n_follow), h, 1.0));
  set("joint_limit_hits", static_cast<double>(f.joint_limit_hits));
  set("inconsistent_samples", static_cast<double>(f.inconsistent_samples));
  set("held_outliers", static_cast<double>(f.held_outliers));
  set("min_joint_margin_deg", tr.min_joint_margin_rad / kDeg);

  // Jabs and oscillation: the fast part of the errors (minus their centred
  // 0.2 s moving average, i.e. above ~2.5 Hz); the platform's peak
  // acceleration over 0.02 s differences.
  const score::FastErrorStats fast = score::FastErrors(e_pos_f, e_rot_f, h, 0.1);
  set("jab_mm", 1e3 * fast.max_position);
  set("oscillation_mm", 1e3 * fast.rms_position);
  set("oscillation_deg", fast.rms_orientation / kDeg);
  set("peak_accel_m_s2", score::PeakAcceleration(Head(tr.v_lin, n_follow), h, 0.02));

  // Swings of each error component (hysteresis 0.5 mm / 0.25°), and the
  // overshoot and steady offset after the head's motion has ended.
  int pos_rev = 0, rot_rev = 0;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> xp, xr;
    for (size_t i = 0; i < n_follow; ++i) {
      xp.push_back(tr.e_pos[i][a]);
      xr.push_back(tr.e_rot[i][a]);
    }
    pos_rev += score::Reversals(xp, 0.5e-3);
    rot_rev += score::Reversals(xr, 0.25 * kDeg);
  }
  set("position_reversals", pos_rev);
  set("orientation_reversals", rot_rev);
  double pos_over = 0, rot_over = 0;
  Eigen::Vector3d off_p = Eigen::Vector3d::Zero(), off_r = Eigen::Vector3d::Zero();
  int n_steady = 0;
  for (size_t i = 0; i < n_follow; ++i) {
    if (tr.t[i] < f.path_end_s) continue;
    pos_over = std::max(pos_over, tr.e_pos[i].norm());
    rot_over = std::max(rot_over, tr.e_rot[i].norm());
    // Steady offset: the mean error over the last second at rest.
    if (tr.t[i] >= std::min(f.duration_s, f.follow_end_s) - 1.0) {
      off_p += tr.e_pos[i];
      off_r += tr.e_rot[i];
      ++n_steady;
    }
  }
  set("position_overshoot_mm", 1e3 * pos_over);
  set("orientation_overshoot_deg", rot_over / kDeg);
  set("steady_offset_mm", n_steady ? 1e3 * off_p.norm() / n_steady : 0.0);
  set("steady_offset_deg", n_steady ? off_r.norm() / n_steady / kDeg : 0.0);
  // Of the pose coordinates the median filter judged (six per new pose).
  set("rejected_fraction", static_cast<double>(f.rejected_samples) /
                               std::max(1.0, static_cast<double>(f.tested_samples)));
  set("midrange_error_deg", f.midrange_error_rad / kDeg);
  set("cycle_ticks", static_cast<double>(N));
  set("duration_s", f.duration_s);

  // The head's own motion (truth), to compare with published figures.
  const auto [v_mean, v_peak] = MeanPeak(tr.head_v);
  const auto [w_mean, w_peak] = MeanPeak(tr.head_w);
  set("head_mean_speed_mm_s", 1e3 * v_mean);
  set("head_peak_speed_mm_s", 1e3 * v_peak);
  set("head_mean_rate_deg_s", w_mean / kDeg);
  set("head_peak_rate_deg_s", w_peak / kDeg);
  set("sensor_rate_hz", f.sensor_rate_hz);
  set("stale_limit_ms", 1e3 * f.stale_limit_s);

  // Safety, always measured.
  set("max_contact_force_N", tr.max_contact_force_N);
  set("max_contact_force_after_trip_N", tr.max_contact_force_after_trip_N);
  set("contact_time_s", tr.contact_time_s);
  set("longest_contact_s", tr.longest_contact_s);
  set("max_neck_force_N", tr.max_neck_force_N);
  set("max_force_estimate_N", tr.max_force_estimate_N);
  set("trips", f.trips);
  set("resumes", f.resumes);
  if (tr.first_contact_s >= 0.0) {
    // From the first contact above the limit (truth) to the first tick the
    // collision detection's estimate exceeds it; the run's end if never.
    const double detected =
        tr.first_contact_detect_s >= 0.0 ? tr.first_contact_detect_s : f.duration_s;
    set("contact_detect_latency_s", detected - tr.first_contact_s);
  }
  set("min_head_distance_mm", 1e3 * tr.min_head_distance_m);
  set("out_of_range_s", tr.out_of_range_s);
  set("reference_distance_mm", 1e3 * f.reference_distance_m);
  set("tripped", f.tripped ? 1.0 : 0.0);
  set("fault_code", f.fault_code);
  set("trip_time_s", f.tripped ? f.trip_time_s : f.duration_s);
  if (tr.event) {
    set("stop_time_s", tr.last_moving_time_s - tr.event_time_s);
    set("stop_distance_mm", 1e3 * tr.stop_distance_m);
    set("min_head_distance_after_stop_mm", 1e3 * tr.min_distance_after_event_m);
  }
  if (f.disconnect) {
    set("detect_time_s", (f.tripped ? f.trip_time_s : f.duration_s) - tr.event_time_s);
  }
}

}  // namespace testbed::runner
