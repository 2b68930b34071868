// Panda calibration: identification of the full irreducible model (37
// parameters, three reflectors) from 50 poses, the identification Jacobian's
// evaluation rate, and the D-optimal exchange over candidates × poses
// (rank updates beside the refactorising exchange they replace).

#include <random>

#include <benchmark/benchmark.h>

#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/pose_selection.h"
#include "models/kinematics/elementary_transforms.h"
#include "models/description/robot_catalog.h"
#include "sim/laser_tracker.h"

namespace {

using namespace testbed;

calib::GeometricModel Model() {
  std::vector<std::string> names;
  for (const auto& p : calib::IrreducibleParameters(models::Panda().chain, 3))
    names.push_back(p.name);
  return calib::GeometricModel(models::Panda().chain,
                               {{0.07, 0, 0.137}, {-0.035, 0.06, 0.137}, {-0.035, -0.06, 0.137}},
                               names, models::PoseFromXyzRpy({-2.0, 0.8, -0.5}, {0.0, 0.0, -2.7}));
}

Eigen::VectorXd RandomQ(std::mt19937_64& rng) {
  const auto& panda = models::Panda();
  Eigen::VectorXd q(7);
  for (int i = 0; i < 7; ++i)
    q[i] = std::uniform_real_distribution<double>(panda.q_min_rad[i], panda.q_max_rad[i])(rng);
  return q;
}

std::vector<calib::PoseMeasurement> Data(const calib::GeometricModel& model,
                                         const Eigen::VectorXd& truth, int poses) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> unit(0.0, 1.0);
  sim::LaserTrackerOptions noise;
  std::vector<calib::PoseMeasurement> out;
  Eigen::VectorXd p;
  for (int i = 0; i < poses; ++i) {
    calib::PoseMeasurement m;
    m.q = RandomQ(rng);
    model.Points(m.q, truth, &p);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix3d cov = sim::CartesianCovariance(noise, p.segment<3>(3 * k));
      m.reflectors.push_back(k);
      m.p_T.push_back(p.segment<3>(3 * k) + Eigen::Matrix3d(cov.llt().matrixL()) *
                                                Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      m.covariance_T.push_back(cov);
    }
    out.push_back(m);
  }
  return out;
}

void BM_IdentifyFullModel50Poses(benchmark::State& state) {
  const calib::GeometricModel model = Model();
  std::mt19937_64 rng(2);
  std::normal_distribution<double> unit(0.0, 5e-4);
  Eigen::VectorXd truth(model.num_parameters());
  for (int i = 0; i < truth.size(); ++i) truth[i] = unit(rng);
  const auto data = Data(model, truth, 50);
  int iterations = 0;
  for (auto _ : state) {
    const calib::IdentificationResult r =
        calib::Identify(model, data, Eigen::VectorXd::Zero(model.num_parameters()), {});
    iterations += r.solver.iterations;
    benchmark::DoNotOptimize(r.pi.data());
  }
  state.counters["lm_iterations_per_solve"] =
      static_cast<double>(iterations) / static_cast<double>(state.iterations());
}

void BM_IdentificationJacobian(benchmark::State& state) {
  const calib::GeometricModel model = Model();
  std::mt19937_64 rng(3);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < 64; ++i) qs.push_back(RandomQ(rng));
  const Eigen::VectorXd pi = Eigen::VectorXd::Zero(model.num_parameters());
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  size_t k = 0;
  for (auto _ : state) {
    model.PointsAndJacobian(qs[k++ & 63], pi, &p, &J);
    benchmark::DoNotOptimize(J.data());
  }
  state.SetItemsProcessed(state.iterations());  // Jacobian evaluations (9 × 37) per second
}

// The identification Jacobians of `count` random poses, divided by `scale`
// (4 µm: whitened as the step whitens them; 1: the test poses' position
// Jacobians), drawn from `rng` after whatever it drew before.
std::vector<Eigen::MatrixXd> PoseJacobians(const calib::GeometricModel& model, int count,
                                           double scale, std::mt19937_64* rng) {
  std::vector<Eigen::MatrixXd> out;
  Eigen::VectorXd p;
  Eigen::MatrixXd J;
  for (int i = 0; i < count; ++i) {
    model.PointsAndJacobian(RandomQ(*rng), Eigen::VectorXd::Zero(model.num_parameters()), &p, &J);
    out.push_back(J / scale);
  }
  return out;
}

// Args: candidates, poses, 0 = rank-update exchange (the project) or 1 =
// the refactorising exchange (the former implementation, the anchor); the
// label says whether both chose the same poses.
void BM_DOptimalExchange(benchmark::State& state) {
  const calib::GeometricModel model = Model();
  std::mt19937_64 rng(4);
  const std::vector<Eigen::MatrixXd> candidates =
      PoseJacobians(model, static_cast<int>(state.range(0)), 4e-6, &rng);
  calib::PoseSelectionOptions options;
  options.num_poses = static_cast<int>(state.range(1));
  const bool reference = state.range(2) != 0;
  calib::PoseSelection s;
  for (auto _ : state) {
    s = reference ? calib::SelectDOptimalByRefactorisation(candidates, options)
                  : calib::SelectDOptimal(candidates, options);
    benchmark::DoNotOptimize(s.criterion);
  }
  state.SetLabel(std::string(reference ? "refactorisation (anchor)" : "rank updates") +
                 ", log det " + std::to_string(s.criterion) + ", " + std::to_string(s.sweeps) +
                 " sweeps, " + std::to_string(s.exchanges) + " exchanges");
}

// Args: candidates, poses, 0 = rank-update exchange (the project) or 1 =
// the refactorising exchange (the former implementation, the anchor); 100
// test poses (unwhitened position Jacobians) as calibrate_geometry draws.
void BM_TestPoseExchange(benchmark::State& state) {
  const calib::GeometricModel model = Model();
  std::mt19937_64 rng(4);
  const std::vector<Eigen::MatrixXd> candidates =
      PoseJacobians(model, static_cast<int>(state.range(0)), 4e-6, &rng);
  const std::vector<Eigen::MatrixXd> test = PoseJacobians(model, 100, 1.0, &rng);
  calib::PoseSelectionOptions options;
  options.num_poses = static_cast<int>(state.range(1));
  const bool reference = state.range(2) != 0;
  calib::PoseSelection s;
  for (auto _ : state) {
    s = reference ? calib::SelectTestPoseOptimalByRefactorisation(candidates, test, options)
                  : calib::SelectTestPoseOptimal(candidates, test, options);
    benchmark::DoNotOptimize(s.criterion);
  }
  state.SetLabel(std::string(reference ? "refactorisation (anchor)" : "rank updates") +
                 ", mean test error " + std::to_string(s.criterion * 1e12) + " µm², " +
                 std::to_string(s.sweeps) + " sweeps, " + std::to_string(s.exchanges) +
                 " exchanges");
}

BENCHMARK(BM_IdentifyFullModel50Poses)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IdentificationJacobian);
BENCHMARK(BM_DOptimalExchange)
    ->Args({1000, 50, 0})
    ->Args({1000, 50, 1})
    ->Args({4000, 200, 0})
    ->Args({4000, 200, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);
BENCHMARK(BM_TestPoseExchange)
    ->Args({1000, 50, 0})
    ->Args({1000, 50, 1})
    ->Args({4000, 200, 0})
    ->Args({4000, 200, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);

}  // namespace
