// The VL6180X model (sim/vl6180x.h) on a one-sensor scene: MuJoCo's
// rangefinder conventions, 1 mm resolution, noise statistics, outliers,
// range limits, sampling schedule and latency, disconnection, and seeding.

#include "sim/vl6180x.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/mocap_body.h"
#include "mujoco_adapter/mujoco_handles.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::sim {
namespace {

class Vl6180xTest : public testbed::testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    model_ = LoadModel(std::string(TESTBED_TEST_DATA_DIR) + "/tof_box.xml");
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  // The target plate's lower face at height z (m, world).
  void MoveTarget(double z_face) {
    const MocapBody target(model_.get(), "target");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0, 0, z_face + 0.01);
    target.SetPose(data_.get(), X);
    mj_forward(model_.get(), data_.get());
  }
  // Collects `count` published samples at 1 kHz stepping of the clock.
  std::vector<TofReading> Collect(Vl6180xArray& a, int count, double t0 = 0.0) {
    std::vector<TofReading> out;
    double last = -1.0;
    for (int k = 0; static_cast<int>(out.size()) < count && k < 10000000; ++k) {
      const double t = t0 + 1e-3 * k;
      a.Update(data_.get(), t);
      if (a.reading(0).stamp_s > last) {
        out.push_back(a.reading(0));
        last = a.reading(0).stamp_s;
      }
    }
    return out;
  }
  MjModelPtr model_;
  MjDataPtr data_;
};

Vl6180xOptions Quiet() {
  Vl6180xOptions o;
  o.noise_sigma_m = 0.0;
  o.outlier_probability = 0.0;
  return o;
}

TEST_F(Vl6180xTest, RangefinderIgnoresItsOwnBodyAndMeasuresAlongZ) {
  const Vl6180xArray a(model_.get(), {"tof"}, {Quiet()}, 1);
  // Site at z = 0.1, plate's lower face at 0.15; the own cover at 0.108-0.112 is ignored.
  EXPECT_NEAR(a.TrueRange(data_.get(), 0), 0.05, 1e-12);
}

TEST_F(Vl6180xTest, ReportsWholeMillimetres) {
  MoveTarget(0.1 + 0.0424);
  Vl6180xArray a(model_.get(), {"tof"}, {Quiet()}, 1);
  const std::vector<TofReading> r = Collect(a, 3);
  for (const TofReading& s : r) {
    EXPECT_EQ(s.status, TofStatus::kOk);
    EXPECT_NEAR(s.range_m, 0.042, 1e-12);
  }
}

// σ = 1 mm before 1 mm quantisation: the readings' variance is σ² + 1/12 mm²
// (Sheppard), mean the truth. 20 000 samples: the standard error of the std
// is 0.5 %, of the mean 0.007 mm.
TEST_F(Vl6180xTest, NoiseStatistics) {
  MoveTarget(0.1 + 0.0503);
  Vl6180xOptions o = Quiet();
  o.noise_sigma_m = 1e-3;
  Vl6180xArray a(model_.get(), {"tof"}, {o}, 42);
  const std::vector<TofReading> r = Collect(a, 20000);
  double sum = 0, sum2 = 0;
  for (const TofReading& s : r) {
    ASSERT_NEAR(std::remainder(s.range_m * 1e3, 1.0), 0.0, 1e-9);
    sum += s.range_m;
    sum2 += s.range_m * s.range_m;
  }
  const double mean = sum / static_cast<double>(r.size());
  const double var = sum2 / static_cast<double>(r.size()) - mean * mean;
  EXPECT_NEAR(mean, 0.0503, 4e-5);
  EXPECT_NEAR(std::sqrt(var) / std::sqrt(1e-6 + 1e-6 / 12.0), 1.0, 0.03);
}

