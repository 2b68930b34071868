// testbed: runs scenario files headless and scores them against the truth.
// Exit status: 0 every expectation met, 1 some metric missed, 2 bad input or
// a run that could not complete.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "runner/run/scenario_runner.h"
#include "runner/scenario/scenario_loader.h"

namespace {

using testbed::runner::Scenario;

constexpr int kExitPassed = 0;
constexpr int kExitMissed = 1;
constexpr int kExitBadInput = 2;

// Loads and checks every file first, so that a typo in the last file does not
// surface after an hour of running the first.
bool LoadAll(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
             std::vector<Scenario>* scenarios) {
  bool ok = true;
  for (const std::string& file : files) {
    try {
      Scenario s = testbed::runner::LoadScenario(file, overrides);
      testbed::runner::CheckScenarioAgainstModel(s);
      scenarios->push_back(std::move(s));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      ok = false;
    }
  }
  return ok;
}

int Validate(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  std::vector<Scenario> scenarios;
  if (!LoadAll(files, overrides, &scenarios)) return kExitBadInput;
  for (const Scenario& s : scenarios) std::printf("%s: ok (%s)\n", s.file.c_str(), s.name.c_str());
  return kExitPassed;
}

// Prints each resolved scenario; several files are separated as YAML
// documents ("---").
int Dump(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
  std::vector<Scenario> scenarios;
  if (!LoadAll(files, overrides, &scenarios)) return kExitBadInput;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    if (scenarios.size() > 1) std::printf("---\n");
    std::fputs(scenarios[i].resolved_document.c_str(), stdout);
  }
  return kExitPassed;
}

int Run(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
        const std::string& out, std::optional<std::uint64_t> seed, std::optional<int> trials,
        bool render) {
  std::vector<Scenario> scenarios;
  if (!LoadAll(files, overrides, &scenarios)) return kExitBadInput;
  int status = kExitPassed;
  for (const Scenario& s : scenarios) {
    testbed::runner::RunOptions options;
    // One scenario writes into DIR itself; several get DIR/<name>/ each.
    options.out_dir =
        scenarios.size() == 1 && !out.empty()
            ? out
            : (std::filesystem::path(out.empty() ? "renders" : out) / s.name).string();
    options.seed = seed;
    options.trials = trials;
    options.render = render;
    try {
      const testbed::runner::Report report = testbed::runner::RunScenario(s, options);
      std::printf("%s  report: %s/report.json\n", report.SummaryTable().c_str(),
                  options.out_dir.c_str());
      std::fflush(stdout);
      if (!report.passed && status == kExitPassed) status = kExitMissed;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s: run did not complete: %s\n", s.file.c_str(), e.what());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // PNG encoding runs beside the renderer; on a 2-core machine llvmpipe's own
  // raster threads would starve it. One raster thread is faster end to end
  // (bench/render_bench.cc). A value set by the user wins.
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  CLI::App app{
      "robotics testbed: runs scenario files headless, scores them against the "
      "simulated truth and renders off-screen frames.\n"
      "Exit status: 0 all expectations met, 1 a metric missed its expectation, "
      "2 bad input or a run that could not complete."};
  app.require_subcommand(1);

  std::vector<std::string> run_files;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<int> trials;
  bool no_render = false;
  CLI::App* run = app.add_subcommand("run",
                                     "Run scenarios and write DIR/report.json, "
                                     "DIR/timings.json and DIR/frames/");
  run->add_option("files", run_files, "Scenario YAML files")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out,
                  "Output directory (one scenario: DIR; several: DIR/<scenario>; "
                  "default renders/<scenario>)");
  run->add_option("--seed", seed, "Override the scenarios' random seed");
  run->add_option("--trials", trials,
                  "Monte Carlo: repeat each scenario N times with new seeded draws and report "
                  "summaries (overrides monte_carlo.trials)")
      ->check(CLI::Range(1, 100000));
  run->add_flag("--no-render", no_render, "Skip all frame rendering");

  std::vector<std::string> validate_files;
  CLI::App* validate = app.add_subcommand("validate", "Only check scenario files");
  validate->add_option("files", validate_files, "Scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);

  std::vector<std::string> dump_files;
  CLI::App* dump = app.add_subcommand(
      "dump",
      "Print the fully resolved scenario (extends merged, --set applied, defaults filled in) as "
      "YAML that validates and dumps to the same bytes again");
  dump->add_option("files", dump_files, "Scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);

  // Overrides, the same on every subcommand.
  std::vector<std::string> overrides;
  for (CLI::App* sub : {run, validate, dump}) {
    sub->add_option("--set", overrides,
                    "Override one value: key.path=value (YAML value; list items by index or, "
                    "for steps/objects/sensors, by name: steps.calibration.poses=80); repeatable")
        ->allow_extra_args(false)  // one value per --set, so files may follow it
        ->take_all();
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitPassed : kExitBadInput;
  }
  if (*run) return Run(run_files, overrides, out, seed, trials, !no_render);
  if (*dump) return Dump(dump_files, overrides);
  return Validate(validate_files, overrides);
}
