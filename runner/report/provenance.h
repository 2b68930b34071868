#pragma once
// What produced a run, for telling two machines' results apart: the
// testbed's version and git revision, the versions of MuJoCo, OMPL, Ceres,
// FCL and Eigen it was built with, the compiler, the CPU and the instruction
// set the dispatched kernels run on (calib/stacked_blocks.h). Written to
// DIR/provenance.json beside report.json, never into it (a report must be
// the same bytes on every machine); `testbed --version` prints it and
// `compare` names what differs.

#include <string>

#include <nlohmann/json.hpp>

namespace testbed::runner {

/// This process's provenance (keys in a fixed order).
nlohmann::ordered_json Provenance();

/// "key: a → b" lines for the entries in which two provenance documents
/// differ ("" if none or if either is empty).
std::string ProvenanceDifferences(const nlohmann::json& baseline, const nlohmann::json& current);

}  // namespace testbed::runner
