#include "runner/steps/calibration/pose_tour.h"
#include "runner/steps/step_failure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace testbed::runner {
namespace {

// Time-like distance: the slowest joint's travel at its speed limit.
double TravelTime(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                  const Eigen::VectorXd& dq_max) {
  return ((a - b).cwiseAbs().array() / dq_max.array()).maxCoeff();
}

// True if the straight joint-space move from a to b collides anywhere (checked
// every degree of the largest joint travel).
bool MoveCollides(NominalCell& cell, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  constexpr double kStep = 3.14159265358979323846 / 180.0;
  const int steps = std::max(1, static_cast<int>(std::ceil((a - b).cwiseAbs().maxCoeff() / kStep)));
  for (int k = 1; k < steps; ++k) {
    if (cell.Collides(a + (b - a) * (static_cast<double>(k) / steps))) return true;
  }
  return false;
}

}  // namespace

std::optional<PoseSetSpec> ReadPoseSetSpec(MapReader& r, const std::string& key) {
  const std::optional<YamlValue> block = r.Optional(key);
  if (!block) return std::nullopt;
  MapReader b(*block);
  PoseSetSpec spec;
  spec.poses = static_cast<int>(b.Required("poses").AsInteger(Range::Between(2, 5000)));
  const std::string ranges = b.String("ranges", "swept");
  if (ranges == "full") {
    spec.ranges = PoseSetSpec::Ranges::kFull;
  } else if (ranges != "swept") {
    b.Required("ranges").Fail("expected 'swept' or 'full', got '" + ranges + "'");
  }
  spec.speed_fraction = b.Number("speed_percent", 50.0, Range::Between(0.01, 100)) / 100.0;
  b.Finish();
  return spec;
}

PoseTour PlanPoseTour(NominalCell& cell, int count, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi, const Eigen::VectorXd& start,
                      const Eigen::VectorXd& home, const Eigen::VectorXd& dq_max,
                      std::mt19937_64& rng, const std::string& what) {
  PoseTour tour;
  std::vector<CandidatePose> drawn = cell.Draw(count, 200 * count, lo, hi, rng, &tour.stats);
  if (static_cast<int>(drawn.size()) < count) {
    throw StepFailure(what + ": only " + std::to_string(drawn.size()) + " of " +
                      std::to_string(count) + " poses found in " +
                      std::to_string(tour.stats.drawn) + " draws (" +
                      std::to_string(tour.stats.colliding) + " colliding, " +
                      std::to_string(tour.stats.invisible) +
                      " hidden from the tracker): widen the ranges or move the tracker");
  }
  std::vector<bool> used(drawn.size(), false);
  Eigen::VectorXd at = start;
  for (size_t visit = 0; visit < drawn.size(); ++visit) {
    size_t best = 0;
    double best_time = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < drawn.size(); ++k) {
      if (used[k]) continue;
      const double t = TravelTime(at, drawn[k].q, dq_max);
      if (t < best_time) {
        best_time = t;
        best = k;
      }
    }
    used[best] = true;
    const Eigen::VectorXd& q = drawn[best].q;
    bool via_home = false;
    if (MoveCollides(cell, at, q)) {
      // Through home, if both legs are free; else the pose is left out.
      if (MoveCollides(cell, at, home) || MoveCollides(cell, home, q)) {
        ++tour.unreachable;
        continue;
      }
      via_home = true;
    }
    tour.via_home.push_back(via_home);
    tour.poses.push_back(q);
    at = q;
  }
  return tour;
}

}  // namespace testbed::runner
