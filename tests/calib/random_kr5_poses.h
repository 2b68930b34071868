#pragma once
// Seeded KR5 configurations uniform within the joint limits, for the
// eccentricity tests.

#include <random>
#include <vector>

#include <Eigen/Core>

#include "models/description/robot_catalog.h"

namespace testbed::calib {

inline std::vector<Eigen::VectorXd> RandomKr5Poses(int count, std::mt19937_64& rng) {
  const models::RobotDescription& kr5 = models::Kr5();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd qk(6);
    for (int i = 0; i < 6; ++i)
      qk[i] = kr5.q_min_rad[i] + (kr5.q_max_rad[i] - kr5.q_min_rad[i]) * u(rng);
    q.push_back(qk);
  }
  return q;
}

}  // namespace testbed::calib
