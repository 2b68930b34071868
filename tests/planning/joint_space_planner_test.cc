// OMPL planning on seed 001's task with the whole Panda: RRTConnect solves it
// in every one of 50 seeded runs (the target), results are
// deterministic per seed, and failures come back as statuses with reasons.

#include <random>

#include <gtest/gtest.h>

#include "planning/joint_space_planner.h"
#include "planning/path_postprocessing.h"
#include "planning/seed_task.h"

namespace testbed::planning {
namespace {

class SeedTaskTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { task_ = new SeedTask(MakeSeedTask(0.01)); }
  static void TearDownTestSuite() {
    delete task_;
    task_ = nullptr;
  }
  StateValidityFn Valid() const {
    CollisionWorld* world = task_->world.get();
    return [world](const Eigen::VectorXd& q) { return world->IsCollisionFree(q); };
  }
  static SeedTask* task_;
};
SeedTask* SeedTaskTest::task_ = nullptr;

TEST_F(SeedTaskTest, TheStraightMotionCollidesSoPlanningIsNeeded) {
  EXPECT_TRUE(task_->world->IsCollisionFree(task_->q_start));
  EXPECT_TRUE(task_->world->IsCollisionFree(task_->q_goal));
  EXPECT_FALSE(SegmentIsValid(task_->q_start, task_->q_goal, 0.02, Valid()));
}

// Statistical target of the issue: 100 % of 50 seeded runs (each ~10 ms).
TEST_F(SeedTaskTest, RrtConnectSolvesAllOfFiftySeededRuns) {
  int solved = 0;
  for (std::uint32_t seed = 1; seed <= 50; ++seed) {
    PlannerOptions options;
    options.type = PlannerType::kRrtConnect;
    options.seed = seed;
    const PlanResult r =
        PlanJointPath(task_->q_start, task_->q_goal, task_->q_min, task_->q_max, Valid(), options);
    if (!r.solved()) {
      ADD_FAILURE() << "seed " << seed << ": " << r.message;
      continue;
    }
    ++solved;
    EXPECT_EQ(r.path.front(), task_->q_start);
    EXPECT_EQ(r.path.back(), task_->q_goal);
    // The planner's path is valid at its own resolution.
    for (size_t k = 1; k < r.path.size(); ++k) {
      EXPECT_TRUE(SegmentIsValid(r.path[k - 1], r.path[k], 0.02, Valid())) << "seed " << seed;
    }
  }
  EXPECT_EQ(solved, 50);
}

TEST_F(SeedTaskTest, SameSeedSamePathDifferentSeedDifferentPath) {
  PlannerOptions options;
  options.seed = 17;
  const PlanResult a =
      PlanJointPath(task_->q_start, task_->q_goal, task_->q_min, task_->q_max, Valid(), options);
  const PlanResult b =
      PlanJointPath(task_->q_start, task_->q_goal, task_->q_min, task_->q_max, Valid(), options);
  options.seed = 18;
  const PlanResult c =
      PlanJointPath(task_->q_start, task_->q_goal, task_->q_min, task_->q_max, Valid(), options);
  ASSERT_TRUE(a.solved() && b.solved() && c.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t k = 0; k < a.path.size(); ++k) EXPECT_EQ(a.path[k], b.path[k]);
  EXPECT_EQ(a.validity_checks, b.validity_checks);
  EXPECT_TRUE(a.path.size() != c.path.size() || a.path[1] != c.path[1]);
}

TEST_F(SeedTaskTest, RrtStarStopsOnItsIterationCount) {
  PlannerOptions options;
  options.type = PlannerType::kRrtStar;
  options.rrt_star_iterations = 300;
  options.seed = 3;
  const PlanResult r =
      PlanJointPath(task_->q_start, task_->q_goal, task_->q_min, task_->q_max, Valid(), options);
  // 300 iterations are usually too few for an exact solution here; either
  // way the planner must stop by count, never by time.
  if (r.solved()) {
    EXPECT_NE(r.message.find("300 iterations"), std::string::npos) << r.message;
  } else {
    EXPECT_EQ(r.status, PlanResult::Status::kNoPath);
    EXPECT_NE(r.message.find("300 iterations"), std::string::npos) << r.message;
  }
  EXPECT_LT(r.planning_time_s, options.failsafe_time_s);
}

TEST(JointSpacePlannerTest, InvalidStartGoalAndNoPathAreStatuses) {
  Eigen::VectorXd lo = Eigen::VectorXd::Zero(2), hi = Eigen::VectorXd::Ones(2);
  Eigen::VectorXd a(2), b(2);
  a << 0.1, 0.5;
  b << 0.9, 0.5;
  // A wall across the whole square at x ∈ [0.45, 0.55].
  const StateValidityFn wall = [](const Eigen::VectorXd& q) { return q[0] < 0.45 || q[0] > 0.55; };
  PlannerOptions options;
  options.max_validity_checks = 20000;
  PlanResult r = PlanJointPath(a, b, lo, hi, wall, options);
  EXPECT_EQ(r.status, PlanResult::Status::kNoPath);
  EXPECT_NE(r.message.find("no path"), std::string::npos) << r.message;
  Eigen::VectorXd inside(2);
  inside << 0.5, 0.5;
  EXPECT_EQ(PlanJointPath(inside, b, lo, hi, wall, options).status,
            PlanResult::Status::kInvalidStart);
  EXPECT_EQ(PlanJointPath(a, inside, lo, hi, wall, options).status,
            PlanResult::Status::kInvalidGoal);
  Eigen::VectorXd outside(2);
  outside << 1.5, 0.5;
  EXPECT_EQ(PlanJointPath(a, outside, lo, hi, wall, options).status,
            PlanResult::Status::kInvalidGoal);
  // Without the wall the same query is solved by every planner type.
  const StateValidityFn free = [](const Eigen::VectorXd&) { return true; };
  for (PlannerType type : {PlannerType::kRrt, PlannerType::kRrtConnect, PlannerType::kRrtStar}) {
    options.type = type;
    options.rrt_star_iterations = 200;
    r = PlanJointPath(a, b, lo, hi, free, options);
    EXPECT_TRUE(r.solved()) << PlannerTypeName(type) << ": " << r.message;
  }
}

}  // namespace
}  // namespace testbed::planning
