#pragma once
// Which parameter combinations a set of measurements can see: the singular
// value decomposition of an identification Jacobian whose columns are scaled
// by each parameter's expected size (so that metres and radians compare), and
// the subspace of directions kept for identification (truncated SVD, the
// numerical counterpart of base parameters). Directions whose singular value
// is below a fraction of the largest are dropped: along them the data say
// almost nothing, so a fit would move them by noise and unmodelled effects,
// and they would be wrong wherever the model is used away from the data.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace testbed::calib {

struct ObservabilityOptions {
  /// Keep direction i iff σ_i ≥ this · σ_1 (σ of the column-scaled
  /// Jacobian). The condition number of the identified subspace is then at
  /// most 1 / this.
  double min_relative_singular_value = 1e-3;

  bool IsValid(std::string* why) const;
};

struct Observability {
  /// Singular values of the scaled Jacobian J·diag(scales), descending.
  Eigen::VectorXd singular_values;
  /// Right singular vectors (columns, same order), in scaled coordinates.
  Eigen::MatrixXd directions;
  /// The scales the columns were multiplied by.
  Eigen::VectorXd scales;
  /// Directions kept (the first `rank` columns of `directions`).
  int rank = 0;

  int num_parameters() const { return static_cast<int>(singular_values.size()); }
  /// σ_1 / σ_min over all directions; 1e16 stands for infinity (σ_min = 0:
  /// values below √ε·σ_1 ≈ 1.5e-8·σ_1 are not resolved through the Gram
  /// matrix and count as 0), so that the figure stays a finite metric.
  double condition_number() const;
  /// σ_1 / σ_rank: the conditioning of what is identified.
  double identified_condition_number() const;
  /// The kept directions in parameter units: diag(scales) · V_rank
  /// (num_parameters × rank); x = basis · z spans what is identified.
  Eigen::MatrixXd ObservableBasis() const;
  /// Dropped direction k (0-based among the dropped ones) as its largest
  /// scaled components, e.g. "+0.71 j2.D.dz -0.70 j3.D.dz" (`top` terms).
  std::string DescribeDropped(int k, const std::vector<std::string>& names, int top = 3) const;
};

/// Analyses the Gram matrix G = (J·S)ᵀ(J·S) of a Jacobian J with column
/// scales S = diag(scales) (G is passed so that a caller with millions of
/// residual rows can accumulate it without holding J twice). Throws
/// std::invalid_argument for a non-square G, a size mismatch or a scale ≤ 0.
Observability AnalyseObservability(const Eigen::MatrixXd& scaled_gram,
                                   const Eigen::VectorXd& scales,
                                   const ObservabilityOptions& options = {});

}  // namespace testbed::calib
