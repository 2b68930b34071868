#pragma once
// The OMPL 1.5 geometric planners the testbed offers, built with every random
// stream they own seeded locally, so that a plan depends only on its seed:
// never on the process-wide seed sequence, hence not on which thread, trial
// order or shard ran it. OMPL planners whose classes draw from that sequence
// in 1.5 are not offered (their results would differ between `-j 1` and
// `-j 2`, or between a study and its shards): informed RRT*, SORRT*, LBT-RRT,
// KPIECE1, BKPIECE1, LBKPIECE1, STRIDE, LazyPRM, LazyPRM*, BIT*, ABIT*, AIT* (random
// draws inside their discretisations, informed samplers or nearest-neighbour
// structures), PRM, PRM* (they search the roadmap for a solution on a
// second thread), LazyRRT (it checks validity only once a path reaches the
// goal, so no budget of validity checks bounds it: only the wall clock) and
// SST (1.5's does not free the states of the motions it prunes: a leak on
// every plan, which LeakSanitizer reports).
// tests/planning/planner_factory_test.cc checks each offered planner against the moved sequence.

#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "planning/joint_space_planner.h"

namespace testbed::planning {

struct PlannerInfo {
  PlannerType type;
  const char* name;       ///< as a scenario names it: "rrt_connect"
  const char* ompl_name;  ///< OMPL's class: "RRTConnect"
  /// Asymptotically (near-)optimal and anytime: it improves its path until
  /// told to stop (PlannerOptions::optimization_checks, RRT*'s iterations).
  bool anytime_optimizing;
};

/// Every offered planner, in the order of PlannerType.
const std::vector<PlannerInfo>& Planners();
const PlannerInfo& InfoOf(PlannerType type);

/// The planner, its own random streams seeded from `seed`, range and goal
/// bias applied where it has them.
ompl::base::PlannerPtr MakePlanner(const ompl::base::SpaceInformationPtr& si,
                                   const PlannerOptions& options, std::uint32_t seed);

/// OMPL's iteration count for planners that keep one (RRT*, RRT#, RRTX), else -1.
long IterationsOf(const ompl::base::Planner& planner);

}  // namespace testbed::planning
