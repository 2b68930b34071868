#pragma once
// calibrate_geometry from a readings file (`readings: FILE`): a user's own
// tracker measurements, or a run's DIR/readings/<step>.csv. Nothing is
// measured and nothing is scored against a truth: the estimate is the same
// identification as a measured run's (calib/registered_identification.h),
// its accuracy the k-fold cross-validated residual, the covariance's
// prediction at the readings' poses and each parameter's σ. Truth-scored
// metrics are absent, not zero.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "calib/geometric_model.h"
#include "models/kinematics/robot_description.h"
#include "runner/run/run_context.h"
#include "runner/steps/calibrate_geometry_step.h"
#include "runner/steps/calibration/candidate_poses.h"

namespace testbed::runner {

/// The two priors of calibrate_geometry: every free parameter (`parameters`,
/// or the whole irreducible set), and the registration alone (base and
/// reflectors, the nominal geometry: the "before" model).
struct GeometryPriors {
  calib::GeometricModel full;
  calib::GeometricModel registration;
};
GeometryPriors MakeGeometryPriors(const models::RobotDescription& robot, const NominalCell& cell,
                                  const std::vector<std::string>& parameters, int reflectors,
                                  const Eigen::Isometry3d& X_WS_declared);

void CalibrateGeometryFromReadings(const CalibrateGeometryConfig& config, const std::string& step,
                                   RunContext& context);

}  // namespace testbed::runner
