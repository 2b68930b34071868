#pragma once
// Partial results of a sharded study (`testbed run --shard i/N` writes
// DIR/partial.json) and their merge (`testbed merge DIR…`) into the very
// outputs one process would have written. A partial holds every trial's
// results exactly (doubles as shortest round-trip text) and how the study
// was asked for, so that the merge rebuilds the same study and refuses
// partials of another one.

#include <string>
#include <vector>

#include "runner/run/study.h"
#include "runner/run/study_runner.h"

namespace testbed::runner {

struct Partial {
  std::string path;  ///< the partial.json it was read from
  StudyRequest request;
  std::string scenario;
  std::uint64_t seed = 0;
  int trials = 0;
  std::string fingerprint;  ///< StudyFingerprint of the study that wrote it
  Shard shard;
  std::vector<TrialResult> results;
};

/// A hash of everything the study's outputs depend on: every point's
/// resolved scenario and seed, the trial count, the testbed version.
std::string StudyFingerprint(const Study& study);

/// The JSON text of DIR/partial.json.
std::string PartialJson(const Study& study, const Shard& shard,
                        const std::vector<TrialResult>& results);

/// Whether DIR holds a partial result (a shard that finished).
bool HasPartial(const std::string& dir);

/// Reads DIR/partial.json. Throws std::invalid_argument naming the file.
Partial ReadPartial(const std::string& dir);

/// The command line that reruns shard `shard` of the study `request`
/// describes into `out`, each argument shell-quoted where it needs it.
std::string RerunCommand(const StudyRequest& request, const Shard& shard, const std::string& out);

/// Checks that `partials` are the shards 0..N-1 of one study, rebuilds that
/// study into *study and returns every job's result in job order. Throws
/// std::invalid_argument (one message: which partials differ, and in what)
/// or ScenarioError (the scenario no longer loads). A missing shard is
/// named with the command that reruns it; `unfinished` are the folders given
/// that hold no partial (a shard that failed or is still running), used to
/// say where each missing shard was expected.
std::vector<TrialResult> MergePartials(const std::vector<Partial>& partials, Study* study,
                                       const std::vector<std::string>& unfinished = {});

}  // namespace testbed::runner
