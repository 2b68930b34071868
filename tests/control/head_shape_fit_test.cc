// The head's surface model against the MJCF head MuJoCo's rangefinders see,
// and the pose fit on it: exact on noise-free ranges where the §2.7
// formulas are off by degrees, and a residual that flags ranges no pose
// explains.

#include "control/head_shape_fit.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "models/kinematics/camera_platform.h"
#include "models/kinematics/head_shape.h"
#include "sim/neck_drive.h"
#include "sim/world.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/test_helpers.h"
#include "tests/control/yumi_head_world.h"

namespace testbed::control {
namespace {

using testbed::testing::MatricesNear;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kMaxRange = 0.150;

Eigen::Isometry3d Displaced(const Pose6& d) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = d.head<3>();
  X.linear() = (Eigen::AngleAxisd(d[5], Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(d[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(d[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

class HeadShapeTest : public testbed::testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    world_ = testbed::testing::YumiHeadWorldAtStart();
  }
  // MuJoCo's noise-free ranges with the head displaced by d from its design
  // pose under the platform (+∞ where a ray misses or reaches past the
  // sensors' range).
  std::array<double, 7> SimulatedRanges(const Pose6& d) {
    const sim::RobotBinding& r = world_->Robot("yumi_right");
    const Eigen::Isometry3d X_WP = world_->FlangePose(r) * models::YumiCameraPlatform().X_FP;
    const sim::NeckDrive head(world_->model(), "head");
    head.Teleport(world_->model(), world_->mutable_data(),
                  X_WP * Displaced(d) * models::YumiHeadShape().X_PH_design);
    world_->Forward();
    std::array<double, 7> ranges{};
    for (size_t i = 0; i < 7; ++i) {
      const int id = mj_name2id(world_->model(), mjOBJ_SENSOR,
                                models::YumiCameraPlatform().sensors[i].site.c_str());
      const double v = world_->data()->sensordata[world_->model()->sensor_adr[id]];
      ranges[i] = v >= 0.0 && v <= kMaxRange ? v : INFINITY;
    }
    return ranges;
  }
  std::unique_ptr<sim::World> world_;
};

// The model is the MJCF head: every geom of the head body, size and place.
TEST_F(HeadShapeTest, ModelIsTheMjcfHead) {
  const mjModel* m = world_->model();
  const models::HeadShape& shape = models::YumiHeadShape();
  const int body = mj_name2id(m, mjOBJ_BODY, "head");
  ASSERT_GE(body, 0);
  int plates = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    const Eigen::Vector3d size(m->geom_size + 3 * g);
    const Eigen::Vector3d pos(m->geom_pos + 3 * g);
    if (m->geom_type[g] == mjGEOM_ELLIPSOID) {
      EXPECT_TRUE(MatricesNear(size, shape.skull_semi_axes, 1e-12));
      EXPECT_TRUE(MatricesNear(pos, Eigen::Vector3d::Zero(), 1e-12));
      continue;
    }
    ASSERT_EQ(m->geom_type[g], mjGEOM_BOX);
    ASSERT_LT(plates, static_cast<int>(shape.plates.size()));
    EXPECT_TRUE(MatricesNear(pos, shape.plates[static_cast<size_t>(plates)].center_H, 1e-12));
    EXPECT_TRUE(MatricesNear(size, shape.plates[static_cast<size_t>(plates)].half_size, 1e-12));
    ++plates;
  }
  EXPECT_EQ(plates, static_cast<int>(shape.plates.size()));
}

// The model's rays agree with MuJoCo's rangefinders over displacements up
// to 40° and 20 mm, where rays leave the plates for the skull or miss:
// 1e-9 m, two exact ray casts in double precision.
TEST_F(HeadShapeTest, PredictedRangesAreMujocosRangefinders) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> t(-0.02, 0.02);
  std::uniform_real_distribution<double> a(-40 * kDeg, 40 * kDeg);
  int off_plate = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Pose6 d;
    d << t(rng), t(rng), t(rng), a(rng), a(rng), a(rng);
    const std::array<double, 7> sim = SimulatedRanges(d);
    const std::array<double, 7> model =
        PredictRanges(models::YumiCameraPlatform(), models::YumiHeadShape(), d, kMaxRange);
    for (size_t i = 0; i < 7; ++i) {
      if (std::isinf(sim[i])) {
        EXPECT_TRUE(std::isinf(model[i])) << "trial " << trial << " sensor " << i;
      } else {
        EXPECT_NEAR(model[i], sim[i], 1e-9) << "trial " << trial << " sensor " << i;
      }
    }
    if (std::abs(d[5]) > 30 * kDeg) ++off_plate;
  }
  EXPECT_GT(off_plate, 20);  // the sample reaches where the formulas fail
}

// The true rays' faces at displacement d: whether each meets its own plate.
bool RaysOnTheirPlates(const Pose6& d) {
  const models::HeadShape& shape = models::YumiHeadShape();
  const Eigen::Isometry3d X_PH = Displaced(d) * shape.X_PH_design;
  for (size_t i = 0; i < 7; ++i) {
    const models::TofMount& s = models::YumiCameraPlatform().sensors[i];
    if (models::CastRayAtHead(shape, X_PH, s.p_PS, s.ray_P, kMaxRange).part !=
        1 + shape.sensor_plate[i])
      return false;
  }
  return true;
}

// A head turning by 15° and pitching by 12° with a 6 mm lag, in 12 steps,
// each fitted from the last: the fit is the displacement to 1e-6 (noise-
// free ranges) where the formulas are off by degrees.
TEST_F(HeadShapeTest, FitFollowsTheHeadWhereTheFormulasAreOff) {
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();
  const models::HeadShape& shape = models::YumiHeadShape();
  Pose6 end;
  end << 0.006, -0.0036, 0.0024, 4.8 * kDeg, 12 * kDeg, -15 * kDeg;
  HeadPoseEstimator estimator(design, shape, HeadFitOptions{});
  double worst_flat_rad = 0.0;
  for (int k = 0; k <= 12; ++k) {
    const Pose6 truth = (k / 12.0) * end;
    ASSERT_TRUE(RaysOnTheirPlates(truth)) << "step " << k;
    const std::array<double, 7> ranges = SimulatedRanges(truth);
    std::array<bool, 7> valid;
    valid.fill(true);
    const HeadFit fit = estimator.Estimate(ranges, valid);
    EXPECT_TRUE(fit.consistent) << "step " << k;
    EXPECT_TRUE(MatricesNear(fit.displacement, truth, 1e-6)) << "step " << k;
    EXPECT_TRUE(MatricesNear(fit.pose, DesignPose(design, shape, kMaxRange) + truth, 1e-6));
    const Pose6 flat = PoseFromRanges(design, ranges) - DesignPose(design, shape, kMaxRange);
    worst_flat_rad = std::max(worst_flat_rad, (flat - truth).tail<3>().cwiseAbs().maxCoeff());
  }
  EXPECT_GT(worst_flat_rad, 1.0 * kDeg);
}

// Farther along (to 25° of turn, 20° of pitch, 10 mm), each step fitted
// from the last. Once the true rays leave their plates for the skull no fit
// is consistent: the controller trips instead of tracking a pose it cannot
// measure. Before that, from about 20° of turn on, seven ranges admit a
// second exact pose (pitch 6° off), which neither the residual nor the
// plates can tell apart: the sensor layout's limit, documented here, so
// that a change of it shows.
TEST_F(HeadShapeTest, FarOutSevenRangesAreAmbiguousAndOffThePlatesInconsistent) {
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();
  const models::HeadShape& shape = models::YumiHeadShape();
  Pose6 end;
  end << 0.010, -0.006, 0.004, 8 * kDeg, 20 * kDeg, -25 * kDeg;
  HeadPoseEstimator estimator(design, shape, HeadFitOptions{});
  int off = 0;
  int first_ambiguous = -1;
  for (int k = 0; k <= 40; ++k) {
    const Pose6 truth = (k / 40.0) * end;
    const std::array<double, 7> ranges = SimulatedRanges(truth);
    std::array<bool, 7> valid{};
    for (size_t i = 0; i < 7; ++i) valid[i] = std::isfinite(ranges[i]);
    const HeadFit fit = estimator.Estimate(ranges, valid);
    if (!RaysOnTheirPlates(truth)) {
      ++off;
      EXPECT_FALSE(fit.consistent) << "step " << k;
      continue;
    }
    EXPECT_TRUE(fit.consistent) << "step " << k;
    if (!MatricesNear(fit.displacement, truth, 1e-6)) {
      if (first_ambiguous < 0) first_ambiguous = k;
      EXPECT_LT(fit.residual_rms_m, 1e-9) << "step " << k;  // an exact second pose
    }
  }
  EXPECT_GT(off, 5);
  if (first_ambiguous >= 0) {
    EXPECT_GE(first_ambiguous, 32) << "ambiguous from 20° of turn on";
  }
}

// At the design pose the fit reports what the formulas report: it replaces
// them without moving the reference.
TEST_F(HeadShapeTest, AtTheDesignPoseTheFitIsTheFormulas) {
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();
  const std::array<double, 7> ranges = SimulatedRanges(Pose6::Zero());
  std::array<bool, 7> valid;
  valid.fill(true);
  const HeadFit fit = FitHeadPose(design, models::YumiHeadShape(), ranges, valid, Pose6::Zero(),
                                  HeadFitOptions{});
  EXPECT_TRUE(MatricesNear(fit.pose, PoseFromRanges(design, ranges), 1e-9));
}

// One side-pair range 20 mm off (an outlier or a ray on a surface the model
// lacks): the side pairs then disagree about y and no pose explains all
// seven ranges; with only five valid ranges nothing is consistent.
TEST_F(HeadShapeTest, RangesNoPoseExplainsAreInconsistent) {
  const models::CameraPlatformDesign& design = models::YumiCameraPlatform();
  std::array<double, 7> ranges = SimulatedRanges(Pose6::Zero());
  std::array<bool, 7> valid;
  valid.fill(true);
  ranges[2] += 0.020;
  HeadPoseEstimator estimator(design, models::YumiHeadShape(), HeadFitOptions{});
  const HeadFit bad = estimator.Estimate(ranges, valid);
  EXPECT_FALSE(bad.consistent);
  EXPECT_GT(bad.residual_rms_m, HeadFitOptions{}.consistent_rms_m);
  ranges[2] -= 0.020;
  valid[0] = valid[6] = false;
  EXPECT_FALSE(estimator.Estimate(ranges, valid).consistent);
}

}  // namespace
}  // namespace testbed::control
