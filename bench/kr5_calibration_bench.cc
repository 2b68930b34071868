// Seed 002 on the KR5: time of one full circle point analysis (six circle
// fits, DH/Hayati table, reflector offset) and of the 90-parameter
// eccentricity solve (Ceres LM on point residuals, beside the seed's eq. 18
// as the anchor), on synthetic readings of the
// Table 2 protocols (2 runs per sweep) generated with the seed's Tables 5–7.

#include <cstdio>
#include <random>

#include <benchmark/benchmark.h>

#include "calib/circle_point.h"
#include "calib/eccentricity.h"
#include "models/description/robot_catalog.h"
#include "runner/world/joint_eccentricity_errors.h"

namespace {

using testbed::calib::EccentricityParameters;
using testbed::calib::EccentricModel;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Data {
  std::vector<testbed::calib::JointSweep> sweeps;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> p;
};

// `points` per joint as in Table 2 (test 2: 60 30 50 60 30 60; test 3: half).
Data MakeData(const std::vector<int>& points) {
  const EccentricModel truth(testbed::models::Kr5().chain, Eigen::Vector3d(0.1, 0, 0.03));
  EccentricityParameters e = EccentricityParameters::Zero(6);
  const auto seed = testbed::runner::Seed002Eccentricities();
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < 5; ++k) {
      e.D(j, k) = seed[static_cast<size_t>(j)].errors[static_cast<size_t>(k)].offset;
      e.A(j, k) = seed[static_cast<size_t>(j)].errors[static_cast<size_t>(k)].terms[0].amplitude;
      e.phi(j, k) = seed[static_cast<size_t>(j)].errors[static_cast<size_t>(k)].terms[0].phase_rad;
    }
  }
  const double range[6][2] = {{167, -167}, {5, 162},  {-145, 114},
                              {177, -177}, {90, -90}, {178, -178}};
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 3.75e-6);
  Data d;
  const Eigen::VectorXd home = testbed::models::Kr5().q_home_rad;
  for (int j = 0; j < 6; ++j) {
    testbed::calib::JointSweep s;
    s.joint = j;
    for (int run = 0; run < 2; ++run) {
      for (int k = 0; k < points[static_cast<size_t>(j)]; ++k) {
        Eigen::VectorXd q = home;
        if (j == 1) q[2] = 0.0;
        q[j] =
            (range[j][0] + (range[j][1] - range[j][0]) * k / points[static_cast<size_t>(j)]) * kDeg;
        s.q.push_back(q);
      }
    }
    for (const Eigen::Vector3d& x : testbed::calib::EccentricModelPoints(truth, s.q, e)) {
      s.p_M.push_back(x + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    d.q.insert(d.q.end(), s.q.begin(), s.q.end());
    d.p.insert(d.p.end(), s.p_M.begin(), s.p_M.end());
    d.sweeps.push_back(std::move(s));
  }
  return d;
}

const std::vector<int> kTest2 = {60, 30, 50, 60, 30, 60};
const std::vector<int> kTest3 = {30, 15, 25, 30, 15, 30};

void BM_CirclePointAnalysis(benchmark::State& state) {
  const Data d = MakeData(state.range(0) == 2 ? kTest2 : kTest3);
  for (auto _ : state) {
    auto r = testbed::calib::AnalyseCirclePoint(d.sweeps, Eigen::Isometry3d::Identity(),
                                                testbed::models::Kr5().chain);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(std::to_string(d.p.size()) + " readings");
}
BENCHMARK(BM_CirclePointAnalysis)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

// Arg 0: Table 2 test (2: 580 readings, 3: 290); arg 1: 0 = the fit's
// point residuals with the frame alongside, 1 = seed 002's eq. 18 over all
// pairs (the seed's formulation, the anchor).
void BM_EccentricitySolve90(benchmark::State& state) {
  const Data d = MakeData(state.range(0) == 2 ? kTest2 : kTest3);
  const auto cp = testbed::calib::AnalyseCirclePoint(d.sweeps, Eigen::Isometry3d::Identity(),
                                                     testbed::models::Kr5().chain);
  const EccentricModel model(cp.model.chain, cp.reflector_F);
  const std::vector<Eigen::Vector3d> fixed = {cp.circles[0].center, cp.circles[2].center,
                                              cp.circles[4].center};
  testbed::calib::EccentricityOptions options;
  options.criterion = state.range(1) == 0 ? testbed::calib::EccentricityOptions::Criterion::kPoints
                                          : testbed::calib::EccentricityOptions::Criterion::kPairs;
  testbed::calib::EccentricityResult r;
  for (auto _ : state) {
    r = testbed::calib::IdentifyEccentricity(model, d.q, d.p, fixed, options);
    benchmark::DoNotOptimize(r);
  }
  // The seed's criterion on every pair, whatever was minimised: the score.
  char label[160];
  std::snprintf(label, sizeof(label),
                "%s: %zu readings, %ld residuals, %d LM iterations, eq. 18 avg %.4f mm",
                state.range(1) == 0 ? "points+frame" : "eq.18 pairs (anchor)", d.p.size(),
                r.num_residuals, r.solver.iterations, r.after.average_m * 1e3);
  state.SetLabel(label);
}
BENCHMARK(BM_EccentricitySolve90)
    ->Args({2, 0})
    ->Args({2, 1})
    ->Args({3, 0})
    ->Args({3, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace
