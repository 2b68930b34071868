#pragma once
// Random candidate Jacobians for the pose-design tests: 3, 6 or 9 rows (one
// to three reflectors) of p columns, standard normal entries.

#include <random>
#include <vector>

#include <Eigen/Core>

namespace testbed::calib {

inline std::vector<Eigen::MatrixXd> RandomCandidates(int count, int p, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::MatrixXd> out;
  for (int c = 0; c < count; ++c) {
    Eigen::MatrixXd J(3 * (1 + c % 3), p);
    for (Eigen::Index i = 0; i < J.size(); ++i) J.data()[i] = g(rng);
    out.push_back(J);
  }
  return out;
}

}  // namespace testbed::calib
