#include "planning/planner_factory.h"

#include <memory>
#include <stdexcept>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>

namespace testbed::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A planner whose own random stream, where it has one, is seeded locally.
template <class P>
class Seeded : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    if constexpr (requires { this->rng_; }) this->rng_.setLocalSeed(seed);
  }
};

template <class P>
ob::PlannerPtr Build(const ob::SpaceInformationPtr& si, const PlannerOptions& options,
                     std::uint32_t seed) {
  auto planner = std::make_shared<Seeded<P>>(si, seed);
  if constexpr (requires { planner->setRange(1.0); }) {
    if (options.range_rad > 0) planner->setRange(options.range_rad);
  }
  if constexpr (requires { planner->setGoalBias(0.05); }) planner->setGoalBias(options.goal_bias);
  return planner;
}

using Factory = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&, const PlannerOptions&,
                                   std::uint32_t);

struct Entry {
  PlannerInfo info;
  Factory make;
};

const std::vector<Entry>& Entries() {
  using T = PlannerType;
  static const std::vector<Entry> entries = {
      {{T::kRrt, "rrt", "RRT", false}, Build<og::RRT>},
      {{T::kRrtConnect, "rrt_connect", "RRTConnect", false}, Build<og::RRTConnect>},
      {{T::kRrtStar, "rrt_star", "RRTstar", true}, Build<og::RRTstar>},
      {{T::kRrtSharp, "rrt_sharp", "RRTsharp", true}, Build<og::RRTsharp>},
      {{T::kRrtXStatic, "rrtx_static", "RRTXstatic", true}, Build<og::RRTXstatic>},
      {{T::kTrrt, "trrt", "TRRT", false}, Build<og::TRRT>},
      {{T::kBiTrrt, "bitrrt", "BiTRRT", false}, Build<og::BiTRRT>},
      {{T::kEst, "est", "EST", false}, Build<og::EST>},
      {{T::kBiEst, "biest", "BiEST", false}, Build<og::BiEST>},
      {{T::kProjEst, "proj_est", "ProjEST", false}, Build<og::ProjEST>},
      {{T::kSbl, "sbl", "SBL", false}, Build<og::SBL>},
      {{T::kPdst, "pdst", "PDST", false}, Build<og::PDST>},
      {{T::kFmtStar, "fmt_star", "FMT", false}, Build<og::FMT>},
      {{T::kBfmtStar, "bfmt_star", "BFMT", false}, Build<og::BFMT>},
  };
  return entries;
}

const Entry& EntryOf(PlannerType type) {
  for (const Entry& e : Entries())
    if (e.info.type == type) return e;
  throw std::invalid_argument("unknown planner type");
}

}  // namespace

const std::vector<PlannerInfo>& Planners() {
  static const std::vector<PlannerInfo> infos = [] {
    std::vector<PlannerInfo> v;
    for (const Entry& e : Entries()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const PlannerInfo& InfoOf(PlannerType type) { return EntryOf(type).info; }

ob::PlannerPtr MakePlanner(const ob::SpaceInformationPtr& si, const PlannerOptions& options,
                           std::uint32_t seed) {
  return EntryOf(options.type).make(si, options, seed);
}

long IterationsOf(const ob::Planner& planner) {
  if (const auto* p = dynamic_cast<const og::RRTstar*>(&planner)) return p->numIterations();
  if (const auto* p = dynamic_cast<const og::RRTXstatic*>(&planner)) return p->numIterations();
  return -1;
}

}  // namespace testbed::planning
