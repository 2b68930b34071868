#pragma once
// What calibrate_geometry gives out, measured or from a readings file: the
// readings series with their residuals, the readings file its estimator saw
// (DIR/readings/<step>.csv, calib/tracker_readings.h), and the calibrated
// chain, published for later steps and exported for later scenarios.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "calib/measurement.h"
#include "calib/registered_identification.h"
#include "runner/run/run_context.h"

namespace testbed::runner {

/// Series <step>_<set>_readings: each tracker reading with its pose and its
/// residual against the registered nominal model and the calibrated one;
/// with `truth` (validation) also the calibrated model's true error.
void RecordReadings(RunContext& context, const std::string& step, const std::string& set,
                    int joints, const calib::RegisteredEstimate& before,
                    const calib::RegisteredEstimate& after,
                    const std::vector<calib::PoseMeasurement>& readings,
                    const std::vector<calib::PoseMeasurement>* truth);

/// position_{mean,rms,max}_{before,after}_mm and tracker_noise_rms_mm.
void SetPositionMetrics(RunContext& context, const std::string& step,
                        const calib::PositionErrorStats& before,
                        const calib::PositionErrorStats& after, double noise_rms_m);

/// Writes DIR/readings/<step>.csv atomically (nothing when the run writes no
/// files) and returns its path ("" then).
std::string WriteTrackerReadingsFile(RunContext& context, const std::string& step,
                                     const std::vector<calib::PoseMeasurement>& readings);

/// Publishes the calibrated chain in the world frame (through the declared
/// tracker pose X_WS_declared) as the step's artifact, and exports it as a
/// description (base in the base body's frame: X_WB_nominal its nominal
/// pose) and a URDF.
void PublishCalibratedGeometry(RunContext& context, const std::string& step,
                               const std::string& robot, const calib::RegisteredEstimate& after,
                               const Eigen::Isometry3d& X_WS_declared,
                               const Eigen::Isometry3d& X_WB_nominal);

}  // namespace testbed::runner
