// The virtual laser tracker: unbiased readings whose scatter matches the
// specified spherical noise, the line of sight, the static reflector's
// acceptance cone, seeded determinism, and the systematic errors a real
// instrument adds (ADM offset, range scale, encoder second harmonics).

#include <cmath>

#include <gtest/gtest.h>

#include "models/kinematics/elementary_transforms.h"
#include "sim/laser_tracker.h"
#include "sim/world.h"
#include "tests/mujoco_test_fixture.h"

namespace testbed::sim {
namespace {

World MakeWorld(std::vector<WorldObject> objects = {}) {
  World::Options options;
  options.mjcf_path = std::string(TESTBED_MODELS_DIR) + "/panda.xml";
  options.objects = std::move(objects);
  return World(options);
}

int Site(const World& world, const char* name) {
  return mj_name2id(world.model(), mjOBJ_SITE, name);
}

const Eigen::Isometry3d kFacingPanda = models::PoseFromXyzRpy({2.2, 1.0, 0.7}, {0.0, 0.0, 3.5});

LaserTrackerOptions ActiveTarget() {
  LaserTrackerOptions o;
  o.reflector = ReflectorType::kActiveTarget;
  return o;
}

// Code holding a tracker (every estimator that measures) cannot learn where
// the station really stands: the true pose has no getter, and the options an
// estimator reads for the noise carry no pose. Checked at compile time.
template <class T>
concept ExposesStation = requires(const T& t) {
  t.X_WS();
}
|| requires(const T& t) { t.options().X_WS; }
|| requires(const T& t) { t.station(); };
static_assert(!ExposesStation<LaserTracker>);

// Fails the test on any MuJoCo warning.
class LaserTrackerTest : public testbed::testing::MujocoTest {};

TEST_F(LaserTrackerTest, ScatterMatchesTheSpecifiedCovariance) {
  World world = MakeWorld();
  LaserTracker tracker(kFacingPanda, ActiveTarget(), 1);
  const int site = Site(world, "panda_reflector1");
  const Eigen::Vector3d p_W(Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * site));
  const Eigen::Vector3d p_S = kFacingPanda.inverse() * p_W;
  const int n = 4000;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const TrackerReading r = tracker.Measure(world, site);
    ASSERT_TRUE(r.ok());
    const Eigen::Vector3d e = r.Cartesian() - p_S;
    mean += e;
    scatter += e * e.transpose();
  }
  mean /= n;
  scatter /= n;
  const Eigen::Matrix3d expected = CartesianCovariance(tracker.options(), p_S);
  // The 3-D RMS noise at ~2.5 m is ~6.5 µm (1.5 ppm, 1.5 µrad).
  EXPECT_NEAR(std::sqrt(expected.trace()), 6.5e-6, 1.0e-6);
  // Unbiased: the mean of n readings lies within 4 standard errors.
  for (int a = 0; a < 3; ++a)
    EXPECT_LT(std::abs(mean[a]), 4.0 * std::sqrt(expected(a, a) / n)) << a;
  // The sample covariance of n Gaussian readings is within ~4·√(2/n) ≈ 9 %.
  EXPECT_NEAR(scatter.trace() / expected.trace(), 1.0, 0.09);
}

TEST_F(LaserTrackerTest, BlockedBeamGivesNoReadingAndIsCounted) {
  // A wall between the station and the robot.
  WorldObject wall;
  wall.name = "wall";
  wall.shape = ObjectShape::kBox;
  wall.size_m = {0.02, 1.5, 1.5};
  wall.position_m = {1.2, 0.5, 0.7};
  wall.rpy_rad = {0.0, 0.0, 3.5 - 3.14159265};
  World world = MakeWorld({wall});
  LaserTracker tracker(kFacingPanda, ActiveTarget(), 1);
  const TrackerReading r = tracker.Measure(world, Site(world, "panda_reflector1"));
  EXPECT_EQ(r.status, TrackerReading::Status::kBlocked);
  EXPECT_EQ(tracker.blocked_count(), 1);
}

TEST_F(LaserTrackerTest, StaticReflectorHasAnAcceptanceCone) {
  World world = MakeWorld();
  LaserTrackerOptions options = ActiveTarget();
  options.reflector = ReflectorType::kStaticReflector;
  // Station straight along reflector 1's normal: accepted; then 60° off it.
  const int site = Site(world, "panda_reflector1");
  const Eigen::Vector3d p(Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * site));
  const Eigen::Vector3d normal(world.data()->site_xmat[9 * site + 2],
                               world.data()->site_xmat[9 * site + 5],
                               world.data()->site_xmat[9 * site + 8]);
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translation() = p + 2.0 * normal;
  LaserTracker along(X_WS, options, 1);
  EXPECT_EQ(along.Measure(world, site).status, TrackerReading::Status::kOk);
  const Eigen::Vector3d side = normal.unitOrthogonal();
  X_WS.translation() = p + 2.0 * (0.5 * normal + 0.866 * side);
  LaserTracker off(X_WS, options, 1);
  const TrackerReading r = off.Measure(world, site);
  EXPECT_NE(r.status, TrackerReading::Status::kOk);
  EXPECT_EQ(off.outside_acceptance_count() + off.blocked_count(), 1);
}

TEST_F(LaserTrackerTest, SameSeedSameReadings) {
  World world = MakeWorld();
  LaserTracker a(kFacingPanda, ActiveTarget(), 42);
  LaserTracker b(kFacingPanda, ActiveTarget(), 42);
  const int site = Site(world, "panda_reflector2");
  for (int i = 0; i < 5; ++i) {
    const TrackerReading ra = a.Measure(world, site);
    const TrackerReading rb = b.Measure(world, site);
    EXPECT_EQ(ra.distance_m, rb.distance_m);
    EXPECT_EQ(ra.azimuth_rad, rb.azimuth_rad);
  }
}

// With the same seed, the readings of an instrument with systematic errors
// differ from the ideal one's by exactly the modelled terms (the noise
// draws are the same).
TEST_F(LaserTrackerTest, SystematicErrorsShiftEachReadingByTheirModel) {
  World world = MakeWorld();
  TrackerSystematics e;
  e.distance_offset_m = 12e-6;
  e.scale_ppm = 0.8;
  e.azimuth_error_rad = 5e-6;
  e.azimuth_phase_rad = 0.3;
  e.elevation_error_rad = 4e-6;
  e.elevation_phase_rad = -1.1;
  LaserTracker ideal(kFacingPanda, ActiveTarget(), 7);
  LaserTracker real(kFacingPanda, ActiveTarget(), 7, e);
  const int site = Site(world, "panda_reflector1");
  const Eigen::Vector3d p_W(Eigen::Map<const Eigen::Vector3d>(world.data()->site_xpos + 3 * site));
  const Eigen::Vector3d p_S = kFacingPanda.inverse() * p_W;
  const double r = p_S.norm(), azimuth = std::atan2(p_S.y(), p_S.x());
  const double elevation = std::asin(p_S.z() / r);
  for (int i = 0; i < 3; ++i) {
    const TrackerReading a = ideal.Measure(world, site), b = real.Measure(world, site);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_NEAR(b.distance_m - a.distance_m, 0.8e-6 * r + 12e-6, 1e-12);
    EXPECT_NEAR(b.azimuth_rad - a.azimuth_rad, 5e-6 * std::sin(2 * azimuth + 0.3), 1e-15);
    EXPECT_NEAR(b.elevation_rad - a.elevation_rad, 4e-6 * std::sin(2 * elevation - 1.1), 1e-15);
  }
}

}  // namespace
}  // namespace testbed::sim
