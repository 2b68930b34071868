#include "calib/pose_selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "calib/d_optimal_design.h"
#include "calib/test_pose_design.h"

namespace testbed::calib {
namespace {

// Criterion to minimise for a design with information M (and its inverse).
using Score = double (*)(const Eigen::MatrixXd& M, const Eigen::MatrixXd& W);

double NegLogDet(const Eigen::MatrixXd& M, const Eigen::MatrixXd&) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return -2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

double TraceWMinv(const Eigen::MatrixXd& M, const Eigen::MatrixXd& W) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return (llt.solve(W)).trace();
}

Eigen::MatrixXd Information(const std::vector<Eigen::MatrixXd>& J, const std::vector<int>& set) {
  const Eigen::Index P = J.front().cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(P, P);
  for (int i : set)
    M.noalias() += J[static_cast<size_t>(i)].transpose() * J[static_cast<size_t>(i)];
  return M;
}

// in[c] = 1 iff candidate c is in `set`.
std::vector<char> Membership(int n, const std::vector<int>& set) {
  std::vector<char> in(static_cast<size_t>(n), 0);
  for (const int i : set) in[static_cast<size_t>(i)] = 1;
  return in;
}

// The start design's information; a random start may be singular for small
// N: regularise the start only.
Eigen::MatrixXd StartInformation(const std::vector<Eigen::MatrixXd>& J, const Eigen::MatrixXd& W,
                                 bool d_optimal, const std::vector<int>& set) {
  Eigen::MatrixXd M = Information(J, set);
  const Score score = d_optimal ? &NegLogDet : &TraceWMinv;
  if (!std::isfinite(score(M, W)))
    M += 1e-12 * M.diagonal().maxCoeff() * Eigen::MatrixXd::Identity(M.rows(), M.cols());
  return M;
}

// Sorts the selection and scores it on a fresh factorisation; throws if the
// design cannot identify every parameter.
void Finish(const std::vector<Eigen::MatrixXd>& J, const Eigen::MatrixXd& W, bool d_optimal,
            PoseSelection* result) {
  std::vector<int>& set = result->selected;
  std::sort(set.begin(), set.end());
  const Eigen::MatrixXd M = Information(J, set);
  result->criterion = d_optimal ? -NegLogDet(M, W) : TraceWMinv(M, W);
  if (!std::isfinite(result->criterion)) {
    long equations = 0;
    for (const int c : set) equations += J[static_cast<size_t>(c)].rows();
    const Eigen::Index rank = Eigen::FullPivLU<Eigen::MatrixXd>(M).rank();
    throw std::invalid_argument(
        "the " + std::to_string(set.size()) + " selected poses (" + std::to_string(equations) +
        " equations) identify " + std::to_string(rank) + " of the " + std::to_string(M.cols()) +
        " parameters (" + std::to_string(J.size()) +
        " candidates): more poses, or candidates that move every parameter, are needed");
  }
}

// Generic exchange: for each selected pose, remove it and put back the
// candidate that minimises the criterion (possibly itself). Uses rank-k
// updates: for adding U = J_jᵀ to M,
//   log det(M + UUᵀ) = log det M + log det(I + Uᵀ M⁻¹ U)
//   tr(W (M + UUᵀ)⁻¹) = tr(W M⁻¹) − tr((I + Uᵀ M⁻¹ U)⁻¹ Uᵀ M⁻¹ W M⁻¹ U)
PoseSelection Exchange(const std::vector<Eigen::MatrixXd>& J, const Eigen::MatrixXd& W,
                       bool d_optimal, const PoseSelectionOptions& options) {
  const int n = static_cast<int>(J.size());
  PoseSelection result = SelectRandom(n, options);  // the start; throws if n < poses
  std::vector<int>& set = result.selected;
  std::vector<char> in = Membership(n, set);
  Eigen::MatrixXd M = StartInformation(J, W, d_optimal, set);
  for (result.sweeps = 0; result.sweeps < options.max_sweeps; ++result.sweeps) {
    bool changed = false;
    for (size_t s = 0; s < set.size(); ++s) {
      const int out = set[s];
      const Eigen::MatrixXd M_minus =
          M - J[static_cast<size_t>(out)].transpose() * J[static_cast<size_t>(out)];
      const Eigen::LLT<Eigen::MatrixXd> llt(M_minus);
      if (llt.info() != Eigen::Success) continue;  // this pose is essential
      const Eigen::MatrixXd Minv = llt.solve(Eigen::MatrixXd::Identity(M.rows(), M.cols()));
      const Eigen::MatrixXd G = d_optimal ? Eigen::MatrixXd() : Eigen::MatrixXd(Minv * W * Minv);
      auto gain = [&](int candidate) {
        const Eigen::MatrixXd& Jc = J[static_cast<size_t>(candidate)];
        Eigen::MatrixXd S = Jc * Minv * Jc.transpose();  // Uᵀ M⁻¹ U
        S.diagonal().array() += 1.0;
        if (d_optimal) return std::log(S.determinant());
        return (S.llt().solve(Jc * G * Jc.transpose())).trace();
      };
      // Larger gain is better for both criteria; an exchange must improve by
      // more than rounding, so the loop cannot cycle.
      int best = out;
      double best_gain = gain(out);
      const double threshold = 1e-9 * std::abs(best_gain);
      for (int c = 0; c < n; ++c) {
        if (in[static_cast<size_t>(c)]) continue;
        const double g = gain(c);
        if (g > best_gain + threshold) {
          best_gain = g;
          best = c;
        }
      }
      if (best != out) {
        in[static_cast<size_t>(out)] = 0;
        in[static_cast<size_t>(best)] = 1;
        set[s] = best;
        M = M_minus + J[static_cast<size_t>(best)].transpose() * J[static_cast<size_t>(best)];
        ++result.exchanges;
        changed = true;
      }
    }
    if (!changed) break;
  }
  Finish(J, W, d_optimal, &result);
  return result;
}

// The sweeps of an exchange whose design is kept by low-rank updates
// (DOptimalDesign, TestPoseDesign): the same decisions as Exchange, but it
// stops once every pose has been tried against the design as it now is (all
// but the last one taken in, which was just the best for its slot), where
// Exchange goes on to a whole sweep that changes nothing. `best_for(out, in,
// &best)` finds the replacement of selected pose `out` (itself if none is
// better by more than rounding), false if the pose is essential.
template <typename Design, typename BestFor>
void SweepWithRankUpdates(const PoseSelectionOptions& options, Design* design, BestFor best_for,
                          PoseSelection* result) {
  std::vector<int>& set = result->selected;
  const int n = design->num_candidates();
  std::vector<char> in = Membership(n, set);
  const size_t stable_after = std::max<size_t>(set.size() - 1, 1);
  size_t unchanged = 0;  // removals tried in a row without an exchange
  for (int sweep = 0; sweep < options.max_sweeps && design->IsValid() && unchanged < stable_after;
       ++sweep) {
    if (sweep > 0) design->Refresh();  // no drift across sweeps
    bool changed = false;
    for (size_t s = 0; s < set.size() && unchanged < stable_after; ++s) {
      const int out = set[s];
      ++unchanged;
      int best = out;
      if (!best_for(out, in, &best)) continue;  // essential pose
      if (best != out) {
        in[static_cast<size_t>(out)] = 0;
        in[static_cast<size_t>(best)] = 1;
        set[s] = best;
        design->Swap(out, best);
        ++result->exchanges;
        unchanged = 0;
        changed = true;
      }
    }
    if (changed) ++result->sweeps;  // counted as Exchange counts them
  }
}

// As in Exchange: an exchange must improve by more than rounding.
constexpr double kRelativeThreshold = 1e-9;

// D-optimal exchange with the low-rank updates of DOptimalDesign, O(k²·p)
// per trial swap.
PoseSelection RankUpdateExchange(const std::vector<Eigen::MatrixXd>& J,
                                 const PoseSelectionOptions& options) {
  PoseSelection result = SelectRandom(static_cast<int>(J.size()), options);  // throws if too few
  DOptimalDesign design(J, StartInformation(J, Eigen::MatrixXd(), true, result.selected));
  Eigen::VectorXd gains;
  const auto best_for = [&](int out, const std::vector<char>& in, int* best) {
    if (!design.RemovalGains(out, &gains, kRelativeThreshold)) return false;
    double best_gain = gains[out];
    const double threshold = kRelativeThreshold * std::abs(best_gain);
    for (int c = 0; c < gains.size(); ++c) {
      if (in[static_cast<size_t>(c)]) continue;
      if (gains[c] > best_gain + threshold) {
        best_gain = gains[c];
        *best = c;
      }
    }
    return true;
  };
  SweepWithRankUpdates(options, &design, best_for, &result);
  Finish(J, Eigen::MatrixXd(), true, &result);
  return result;
}

// The test-pose exchange with the low-rank updates of TestPoseDesign.
PoseSelection RankUpdateTestPoseExchange(const std::vector<Eigen::MatrixXd>& J,
                                         const Eigen::MatrixXd& W,
                                         const PoseSelectionOptions& options) {
  PoseSelection result = SelectRandom(static_cast<int>(J.size()), options);  // throws if too few
  TestPoseDesign design(J, W, StartInformation(J, W, false, result.selected));
  const auto best_for = [&](int out, const std::vector<char>& in, int* best) {
    double best_gain = 0.0;
    return design.BestReplacement(out, in, kRelativeThreshold, best, &best_gain);
  };
  SweepWithRankUpdates(options, &design, best_for, &result);
  Finish(J, W, false, &result);
  return result;
}

}  // namespace

