#pragma once
// Elastostatic calibration as one call (Klimchik et al., the work behind
// seed 001): tracker readings taken under two or more known payloads, the
// load torques the estimator expects from its nominal link masses and the
// payloads (on the geometry it identifies, at the link angles it predicts),
// the joint compliances identified with the geometry in one problem, the
// geometric-only model on the same readings, and both scored on readings
// under a payload not used in identification. Readings, the nominal link
// masses and the priors in; nothing of a simulated world.

#include <vector>

#include <Eigen/Geometry>

#include "calib/geometric_model.h"
#include "calib/identification.h"
#include "calib/measurement.h"
#include "models/dynamics/rigid_body.h"
#include "models/kinematics/kinematic_chain.h"

namespace testbed::calib {

/// The estimator's load model: the nominal links' masses and centres of
/// mass (the nominal model's, one per joint, in chain order) plus the
/// payload the operator says is mounted, whose flange frame is X_LF in the
/// last link's frame.
class LoadModel {
 public:
  LoadModel(std::vector<models::BodyInertia> links, const Eigen::Isometry3d& X_LF)
      : links_(std::move(links)), X_LF_(X_LF) {}
  /// The load torques on `chain` with gravity `g` in its frame at q_link.
  Eigen::VectorXd Torques(const models::KinematicChain& chain, const Eigen::Vector3d& g,
                          const models::Payload& payload, const Eigen::VectorXd& q_link) const;

 private:
  std::vector<models::BodyInertia> links_;
  Eigen::Isometry3d X_LF_;
};

/// A chain and gravity in its frame: the nominal robot in its base frame, or
/// an identified one in the tracker frame (the identified base takes gravity
/// along: the robot is mounted as the nominal cell says).
struct LoadFrame {
  models::KinematicChain chain;
  Eigen::Vector3d g;
};

/// Readings under known loads: the identification set (each pose under one
/// of the payloads) and the validation set (under the held-out payload).
/// Covariances as the tracker's datasheet gives them; load torques are the
/// estimator's and filled in by CalibrateElastostatic.
struct ComplianceReadings {
  std::vector<PoseMeasurement> identification;
  std::vector<int> payload_of;  ///< per identification pose, its payload
  std::vector<PoseMeasurement> validation;
};

struct ElastostaticOptions {
  std::vector<models::Payload> payloads;  ///< identification loads, payload_of's indices
  models::Payload validation_payload;
};

struct ElastostaticSummary {
  GeometricModel model;  ///< geometry + compliances, registered base
  IdentificationResult fit;
  GeometricModel rigid;  ///< the geometric-only model on the same readings
  IdentificationResult rigid_fit;
  double position_rms_before_m = 0.0;  ///< rigid model, validation readings
  double position_rms_after_m = 0.0;   ///< elastic model, validation readings
  double tracker_noise_rms_m = 0.0;    ///< √(mean trace of the validation covariances)
  double position_rms_fit_m = 0.0;     ///< elastic model, identification readings
  double condition_number = 0.0;       ///< scaled, of the identification Jacobian
  /// The readings with the load torques of the final models.
  ComplianceReadings readings;
};

/// The joints whose axis some load turns about (|τ_j| above 1e-3 of the
/// largest over `poses` under `payloads`, on the nominal frame): the only
/// compliances a tracker can see (the Panda's vertical joint 1 has none).
std::vector<int> ObservableCompliantJoints(const LoadModel& load, const LoadFrame& nominal,
                                           const std::vector<models::Payload>& payloads,
                                           const std::vector<Eigen::VectorXd>& poses);

/// Identifies `prior` (geometry and compliances) and `geometric_prior`
/// (geometry alone) from `readings`. Throws calib::NotConverged when an
/// identification does not converge.
ElastostaticSummary CalibrateElastostatic(const ComplianceReadings& readings,
                                          const GeometricModel& prior,
                                          const GeometricModel& geometric_prior,
                                          const LoadModel& load, const LoadFrame& nominal,
                                          const ElastostaticOptions& options);

}  // namespace testbed::calib
