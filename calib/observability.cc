#include "calib/observability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace testbed::calib {

bool ObservabilityOptions::IsValid(std::string* why) const {
  if (!(min_relative_singular_value > 0.0) || !(min_relative_singular_value < 1.0)) {
    *why = "min_relative_singular_value must be in (0, 1)";
    return false;
  }
  return true;
}

double Observability::condition_number() const {
  if (singular_values.size() == 0) return 1.0;
  const double s1 = singular_values[0];
  const double smin = singular_values[singular_values.size() - 1];
  return smin > s1 * 1e-16 ? s1 / smin : 1e16;
}

double Observability::identified_condition_number() const {
  if (rank == 0) return 1.0;
  return singular_values[0] / singular_values[rank - 1];
}

Eigen::MatrixXd Observability::ObservableBasis() const {
  return scales.asDiagonal() * directions.leftCols(rank);
}

std::string Observability::DescribeDropped(int k, const std::vector<std::string>& names,
                                           int top) const {
  const Eigen::VectorXd v = directions.col(rank + k);
  std::vector<int> order(static_cast<size_t>(v.size()));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&v](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
  // The sign of a singular vector is arbitrary: make the largest term positive.
  const double sign = v[order.front()] < 0 ? -1.0 : 1.0;
  std::string out;
  for (int i = 0; i < std::min<int>(top, static_cast<int>(v.size())); ++i) {
    const int p = order[static_cast<size_t>(i)];
    char buf[96];
    std::snprintf(buf, sizeof(buf), "%s%+.2f %s", i ? " " : "", sign * v[p],
                  p < static_cast<int>(names.size()) ? names[static_cast<size_t>(p)].c_str() : "?");
    out += buf;
  }
  return out;
}

Observability AnalyseObservability(const Eigen::MatrixXd& scaled_gram,
                                   const Eigen::VectorXd& scales,
                                   const ObservabilityOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("observability: " + why);
  const Eigen::Index p = scaled_gram.rows();
  if (scaled_gram.cols() != p || scales.size() != p) {
    throw std::invalid_argument("observability: a " + std::to_string(scaled_gram.rows()) + "x" +
                                std::to_string(scaled_gram.cols()) + " Gram matrix with " +
                                std::to_string(scales.size()) + " scales");
  }
  if ((scales.array() <= 0.0).any() || !scales.allFinite() || !scaled_gram.allFinite()) {
    throw std::invalid_argument("observability: scales must be positive and entries finite");
  }
  // G = V Λ Vᵀ with λ = σ²; Eigen sorts the eigenvalues ascending.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled_gram);
  Observability out;
  out.scales = scales;
  out.singular_values.resize(p);
  out.directions.resize(p, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    out.singular_values[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[p - 1 - i]));
    out.directions.col(i) = eig.eigenvectors().col(p - 1 - i);
  }
  // G squares the singular values: below √ε·σ_1 they are rounding, i.e. 0.
  const double resolution =
      std::sqrt(std::numeric_limits<double>::epsilon()) * out.singular_values[0];
  for (Eigen::Index i = 0; i < p; ++i) {
    if (out.singular_values[i] < resolution) out.singular_values[i] = 0.0;
  }
  const double threshold = options.min_relative_singular_value * out.singular_values[0];
  while (out.rank < p && out.singular_values[out.rank] >= threshold && threshold > 0.0) ++out.rank;
  return out;
}

}  // namespace testbed::calib
