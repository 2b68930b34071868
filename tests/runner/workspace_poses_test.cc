// Multi-joint pose sets for the KR5 studies: drawn inside the box, free of
// collisions, ordered so that consecutive moves are short; a set the tracker
// cannot see, or a malformed block, is refused with a message that says why.

#include "runner/steps/calibration/pose_tour.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "models/description/robot_catalog.h"
#include "tests/mujoco_test_fixture.h"
#include "tests/runner/cli_runner.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

NominalCell Kr5Cell(const Eigen::Vector3d& tracker_at) {
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.translation() = tracker_at;
  sim::LaserTrackerOptions spec;
  spec.reflector = sim::ReflectorType::kActiveTarget;
  return NominalCell(std::string(TESTBED_MODELS_DIR) + "/kr5.xml", {}, models::Kr5(), 1, X_WS,
                     spec);
}

class PoseTourTest : public testbed::testing::MujocoTest {};

TEST_F(PoseTourTest, PosesStayInTheBoxAndAreVisitedNearestFirst) {
  NominalCell cell = Kr5Cell(Eigen::Vector3d(2.0, 1.2, 1.0));
  const models::RobotDescription& kr5 = models::Kr5();
  const Eigen::VectorXd lo = kr5.q_home_rad.array() - 40 * kDeg;
  const Eigen::VectorXd hi = kr5.q_home_rad.array() + 40 * kDeg;
  std::mt19937_64 rng(4);
  const PoseTour tour =
      PlanPoseTour(cell, 40, lo, hi, kr5.q_home_rad, kr5.q_home_rad, kr5.dq_max_rad_s, rng, "test");
  ASSERT_EQ(tour.poses.size() + static_cast<size_t>(tour.unreachable), 40u);
  ASSERT_EQ(tour.via_home.size(), tour.poses.size());
  double tour_time = 0.0;
  Eigen::VectorXd at = kr5.q_home_rad;
  for (const Eigen::VectorXd& q : tour.poses) {
    EXPECT_TRUE((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all());
    EXPECT_FALSE(cell.Collides(q));
    tour_time += ((q - at).cwiseAbs().array() / kr5.dq_max_rad_s.array()).maxCoeff();
    at = q;
  }
  // The drawn order (same stream) is a random tour; nearest-first is shorter.
  std::mt19937_64 again(4);
  CandidateStats stats;
  const std::vector<CandidatePose> drawn = cell.Draw(40, 8000, lo, hi, again, &stats);
  double random_time = 0.0;
  at = kr5.q_home_rad;
  for (const CandidatePose& c : drawn) {
    random_time += ((c.q - at).cwiseAbs().array() / kr5.dq_max_rad_s.array()).maxCoeff();
    at = c.q;
  }
  EXPECT_LT(tour_time, 0.7 * random_time);
}

TEST_F(PoseTourTest, ATrackerThatSeesNothingIsRefusedWithTheCounts) {
  // 100 m away: beyond the tracker's 15 m range from every pose.
  NominalCell cell = Kr5Cell(Eigen::Vector3d(100.0, 0.0, 1.0));
  const models::RobotDescription& kr5 = models::Kr5();
  std::mt19937_64 rng(5);
  try {
    PlanPoseTour(cell, 10, kr5.q_min_rad, kr5.q_max_rad, kr5.q_home_rad, kr5.q_home_rad,
                 kr5.dq_max_rad_s, rng, "workspace_validation");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("workspace_validation: only 0 of 10 poses found in 2000 draws"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("hidden from the tracker"), std::string::npos) << what;
  }
}

// The circle point step's nominal target comes from the nominal model, not
// a constant: for the KR5 the seed's 100 mm / 30 mm offset on the flange
// (models/kr5/chain.xml), to 1e-12 (two site poses composed); a site the
// model lacks is an error, not a zero offset.
TEST_F(PoseTourTest, TheNominalTargetIsTheModelsSiteOnTheFlange) {
  NominalCell cell = Kr5Cell(Eigen::Vector3d(2.0, 1.2, 1.0));
  const Eigen::Vector3d p = cell.SiteInFlange("kr5_target");
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.03, 1e-12);
  EXPECT_THROW(cell.SiteInFlange("no_such_site"), std::runtime_error);
}

TEST(WorkspaceValidationBlockTest, MalformedBlocksAreLocated) {
  const std::string file = std::string(TESTBED_SCENARIOS_DIR) + "/kr5_circle_point_test2.yaml";
  const testing::CommandResult ranges = testing::RunCli(
      "validate " + file +
      " --set 'steps.circle_point.workspace_validation={poses: 30, ranges: sideways}'");
  EXPECT_EQ(ranges.exit_code, 2) << ranges.output;
  EXPECT_NE(ranges.output.find("expected 'swept' or 'full', got 'sideways'"), std::string::npos)
      << ranges.output;
  const testing::CommandResult poses = testing::RunCli(
      "validate " + file + " --set 'steps.circle_point.workspace_validation={poses: 1}'");
  EXPECT_EQ(poses.exit_code, 2) << poses.output;
  EXPECT_NE(poses.output.find("poses"), std::string::npos) << poses.output;
  const testing::CommandResult unknown = testing::RunCli(
      "validate " + file + " --set 'steps.circle_point.workspace_validation={poses: 30, pose: 3}'");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("pose"), std::string::npos) << unknown.output;
}

}  // namespace
}  // namespace testbed::runner