TEST_F(Vl6180xTest, OutliersAtTheirRateAndSize) {
  Vl6180xOptions o = Quiet();
  o.outlier_probability = 0.1;
  o.outlier_min_m = 0.02;
  o.outlier_max_m = 0.03;
  Vl6180xArray a(model_.get(), {"tof"}, {o}, 5);
  const std::vector<TofReading> r = Collect(a, 10000);
  int outliers = 0;
  for (const TofReading& s : r) {
    const double e = std::abs(s.range_m - 0.05);
    if (e > 1e-9) {
      ++outliers;
      EXPECT_GE(e, 0.02 - 1e-9);
      EXPECT_LE(e, 0.03 + 1e-9);
    }
  }
  // Binomial(10000, 0.1): σ = 30 samples; ±150 is 5 σ.
  EXPECT_NEAR(outliers, 1000, 150);
}

TEST_F(Vl6180xTest, NoTargetBeyondTheRangeOrWithoutAHit) {
  Vl6180xOptions o = Quiet();
  o.max_range_m = 0.04;
  Vl6180xArray a(model_.get(), {"tof"}, {o}, 1);
  EXPECT_EQ(Collect(a, 1)[0].status, TofStatus::kNoTarget);
  MoveTarget(-1.0);  // below the sensor: the ray hits nothing
  Vl6180xArray b(model_.get(), {"tof"}, {Quiet()}, 1);
  EXPECT_EQ(b.TrueRange(data_.get(), 0), -1.0);
  EXPECT_EQ(Collect(b, 1)[0].status, TofStatus::kNoTarget);
}

TEST_F(Vl6180xTest, SamplesOnItsOwnScheduleWithLatency) {
  Vl6180xOptions o = Quiet();
  o.update_rate_hz = 50.0;
  o.phase_s = 0.003;
  o.latency_s = 0.008;
  Vl6180xArray a(model_.get(), {"tof"}, {o}, 1);
  for (int k = 0; k <= 100; ++k) {
    const double t = 1e-3 * k;
    a.Update(data_.get(), t);
    const TofReading& r = a.reading(0);
    if (t < 0.011 - 1e-9) {
      EXPECT_LT(r.stamp_s, 0.0) << "t = " << t;  // first sample taken at 3 ms, ready at 11 ms
    } else {
      // Newest sample whose ranging has completed.
      const double expected = 0.003 + 0.02 * std::floor((t - 0.011 + 1e-9) / 0.02);
      EXPECT_NEAR(r.stamp_s, expected, 1e-9) << "t = " << t;
    }
  }
}

TEST_F(Vl6180xTest, DisconnectsAtTheGivenTime) {
  Vl6180xOptions o = Quiet();
  o.disconnect_time_s = 0.5;
  Vl6180xArray a(model_.get(), {"tof"}, {o}, 1);
  for (int k = 0; k < 1000; ++k) {
    a.Update(data_.get(), 1e-3 * k);
    EXPECT_EQ(a.reading(0).status == TofStatus::kDisconnected, k >= 500 || a.reading(0).stamp_s < 0)
        << "k = " << k;
  }
}

TEST_F(Vl6180xTest, SeededAndReproducible) {
  Vl6180xOptions o = Quiet();
  o.noise_sigma_m = 2e-3;
  Vl6180xArray a(model_.get(), {"tof"}, {o}, 7), b(model_.get(), {"tof"}, {o}, 7),
      c(model_.get(), {"tof"}, {o}, 8);
  const auto ra = Collect(a, 200), rb = Collect(b, 200), rc = Collect(c, 200);
  int differ = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].range_m, rb[i].range_m);
    differ += ra[i].range_m != rc[i].range_m ? 1 : 0;
  }
  EXPECT_GT(differ, 100);
}

TEST_F(Vl6180xTest, RejectsBadInput) {
  EXPECT_THROW(Vl6180xArray(model_.get(), {"nope"}, {Quiet()}, 1), std::invalid_argument);
  Vl6180xOptions o = Quiet();
  o.latency_s = 0.05;  // longer than a 50 Hz period
  EXPECT_THROW(Vl6180xArray(model_.get(), {"tof"}, {o}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sim
