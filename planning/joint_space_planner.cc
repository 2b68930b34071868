#include "planning/joint_space_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "planning/planner_factory.h"

namespace testbed::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// OMPL's uniform sampler with a local seed instead of one drawn from the
/// process-wide seed generator.
class SeededRealVectorSampler : public ob::RealVectorStateSampler {
 public:
  SeededRealVectorSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// splitmix-style mixing so that consecutive seeds give unrelated streams.
std::uint32_t Mix(std::uint32_t seed, std::uint32_t k) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32) + k + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z) | 1u;  // OMPL treats 0 as "no seed"
}

}  // namespace

bool ParsePlannerType(const std::string& text, PlannerType* type) {
  for (const PlannerInfo& p : Planners()) {
    if (text == p.name) {
      *type = p.type;
      return true;
    }
  }
  return false;
}

const char* PlannerTypeName(PlannerType type) { return InfoOf(type).name; }

std::string PlannerTypeNames(const std::string& separator) {
  std::string names;
  for (const PlannerInfo& p : Planners()) {
    if (!names.empty()) names += separator;
    names += p.name;
  }
  return names;
}

bool PlannerOptions::IsValid(std::string* why) const {
  if (!(range_rad >= 0.0) || !std::isfinite(range_rad)) {
    *why = "range_rad must be ≥ 0";
    return false;
  }
  if (!(goal_bias >= 0.0 && goal_bias <= 1.0)) {
    *why = "goal_bias must be in [0, 1]";
    return false;
  }
  if (!(motion_resolution_rad > 0.0)) {
    *why = "motion_resolution_rad must be positive";
    return false;
  }
  if (rrt_star_iterations < 1 || max_validity_checks < 1 || optimization_checks < 1 ||
      !(failsafe_time_s > 0.0)) {
    *why =
        "rrt_star_iterations, optimization_checks, max_validity_checks and failsafe_time_s must "
        "be positive";
    return false;
  }
  return true;
}

void InitOmplOnce(std::uint32_t global_seed) {
  static std::once_flag once;
  std::call_once(once, [global_seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(global_seed);
  });
}

PlanResult PlanJointPath(const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                         const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max,
                         const StateValidityFn& is_valid, const PlannerOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("PlanJointPath: " + why);
  const int n = static_cast<int>(q_min.size());
  if (n < 1 || q_max.size() != n || q_start.size() != n || q_goal.size() != n) {
    throw std::invalid_argument("PlanJointPath: start, goal and limits must have the same size");
  }
  InitOmplOnce();
  PlanResult result;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  char buf[256];
  for (int i = 0; i < n; ++i) {
    if (q_start[i] < q_min[i] || q_start[i] > q_max[i] || q_goal[i] < q_min[i] ||
        q_goal[i] > q_max[i]) {
      std::snprintf(buf, sizeof(buf),
                    "joint %d of the %s (%.4f rad) is outside its limits [%.4f, %.4f]", i + 1,
                    (q_start[i] < q_min[i] || q_start[i] > q_max[i]) ? "start" : "goal",
                    (q_start[i] < q_min[i] || q_start[i] > q_max[i]) ? q_start[i] : q_goal[i],
                    q_min[i], q_max[i]);
      result.status = (q_start[i] < q_min[i] || q_start[i] > q_max[i])
                          ? PlanResult::Status::kInvalidStart
                          : PlanResult::Status::kInvalidGoal;
      result.message = buf;
      return result;
    }
  }
  if (!is_valid(q_start)) {
    result.status = PlanResult::Status::kInvalidStart;
    result.message = "the start configuration is in collision";
    return result;
  }
  if (!is_valid(q_goal)) {
    result.status = PlanResult::Status::kInvalidGoal;
    result.message = "the goal configuration is in collision";
    return result;
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned>(i), q_min[i]);
    bounds.setHigh(static_cast<unsigned>(i), q_max[i]);
  }
  space->setBounds(bounds);
  auto sampler_count = std::make_shared<std::uint32_t>(0);
  const std::uint32_t seed = options.seed;
  space->setStateSamplerAllocator(
      [sampler_count, seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
        return std::make_shared<SeededRealVectorSampler>(s, Mix(seed, 1000 + (*sampler_count)++));
      });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  long checks = 0;
  Eigen::VectorXd q(n);
  si->setStateValidityChecker([&](const ob::State* state) {
    ++checks;
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < n; ++i) q[i] = v[i];
    return is_valid(q);
  });
  si->setStateValidityCheckingResolution(options.motion_resolution_rad / space->getMaximumExtent());
  si->setup();
  // The planners that work on a projection (ProjEST, SBL, PDST)
  // get the first two joints: OMPL's default for more than two dimensions
  // is a random projection drawn from the process-wide seed sequence.
  auto projection = std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(
      space.get(), std::vector<unsigned>{0, static_cast<unsigned>(std::min(n, 2) - 1)});
  projection->setup();
  space->registerDefaultProjection(projection);

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int i = 0; i < n; ++i) {
    start[static_cast<unsigned>(i)] = q_start[i];
    goal[static_cast<unsigned>(i)] = q_goal[i];
  }
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  const ob::PlannerPtr planner = MakePlanner(si, options, Mix(seed, 1));
  const bool rrt_star = options.type == PlannerType::kRrtStar;
  const bool anytime = InfoOf(options.type).anytime_optimizing;
  planner->setProblemDefinition(pdef);
  planner->setup();

  bool timed_out = false;
  const long budget = checks + options.max_validity_checks;
  long first_solution_checks = -1;
  const ob::PlannerTerminationCondition ptc([&] {
    if (checks >= budget) return true;
    if (rrt_star && IterationsOf(*planner) >= options.rrt_star_iterations) return true;
    if (anytime && !rrt_star) {
      if (first_solution_checks < 0 && pdef->hasExactSolution()) first_solution_checks = checks;
      if (first_solution_checks >= 0 &&
          checks - first_solution_checks >= options.optimization_checks)
        return true;
    }
    if (elapsed() > options.failsafe_time_s) {
      timed_out = true;
      return true;
    }
    return false;
  });
  planner->solve(ptc);
  result.planning_time_s = elapsed();
  result.validity_checks = checks;

  if (timed_out) {
    result.status = PlanResult::Status::kTimeout;
    std::snprintf(buf, sizeof(buf),
                  "%s hit the failsafe time limit of %.1f s after %ld validity checks (raise "
                  "failsafe_time_s or lower the budget)",
                  PlannerTypeName(options.type), options.failsafe_time_s, checks);
    result.message = buf;
    return result;
  }
  if (!pdef->hasExactSolution()) {
    result.status = PlanResult::Status::kNoPath;
    if (rrt_star && checks < budget) {
      std::snprintf(buf, sizeof(buf), "rrt_star found no path to the goal in %d iterations",
                    options.rrt_star_iterations);
    } else {
      std::snprintf(buf, sizeof(buf), "%s found no path to the goal within %ld validity checks",
                    PlannerTypeName(options.type), options.max_validity_checks);
    }
    result.message = buf;
    return result;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (const ob::State* s : path->getStates()) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    result.path.emplace_back(Eigen::Map<const Eigen::VectorXd>(v, n));
  }
  result.status = PlanResult::Status::kSolved;
  std::snprintf(
      buf, sizeof(buf), "%s: %zu waypoints, %ld validity checks%s", PlannerTypeName(options.type),
      result.path.size(), checks,
      rrt_star ? (", " + std::to_string(IterationsOf(*planner)) + " iterations").c_str() : "");
  result.message = buf;
  return result;
}

}  // namespace testbed::planning