PoseSelection SelectRandom(int num_candidates, const PoseSelectionOptions& options) {
  if (num_candidates < options.num_poses) {
    throw std::invalid_argument("only " + std::to_string(num_candidates) +
                                " usable candidate poses for " + std::to_string(options.num_poses) +
                                " measurement poses");
  }
  std::vector<int> all(static_cast<size_t>(num_candidates));
  std::iota(all.begin(), all.end(), 0);
  std::mt19937_64 rng(options.seed);
  // Partial Fisher–Yates with our own draws: std::shuffle's use of the
  // engine is implementation-defined, this is not.
  for (int i = 0; i < options.num_poses; ++i) {
    const std::uint64_t span = static_cast<std::uint64_t>(num_candidates - i);
    const int j = i + static_cast<int>(rng() % span);
    std::swap(all[static_cast<size_t>(i)], all[static_cast<size_t>(j)]);
  }
  PoseSelection result;
  result.selected.assign(all.begin(), all.begin() + options.num_poses);
  std::sort(result.selected.begin(), result.selected.end());
  return result;
}

PoseSelection SelectDOptimal(const std::vector<Eigen::MatrixXd>& candidate_jacobians,
                             const PoseSelectionOptions& options) {
  for (const Eigen::MatrixXd& Jc : candidate_jacobians) {
    if (Jc.rows() > DOptimalDesign::kMaxRowsPerCandidate)
      return Exchange(candidate_jacobians, Eigen::MatrixXd(), true, options);
  }
  return RankUpdateExchange(candidate_jacobians, options);
}

