#pragma once
// The key and metric tables of each step type (runner/steps/docs/), one
// file per type beside its parser; StepTypes() hands them to the parser's
// reader, which checks every key it reads against them.

#include <vector>

#include "runner/scenario/key_docs.h"

namespace testbed::runner {

/// The keys of a step's `render:` map (ParseRenderSettings).
const KeyTable& RenderKeys();

std::vector<KeyDoc> TrackJointTrajectoryKeys();
std::vector<MetricDoc> TrackJointTrajectoryMetrics();

std::vector<KeyDoc> PlanJointPathKeys();
std::vector<MetricDoc> PlanJointPathMetrics();

std::vector<KeyDoc> ExecuteTrajectoryKeys();
std::vector<MetricDoc> ExecuteTrajectoryMetrics();

std::vector<KeyDoc> CirclePointCalibrationKeys();
std::vector<MetricDoc> CirclePointCalibrationMetrics();

std::vector<KeyDoc> IdentifyEccentricityKeys();
std::vector<MetricDoc> IdentifyEccentricityMetrics();

std::vector<KeyDoc> CalibrateGeometryKeys();
std::vector<MetricDoc> CalibrateGeometryMetrics();

std::vector<KeyDoc> CalibrateComplianceKeys();
std::vector<MetricDoc> CalibrateComplianceMetrics();

std::vector<KeyDoc> FollowHeadKeys();
std::vector<MetricDoc> FollowHeadMetrics();

std::vector<KeyDoc> SummarizeMetricsKeys();
std::vector<MetricDoc> SummarizeMetricsMetrics();

}  // namespace testbed::runner
