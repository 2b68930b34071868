#include "planning/motion_pipeline.h"

namespace testbed::planning {

MotionSummary PlanMotion(const models::KinematicChain& chain, const MotionRequest& request,
                         const StateValidityFn& is_valid, std::mt19937_64& ik_rng,
                         std::mt19937_64& shortcut_rng) {
  MotionSummary s;
  s.ik_start = SolveIk(chain, request.q_min, request.q_max, request.X_start, request.q_seed, ik_rng,
                       {}, is_valid);
  if (!s.ik_start.success) {
    s.status = MotionSummary::Status::kStartUnreachable;
    s.message = s.ik_start.message;
    return s;
  }
  s.ik_goal = SolveIk(chain, request.q_min, request.q_max, request.X_goal, s.ik_start.q, ik_rng, {},
                      is_valid);
  if (!s.ik_goal.success) {
    s.status = MotionSummary::Status::kGoalUnreachable;
    s.message = s.ik_goal.message;
    return s;
  }
  s.plan = PlanJointPath(s.ik_start.q, s.ik_goal.q, request.q_min, request.q_max, is_valid,
                         request.planner);
  s.message = s.plan.message;
  if (s.plan.status == PlanResult::Status::kTimeout) {
    s.status = MotionSummary::Status::kTimeout;
    return s;
  }
  if (!s.plan.solved()) {
    s.status = MotionSummary::Status::kNoPath;
    return s;
  }
  s.shortcut = ShortcutPath(s.plan.path, is_valid, shortcut_rng, request.shortcut);
  s.smooth = BezierSmooth(s.shortcut, is_valid, request.bezier, &s.bezier);
  s.timed = TimeParameterize(s.smooth, request.dq_max, request.ddq_max, request.timing);
  s.status = MotionSummary::Status::kSolved;
  return s;
}

}  // namespace testbed::planning