PoseSelection SelectDOptimalByRefactorisation(
    const std::vector<Eigen::MatrixXd>& candidate_jacobians, const PoseSelectionOptions& options) {
  return Exchange(candidate_jacobians, Eigen::MatrixXd(), true, options);
}

// W = Σ_t J_tᵀ J_t over the test poses, per test point.
static Eigen::MatrixXd TestPoseWeight(const std::vector<Eigen::MatrixXd>& candidate_jacobians,
                                      const std::vector<Eigen::MatrixXd>& test_jacobians) {
  if (test_jacobians.empty())
    throw std::invalid_argument("the test-pose criterion needs test poses");
  const Eigen::Index P = candidate_jacobians.front().cols();
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(P, P);
  Eigen::Index rows = 0;
  for (const Eigen::MatrixXd& Jt : test_jacobians) {
    W.noalias() += Jt.transpose() * Jt;
    rows += Jt.rows() / 3;
  }
  W /= static_cast<double>(rows);
  return W;
}

PoseSelection SelectTestPoseOptimal(const std::vector<Eigen::MatrixXd>& candidate_jacobians,
                                    const std::vector<Eigen::MatrixXd>& test_jacobians,
                                    const PoseSelectionOptions& options) {
  const Eigen::MatrixXd W = TestPoseWeight(candidate_jacobians, test_jacobians);
  for (const Eigen::MatrixXd& Jc : candidate_jacobians) {
    if (Jc.rows() > TestPoseDesign::kMaxRowsPerCandidate)
      return Exchange(candidate_jacobians, W, false, options);
  }
  return RankUpdateTestPoseExchange(candidate_jacobians, W, options);
}

PoseSelection SelectTestPoseOptimalByRefactorisation(
    const std::vector<Eigen::MatrixXd>& candidate_jacobians,
    const std::vector<Eigen::MatrixXd>& test_jacobians, const PoseSelectionOptions& options) {
  const Eigen::MatrixXd W = TestPoseWeight(candidate_jacobians, test_jacobians);
  return Exchange(candidate_jacobians, W, false, options);
}

}  // namespace testbed::calib
