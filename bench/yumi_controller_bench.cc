// Cycle time of seed 004's camera-platform controller (estimation + control,
// no physics) against the 4 ms budget of its 250 Hz loop (compare the
// BM_HeadFollowControllerStep time with 4 000 000 ns), and its parts.

#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "control/head_follow_controller.h"
#include "control/head_shape_fit.h"
#include "control/median_filter.h"
#include "control/pseudo_inverse.h"
#include "control/tof_pose.h"
#include "models/kinematics/camera_platform.h"
#include "models/kinematics/head_shape.h"
#include "models/description/robot_catalog.h"

namespace {

using testbed::control::TofSample;

Eigen::VectorXd StartQ() {
  Eigen::VectorXd q(7);
  q << 0.903, -1.491, -0.633, -0.468, 2.697, 1.400, 2.913;
  return q;
}

// Pre-generated noisy ranges around the reference geometry (38 / 52 / 68 mm).
std::vector<std::array<TofSample, 7>> NoisySamples(int count) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1e-3);
  const std::array<double, 7> base = {0.038, 0.038, 0.052, 0.052, 0.052, 0.052, 0.068};
  std::vector<std::array<TofSample, 7>> out(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    for (size_t i = 0; i < 7; ++i) {
      out[static_cast<size_t>(k)][i] = {base[i] + n(rng), TofSample::Status::kOk, 0.0};
    }
  }
  return out;
}

// One full 250 Hz tick in tracking mode: pose from ranges, 6 medians, 6
// observers, FK + Jacobian, PD, LU pseudo-inverse, null space, saturation.
void BM_HeadFollowControllerStep(benchmark::State& state) {
  testbed::control::HeadFollowController::Options o;
  o.init_samples = 5;
  // Every tick brings new samples (the worst case for the median filters and
  // the approach check), 1 mm white noise each: differenced over 4 ms that
  // is a meaningless ±0.35 m/s closing speed, so the approach check runs but
  // may not trip (min_distance 0).
  o.safety.min_distance_m = 0.0;
  testbed::control::HeadFollowController c(testbed::models::YumiRight(),
                                           testbed::models::YumiCameraPlatform(), o);
  const Eigen::VectorXd q = StartQ();
  Eigen::VectorXd dq = Eigen::VectorXd::Constant(7, 0.01);
  auto samples = NoisySamples(1024);
  c.Start(q);
  double t = 0.0;
  for (int k = 0; k < 5; ++k, t += 0.004) {
    for (auto& s : samples[static_cast<size_t>(k)]) s.stamp_s = t;
    c.Step(samples[static_cast<size_t>(k)], t, q, dq);
  }
  size_t k = 0;
  for (auto _ : state) {
    auto& s = samples[k++ & 1023];
    for (auto& x : s) x.stamp_s = t;
    c.Step(s, t, q, dq);
    benchmark::DoNotOptimize(c.dq_ref().data());
    t += 0.004;
  }
  if (c.mode() != testbed::control::HeadFollowController::Mode::kTracking) {
    state.SkipWithError("controller left tracking");
  }
}
BENCHMARK(BM_HeadFollowControllerStep);

void BM_PoseFromRanges(benchmark::State& state) {
  const auto& design = testbed::models::YumiCameraPlatform();
  std::array<double, 7> r = {0.038, 0.0381, 0.052, 0.0519, 0.052, 0.0522, 0.068};
  for (auto _ : state) {
    benchmark::DoNotOptimize(testbed::control::PoseFromRanges(design, r));
    r[0] += 1e-9;
  }
}
BENCHMARK(BM_PoseFromRanges);

// The shape check of every new sample (flat_checked): one fit from the last
// consistent pose, on ranges of the head at its design pose with 1 mm noise.
void BM_HeadShapeFit(benchmark::State& state) {
  const auto& design = testbed::models::YumiCameraPlatform();
  const auto& shape = testbed::models::YumiHeadShape();
  testbed::control::HeadFitOptions options;
  const std::array<double, 7> r0 = testbed::control::PredictRanges(
      design, shape, testbed::control::Pose6::Zero(), options.max_range_m);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::vector<std::array<double, 7>> samples(256);
  for (auto& s : samples) {
    for (size_t i = 0; i < 7; ++i) s[i] = r0[i] + noise(rng);
  }
  std::array<bool, 7> valid;
  valid.fill(true);
  testbed::control::HeadPoseEstimator estimator(design, shape, options);
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimator.Estimate(samples[k++ & 255], valid));
  }
}
BENCHMARK(BM_HeadShapeFit);

void BM_MovingMedian25(benchmark::State& state) {
  testbed::control::MovingMedianRejector::Options o;
  o.window = 25;
  testbed::control::MovingMedianRejector m(o);
  double x = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.Push(x));
    x = x * 0.9 + 0.37;
  }
}
BENCHMARK(BM_MovingMedian25);

// J⁺ by LU (eq. 2.34) and the null-space projector on the YuMi's Jacobian.
void BM_RedundancyResolver(benchmark::State& state) {
  testbed::models::KinematicChain chain = testbed::models::YumiRight().chain;
  chain.set_tool(testbed::models::YumiCameraPlatform().X_FP);
  testbed::models::ChainData data = chain.MakeData();
  chain.Jacobian(StartQ(), &data);
  testbed::control::RedundancyResolver r(7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.Compute(data.J_WT));
  }
}
BENCHMARK(BM_RedundancyResolver);

}  // namespace
