#include "planning/benchmark_log.h"

#include <algorithm>
#include <memory>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/config.h>
#include <ompl/util/Time.h>

namespace testbed::planning {
namespace {

// A run as the log's properties ("name TYPE" → value).
ompl::tools::Benchmark::RunProperties Properties(const BenchmarkRun& r) {
  static const std::string kTime = "time REAL", kSolved = "solved BOOLEAN",
                           kChecks = "validity checks INTEGER", kLength = "solution length REAL",
                           kSimplified = "simplified solution length REAL";
  ompl::tools::Benchmark::RunProperties run;
  run.emplace(kTime, std::to_string(r.time_s));
  run.emplace(kSolved, r.solved ? "1" : "0");
  run.emplace(kChecks, std::to_string(r.validity_checks));
  // Every run has every property (OMPL's writer lists those of a planner's
  // first run); an empty value is a NULL for ompl_benchmark_statistics.py.
  run.emplace(kLength, r.solved ? std::to_string(r.length) : "");
  run.emplace(kSimplified, r.solved ? std::to_string(r.simplified_length) : "");
  return run;
}

// OMPL's benchmark with its experiment filled from runs made elsewhere: its
// writer, not its runner.
class RecordedBenchmark : public ompl::tools::Benchmark {
 public:
  RecordedBenchmark(ompl::geometric::SimpleSetup& setup, const BenchmarkLog& log)
      : Benchmark(setup, log.experiment) {
    exp_.setupInfo = log.setup;
    exp_.seed = log.seed;
    exp_.totalDuration = log.total_s;
    exp_.maxTime = log.max_time_s;
    exp_.maxMem = 0.0;
    exp_.runCount = 0;
    exp_.startTime = ompl::time::now();
    exp_.host = ompl::machine::getHostname();
    exp_.cpuInfo = ompl::machine::getCPUInfo();
    for (const PlannerRuns& p : log.planners) {
      PlannerExperiment e;
      e.name = p.name;
      for (const BenchmarkRun& r : p.runs) e.runs.push_back(Properties(r));
      exp_.runCount = std::max<unsigned int>(exp_.runCount, e.runs.size());
      exp_.planners.push_back(std::move(e));
    }
  }
};

}  // namespace

std::string OmplBenchmarkLogText(const BenchmarkLog& log) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
  space->setBounds(0.0, 1.0);
  ompl::geometric::SimpleSetup setup(space);
  const RecordedBenchmark benchmark(setup, log);
  std::ostringstream out;
  benchmark.saveResultsToStream(out);
  std::string text = out.str();
  // Debian's OMPL 1.5 defines OMPL_VERSION as "": the first line says which.
  const std::string unnamed = "OMPL version \n";
  if (text.rfind(unnamed, 0) == 0) {
    text.replace(0, unnamed.size(),
                 "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                     std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) +
                     "\n");
  }
  return text;
}

}  // namespace testbed::planning
