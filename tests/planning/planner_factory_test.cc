// Every offered OMPL planner depends on its seed alone: planning twice with
// one seed, with the process-wide seed sequence moved on in between (as other
// threads, trials or shards would move it), gives the same path and the same
// number of validity checks; and its path is valid. The planners excluded
// for drawing from that sequence are refused by name.

#include "planning/planner_factory.h"

#include <cmath>

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "planning/path_postprocessing.h"

namespace testbed::planning {
namespace {

// A 4-joint box with a wall across the straight line from start to goal.
bool Free(const Eigen::VectorXd& q) { return !(std::abs(q[0]) < 0.3 && std::abs(q[1]) < 0.8); }

PlanResult Plan(PlannerType type, std::uint32_t seed) {
  PlannerOptions options;
  options.type = type;
  options.seed = seed;
  options.max_validity_checks = 200'000;
  options.optimization_checks = 20'000;
  options.rrt_star_iterations = 1000;
  const Eigen::Vector4d start(-0.8, 0.0, -0.8, -0.8), goal(0.8, 0.0, 0.8, 0.8);
  return PlanJointPath(start, goal, Eigen::Vector4d::Constant(-1), Eigen::Vector4d::Constant(1),
                       Free, options);
}

TEST(PlannerFactoryTest, EveryPlannerDependsOnItsSeedAlone) {
  for (const PlannerInfo& p : Planners()) {
    const PlanResult a = Plan(p.type, 11);
    for (int k = 0; k < 23; ++k) ompl::RNG moved;  // the process-wide sequence moves on
    const PlanResult b = Plan(p.type, 11);
    EXPECT_EQ(a.status, b.status) << p.name;
    EXPECT_EQ(a.validity_checks, b.validity_checks) << p.name;
    ASSERT_EQ(a.path.size(), b.path.size()) << p.name;
    for (size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]) << p.name;
    if (!a.solved()) continue;
    for (size_t i = 1; i < a.path.size(); ++i)
      EXPECT_TRUE(SegmentIsValid(a.path[i - 1], a.path[i], 0.02, Free)) << p.name;
  }
}

TEST(PlannerFactoryTest, EveryPlannerSolvesTheWall) {
  // Within the budget each does: one that never would is broken wiring.
  for (const PlannerInfo& p : Planners()) EXPECT_TRUE(Plan(p.type, 3).solved()) << p.name;
}

TEST(PlannerFactoryTest, NamesRoundTripAndExcludedPlannersAreRefused) {
  for (const PlannerInfo& p : Planners()) {
    PlannerType type;
    ASSERT_TRUE(ParsePlannerType(p.name, &type)) << p.name;
    EXPECT_EQ(type, p.type);
    EXPECT_STREQ(PlannerTypeName(type), p.name);
  }
  PlannerType type;
  for (const char* excluded :
       {"prm", "prm_star", "kpiece", "lbkpiece", "bit_star", "informed_rrt_star", "lazy_rrt", "sst"})
    EXPECT_FALSE(ParsePlannerType(excluded, &type)) << excluded;
}

}  // namespace
}  // namespace testbed::planning
