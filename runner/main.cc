// testbed: runs scenario files headless and scores them against the truth.
// Exit status: 0 every expectation met, 1 some metric missed, 2 bad input or
// a run that could not complete.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include <algorithm>

#include <CLI/CLI.hpp>

#include "runner/report/baseline_compare.h"
#include "runner/report/describe.h"
#include "runner/report/describe_cameras.h"
#include "runner/report/generated_docs.h"
#include "runner/report/junit.h"
#include "runner/report/run_index.h"
#include "runner/report/run_summary.h"
#include "runner/run/interrupt.h"
#include "runner/run/scenario_runner.h"
#include "runner/run/video_encoder.h"
#include "runner/scenario/scenario_loader.h"

namespace {

using testbed::runner::Scenario;

constexpr int kExitPassed = 0;
constexpr int kExitMissed = 1;
constexpr int kExitBadInput = 2;

// Several files write into DIR/<name>/ each: two with one name would
// overwrite each other's outputs.
std::string DuplicateNameError(const std::vector<std::pair<std::string, std::string>>& files) {
  for (size_t i = 0; i < files.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (files[i].second == files[j].second) {
        return files[i].first + ": the scenario name '" + files[i].second +
               "' is also the name of " + files[j].first +
               "; their outputs would share one folder (rename one)";
      }
    }
  }
  return "";
}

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
  std::vector<std::pair<std::string, std::string>> names;
  for (const Scenario& s : scenarios) names.emplace_back(s.file, s.name);
  if (const std::string duplicate = DuplicateNameError(names); !duplicate.empty()) {
    std::fprintf(stderr, "error: %s\n", duplicate.c_str());
    return kExitBadInput;
  }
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

struct RunArgs {
  std::vector<std::string> files;
  std::vector<std::string> sweeps;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::optional<int> trials;
  std::optional<int> trial;
  std::optional<int> point;
  std::string shard;
  int jobs = 0;  // 0: every core
  bool render = true;
  bool video = false;       ///< encode DIR/video.mp4 from the frames
  bool keep_going = false;  ///< run the files that load even when others do not
  std::string junit;        ///< JUnit XML: one case per expectation
};

// Plans every file's study first (every point loaded and checked), so that a
// bad sweep value surfaces before anything runs. One entry per file, in order:
// its study, or why it cannot run.
struct PlannedFile {
  std::string file;
  std::optional<testbed::runner::Study> study;
  std::string error;
};

std::vector<PlannedFile> PlanAll(const RunArgs& args, const std::vector<std::string>& overrides) {
  std::vector<PlannedFile> planned;
  for (const std::string& file : args.files) {
    PlannedFile p{file, std::nullopt, ""};
    try {
      testbed::runner::StudyRequest request{file, overrides, args.sweeps, args.seed, args.trials};
      testbed::runner::Study study = testbed::runner::PlanStudy(request);
      testbed::runner::CheckScenarioAgainstModel(study.base);
      for (const auto& point : study.points) {
        if (point.scenario.world.model_path != study.base.world.model_path ||
            point.scenario.robots != study.base.robots) {
          testbed::runner::CheckScenarioAgainstModel(point.scenario);
        }
      }
      p.study = std::move(study);
    } catch (const std::exception& e) {
      p.error = e.what();
    }
    planned.push_back(std::move(p));
  }
  return planned;
}

void WriteJUnit(const std::string& path, const std::vector<testbed::runner::JUnitSuite>& suites) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  testbed::runner::WriteFileAtomically(path, testbed::runner::JUnitXml(suites));
}

