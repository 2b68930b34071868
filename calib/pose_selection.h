#pragma once
// Design of experiments: choosing N measurement poses from a candidate set.
//  - D-optimality: maximise det(Σ_i J_iᵀ W_i J_i) by an exchange algorithm;
//  - the test-pose accuracy criterion of Klimchik et al. ("industry-oriented
//    performance measure", the reference of seed 001): minimise the mean
//    expected squared position error over a set of test poses,
//    tr(Σ_t J_t (Σ_i J_iᵀ W_i J_i)⁻¹ J_tᵀ);
//  - random selection as the baseline.
// Each candidate is described by its whitened identification Jacobian
// (rows = scalar readings, columns = parameters).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace testbed::calib {

struct PoseSelectionOptions {
  int num_poses = 50;
  int max_sweeps = 10;     ///< exchange sweeps over the selected set
  std::uint64_t seed = 1;  ///< initial random design
};

struct PoseSelection {
  std::vector<int> selected;  ///< candidate indices, ascending
  double criterion = 0.0;     ///< log det(M) (D) or the mean test error (m²)
  int sweeps = 0;             ///< sweeps that exchanged at least one pose
  int exchanges = 0;
};

/// Random N distinct candidates (the baseline).
PoseSelection SelectRandom(int num_candidates, const PoseSelectionOptions& options);

/// D-optimal exchange (Fedorov): from a random start, repeatedly replace a
/// selected pose by the candidate that most increases det(M), until a sweep
/// changes nothing (in fact, once every pose has been tried against the
/// design as it stands: the same result, without the last sweep's repeats).
/// Trial swaps by the matrix determinant lemma on low-rank updates
/// (calib/d_optimal_design.h): O(k²·p) each for k rows per candidate and p
/// parameters. Throws std::invalid_argument if fewer candidates than
/// poses or if the design cannot reach full rank.
PoseSelection SelectDOptimal(const std::vector<Eigen::MatrixXd>& candidate_jacobians,
                             const PoseSelectionOptions& options);

/// The same exchange with M⁻¹ refactorised for every removed pose and every
/// trial swap evaluated from it (O(k·p²) each): the reference the rank-update
/// version is checked and timed against.
PoseSelection SelectDOptimalByRefactorisation(
    const std::vector<Eigen::MatrixXd>& candidate_jacobians, const PoseSelectionOptions& options);

/// Test-pose criterion exchange: minimises tr(W M⁻¹) with W = Σ_t J_tᵀ J_t
/// over the test poses' (unwhitened, position) Jacobians, divided by the
/// number of test points. Trial swaps by low-rank updates
/// (calib/test_pose_design.h): O(k²·p) each, most candidates settled by a
/// trace bound.
PoseSelection SelectTestPoseOptimal(const std::vector<Eigen::MatrixXd>& candidate_jacobians,
                                    const std::vector<Eigen::MatrixXd>& test_jacobians,
                                    const PoseSelectionOptions& options);

/// The same exchange with M⁻¹ refactorised for every removed pose and every
/// trial swap evaluated from it (O(k·p²) each): the reference the
/// rank-update version is checked and timed against.
PoseSelection SelectTestPoseOptimalByRefactorisation(
    const std::vector<Eigen::MatrixXd>& candidate_jacobians,
    const std::vector<Eigen::MatrixXd>& test_jacobians, const PoseSelectionOptions& options);

}  // namespace testbed::calib