int Run(const RunArgs& args, const std::vector<std::string>& overrides) {
  using testbed::runner::ScenarioOutcome;
  testbed::runner::RunOptions base;
  base.render = args.render;
  base.threads = args.jobs > 0 ? args.jobs
                               : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  try {
    // --video is refused before anything runs, so no run is left without
    // the video it was asked for.
    if (args.video && !args.render)
      throw std::invalid_argument("--video encodes the frames: it cannot go with --no-render");
    if (args.video) {
      base.ffmpeg = testbed::runner::FindOnPath("ffmpeg");
      if (base.ffmpeg.empty()) {
        throw std::invalid_argument(
            "--video needs ffmpeg on PATH (Debian package ffmpeg; scripts/install_deps.sh "
            "installs it)");
      }
    }
    if (!args.shard.empty()) base.shard = testbed::runner::ParseShard(args.shard);
    if (args.point && !args.trial) throw std::invalid_argument("--point needs --trial K");
    if (args.trial && base.shard.count > 1)
      throw std::invalid_argument("--trial reruns one trial alone: it takes no --shard");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  std::vector<PlannedFile> planned = PlanAll(args, overrides);
  const std::string out_root = args.out.empty() ? "renders" : args.out;
  // Every study's folder, trial, point and shard are checked before any runs.
  std::vector<testbed::runner::RunOptions> options(planned.size(), base);
  std::vector<std::pair<std::string, std::string>> names;
  for (size_t i = 0; i < planned.size(); ++i) {
    PlannedFile& p = planned[i];
    if (!p.study) continue;
    const testbed::runner::Study& study = *p.study;
    // One scenario writes into DIR itself; several get DIR/<name>/ each.
    options[i].out_dir = planned.size() == 1 && !args.out.empty()
                             ? args.out
                             : (std::filesystem::path(out_root) / study.base.name).string();
    options[i].only_trial = args.trial;
    options[i].only_point = args.point.value_or(0);
    names.emplace_back(p.file, study.base.name);
    try {
      if (const std::string duplicate = DuplicateNameError(names); !duplicate.empty())
        throw std::invalid_argument(duplicate);
      if (args.trial && !args.point && study.points.size() > 1) {
        throw std::invalid_argument("the sweep has " + std::to_string(study.points.size()) +
                                    " points: name the trial's with --point P (the 'point' "
                                    "column of trials.csv)");
      }
      testbed::runner::SelectJobs(study, options[i]);
    } catch (const std::invalid_argument& e) {
      p.error = e.what();
      p.study.reset();
      names.pop_back();
    }
  }
  // One outcome (and, when it ran, one report) per file, in the files' order.
  // A shard or a single trial judges nothing: no outcome.
  std::vector<std::optional<ScenarioOutcome>> outcomes(planned.size());
  std::vector<std::optional<testbed::runner::Report>> reports(planned.size());
  int status = kExitPassed;
  for (size_t i = 0; i < planned.size(); ++i) {
    if (planned[i].study) continue;
    std::fprintf(stderr, "error: %s\n", planned[i].error.c_str());
    outcomes[i] = ScenarioOutcome::FromError(planned[i].file, planned[i].error);
    status = kExitBadInput;
  }
  // Without --keep-going, one bad file stops everything before anything runs.
  const bool run_any = status == kExitPassed || args.keep_going;
  if (run_any) testbed::runner::InstallInterruptHandlers();
  for (size_t i = 0; run_any && i < planned.size(); ++i) {
    if (!planned[i].study) continue;
    const testbed::runner::Study& study = *planned[i].study;
    try {
      testbed::runner::StudyRunResult result = testbed::runner::RunStudy(study, options[i]);
      std::fputs(result.text.c_str(), stdout);
      if (result.trials_run > 1) {
        std::printf("  %d trials on %d threads: %.2f s wall, %.2f s CPU, %.3f trials/s\n",
                    result.trials_run, options[i].threads, result.wall_s, result.cpu_s,
                    result.trials_run / result.wall_s);
      }
      std::fflush(stdout);
      if (result.kind == testbed::runner::StudyRunResult::Kind::kComplete) {
        outcomes[i] =
            ScenarioOutcome::FromReport(planned[i].file, options[i].out_dir, result.report);
        if (!result.report.passed && status == kExitPassed) status = kExitMissed;
        reports[i] = std::move(result.report);
      }
    } catch (const testbed::runner::RunInterrupted& e) {
      std::fprintf(stderr, "error: %s: %s: the run stopped, no report written\n",
                   study.request.file.c_str(), e.what());
      return 128 + e.signal();
    } catch (const std::exception& e) {
      const std::string message = std::string("run did not complete: ") + e.what();
      std::fprintf(stderr, "error: %s: %s\n", study.request.file.c_str(), message.c_str());
      outcomes[i] = ScenarioOutcome::FromError(planned[i].file, message);
      outcomes[i]->name = study.base.name;
      status = kExitBadInput;
    }
  }
  try {
    if (planned.size() > 1 && run_any) {
      std::vector<ScenarioOutcome> judged;
      for (const auto& o : outcomes) {
        if (o) judged.push_back(*o);
      }
      std::fputs(testbed::runner::RunSummaryTable(judged).c_str(), stdout);
      std::filesystem::create_directories(out_root);
      const std::string summary = (std::filesystem::path(out_root) / "summary.json").string();
      testbed::runner::WriteFileAtomically(summary, testbed::runner::RunSummaryJson(judged));
      std::printf("  summary: %s\n", summary.c_str());
    }
    // DIR/index.html links every scenario's page (not for shards or a rerun
    // trial: they write no pages).
    if (planned.size() > 1 && run_any && !args.trial && base.shard.count == 1) {
      std::vector<testbed::runner::IndexEntry> index;
      for (size_t i = 0; i < planned.size(); ++i) {
        if (reports[i]) {
          index.push_back(testbed::runner::IndexEntryOf(*reports[i], outcomes[i]->name));
        } else if (outcomes[i]) {
          index.push_back({outcomes[i]->name, "", outcomes[i]->name,
                           "did not complete: " + outcomes[i]->error});
        }
      }
      testbed::runner::WriteRunIndex(out_root, index);
    }
    if (!args.junit.empty()) {
      std::vector<testbed::runner::JUnitSuite> suites;
      for (size_t i = 0; i < planned.size(); ++i) {
        if (reports[i]) {
          suites.push_back(testbed::runner::SuiteFromReport(*reports[i], planned[i].file));
        } else if (outcomes[i]) {  // could not load, or could not run
          suites.push_back(testbed::runner::SuiteForError(outcomes[i]->name, planned[i].file,
                                                          outcomes[i]->error));
        } else if (!run_any) {
          suites.push_back(testbed::runner::SuiteForError(
              planned[i].study->base.name, planned[i].file,
              "not run: another file could not be loaded (--keep-going runs the others)"));
        }
      }
      WriteJUnit(args.junit, suites);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  return status;
}

int Merge(const std::vector<std::string>& dirs, std::string out) {
  try {
    const testbed::runner::Report report = testbed::runner::MergeStudy(dirs, &out);
    std::printf("%s  report: %s/report.json\n", report.SummaryTable().c_str(), out.c_str());
    return report.passed ? kExitPassed : kExitMissed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

int Compare(const std::string& baseline, const std::string& run,
            const testbed::runner::CompareOptions& options, const std::string& junit) {
  try {
    const testbed::runner::Comparison comparison =
        testbed::runner::CompareRunDirs(baseline, run, options);
    std::fputs(comparison.ToText().c_str(), stdout);
    if (!junit.empty()) WriteJUnit(junit, comparison.junit);
    return comparison.regressed ? kExitMissed : kExitPassed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

struct Positional {
  const char* name;
  const char* help;
};
const Positional kFiles = {"files", "Scenario YAML files"};

// A subcommand with its required list of paths, each passing `check`.
CLI::App* AddSubcommand(CLI::App& app, const char* name, const std::string& help,
                        const Positional& paths, std::vector<std::string>* values,
                        const CLI::Validator& check) {
  CLI::App* sub = app.add_subcommand(name, help);
  sub->add_option(paths.name, *values, paths.help)->required()->check(check);
  return sub;
}

struct DescribeArgs {
  std::vector<std::string> topic;  // [] | [TYPE] | [cameras, MODEL]
  bool markdown = false;
  std::string update_readme;
  std::string check_readme;
};

int Describe(const DescribeArgs& a) {
  namespace r = testbed::runner;
  try {
    if (!a.update_readme.empty()) {
      for (const std::string& path : r::WriteGeneratedDocs(a.update_readme))
        std::printf("wrote %s\n", path.c_str());
      return kExitPassed;
    }
    if (!a.check_readme.empty()) {
      const std::vector<std::string> stale = r::StaleGeneratedDocs(a.check_readme);
      for (const std::string& path : stale) {
        std::fprintf(stderr, "%s: out of date with the key tables; regenerate with: %s\n",
                     path.c_str(), r::kRegenerateDocsCommand);
      }
      return stale.empty() ? kExitPassed : kExitMissed;
    }
    if (!a.topic.empty() && a.topic[0] == "cameras") {
      if (a.topic.size() != 2) {
        std::fprintf(stderr,
                     "describe cameras: expected one MODEL (an MJCF path or a bundled "
                     "model name such as scene or panda)\n");
        return kExitBadInput;
      }
      std::fputs(r::DescribeCameras(a.topic[1], a.markdown).c_str(), stdout);
      return kExitPassed;
    }
    if (a.topic.size() > 1) {
      std::fprintf(stderr, "describe: expected at most one TYPE, got %zu arguments\n",
                   a.topic.size());
      return kExitBadInput;
    }
    const std::string text =
        a.topic.empty() ? r::DescribeOverview(a.markdown) : r::DescribeType(a.topic[0], a.markdown);
    std::fputs(text.c_str(), stdout);
    return kExitPassed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "describe: %s\n", e.what());
    return kExitBadInput;
  }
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

  RunArgs run_args;
  bool no_render = false;
  CLI::App* run = AddSubcommand(app, "run",
                                "Run scenarios and write DIR/report.json, DIR/trials.csv, "
                                "DIR/summary.csv, DIR/timings.json and DIR/frames/",
                                kFiles, &run_args.files, CLI::ExistingFile);
  run->add_option("--out", run_args.out,
                  "Output directory (one scenario: DIR; several: DIR/<scenario>; "
                  "default renders/<scenario>)");
  // Checked like a scenario's `seed:` (an integer in [0, 2^53]): CLI11 would
  // wrap -1 to 2^64 - 1 and clamp 2^64 silently.
  run->add_option("--seed", run_args.seed, "Override the scenarios' random seed (0 .. 2^53)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            const bool digits = !text.empty() && text.size() <= 16 &&
                                text.find_first_not_of("0123456789") == std::string::npos;
            if (digits && std::stoull(text) <= (1ULL << 53)) return "";
            return "expected an integer in [0, 9007199254740992], got '" + text + "'";
          },
          "SEED"));
  run->add_option("--trials", run_args.trials,
                  "Monte Carlo: repeat each scenario N times with new seeded draws and report "
                  "summaries (overrides monte_carlo.trials)")
      ->check(CLI::Range(1, 100000));
  run->add_option("--sweep", run_args.sweeps,
                  "Sweep one scalar: key.path=v1,v2,… (as --set addresses it); repeatable, the "
                  "grid of all sweeps (replaces the scenario's sweep: entry for the same key)")
      ->allow_extra_args(false)
      ->take_all();
  run->add_option("-j,--jobs", run_args.jobs,
                  "Worker threads for the trials (default: every core); results do not depend "
                  "on it")
      ->check(CLI::Range(1, 1024));
  run->add_option("--shard", run_args.shard,
                  "Run only shard i of N (i/N, from 0): every N-th trial, into DIR/partial.json "
                  "for `testbed merge`");
  run->add_option("--trial", run_args.trial,
                  "Rerun trial K (the 'trial' column of trials.csv) alone: DIR/trials.csv gets "
                  "its row, the same bytes")
      ->check(CLI::Range(0, 100000));
  run->add_option("--point", run_args.point,
                  "With --trial: the sweep point (the 'point' column of trials.csv)")
      ->check(CLI::Range(0, 1000000));
  run->add_flag("--no-render", no_render, "Skip all frame rendering");
  run->add_flag("--video", run_args.video,
                "After the frames, encode DIR/video.mp4 with ffmpeg (H.264, at the render fps)");
  run->add_flag("--keep-going", run_args.keep_going,
                "Run every file that loads even when others do not (they are reported, and the "
                "exit status is still 2)");
  run->add_option("--junit", run_args.junit,
                  "Write JUnit XML to FILE: one test case per expectation, one per scenario "
                  "that could not run");

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge = AddSubcommand(
      app, "merge",
      "Merge the partial results of `run --shard i/N` (one DIR per shard, all N) into the "
      "report.json, trials.csv and summary.csv one process would have written",
      {"dirs", "Output directories of the shards"}, &merge_dirs, CLI::ExistingDirectory);
  merge->add_option("--out", merge_out, "Output directory (default renders/<scenario>)");

  std::string compare_baseline, compare_run, compare_junit;
  testbed::runner::CompareOptions compare_options;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Compare every metric of RUN_DIR with a stored BASELINE_DIR (one scenario's folder, or a "
      "multi-file run's); exit 1 on a regression");
  compare->add_option("baseline", compare_baseline, "The stored run's output directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  compare->add_option("run", compare_run, "The new run's output directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  compare
      ->add_option("--rtol", compare_options.rtol,
                   "Relative tolerance: unchanged if |new - old| <= atol + rtol*|old|")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  compare->add_option("--atol", compare_options.atol, "Absolute tolerance")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  compare->add_option("--junit", compare_junit, "Write JUnit XML: one test case per metric");

  std::vector<std::string> validate_files;
  CLI::App* validate = AddSubcommand(app, "validate", "Only check scenario files", kFiles,
                                     &validate_files, CLI::ExistingFile);

  std::vector<std::string> dump_files;
  CLI::App* dump = AddSubcommand(
      app, "dump",
      "Print the fully resolved scenario (extends merged, --set applied, defaults filled in) as "
      "YAML that validates and dumps to the same bytes again",
      kFiles, &dump_files, CLI::ExistingFile);

  DescribeArgs describe_args;
  CLI::App* describe = app.add_subcommand(
      "describe",
      "List the step, error and sensor types; with TYPE, its keys (type, unit, default, range, "
      "meaning) and metrics; `describe cameras MODEL`, the cameras of an MJCF file or bundled "
      "model");
  describe->add_option("topic", describe_args.topic, "TYPE, or cameras MODEL");
  describe->add_flag("--markdown", describe_args.markdown, "Print Markdown tables");
  describe->add_option("--update-readme", describe_args.update_readme,
                       "Rewrite the generated blocks of README FILE and docs/scenario_keys.md "
                       "beside it");
  describe->add_option("--check-readme", describe_args.check_readme,
                       "Exit 1 if README FILE or docs/scenario_keys.md beside it differ from "
                       "what --update-readme writes");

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
  if (*run) {
    run_args.render = !no_render;
    return Run(run_args, overrides);
  }
  if (*merge) return Merge(merge_dirs, merge_out);
  if (*compare) return Compare(compare_baseline, compare_run, compare_options, compare_junit);
  if (*dump) return Dump(dump_files, overrides);
  if (*describe) return Describe(describe_args);
  return Validate(validate_files, overrides);
}
