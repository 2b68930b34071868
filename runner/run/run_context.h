#pragma once
// What a step sees while it runs: the simulated world, the servos that keep
// every robot under control, the frame recorder, the metrics it reports and
// the run's named random streams.

#include <any>
#include <deque>

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "runner/run/frame_recorder.h"
#include "runner/run/random_streams.h"
#include "runner/report/report.h"
#include "runner/report/series.h"
#include "runner/run/robot_servo.h"
#include "runner/scenario/scenario.h"
#include "runner/world/truth.h"
#include "sim/world.h"

namespace testbed::runner {

class RunContext {
 public:
  RunContext(const Scenario& scenario, std::uint64_t seed, FrameRecorder* recorder);

  const Scenario& scenario() const { return scenario_; }
  std::uint64_t seed() const { return streams_.run_seed(); }
  /// The folder where steps may write files of the run (e.g. an exported
  /// model); empty when they should write none (Monte Carlo trials after the
  /// first).
  const std::string& output_dir() const { return output_dir_; }
  void set_output_dir(std::string dir) { output_dir_ = std::move(dir); }
  sim::World& world() { return *world_; }
  /// The random stream `name` of this run (see random_streams.h). Steps use
  /// "steps.<step name>" and sub-streams "steps.<step name>.<what>".
  std::mt19937_64& Rng(const std::string& name) { return streams_.Stream(name); }
  /// nullptr when rendering is off (--no-render).
  FrameRecorder* recorder() { return recorder_; }
  /// Decorations drawn on every captured frame (e.g. a planned path); a step
  /// that sets it resets it when it is done. Its text: top left the scenario
  /// and the step (BeginStepOverlay), top right the simulated time (the
  /// recorder), bottom left the step's live status (SetStatusText).
  sim::Overlay& overlay() { return overlay_; }
  /// True while frames of the current step are being captured: the only
  /// time a step needs to spend on its status text.
  bool capturing() const { return recorder_ != nullptr && recorder_->active(); }
  /// The step's live line(s) on its frames, e.g. "ee error 1.23 mm".
  void SetStatusText(std::string text) { overlay_.text.bottom_left = std::move(text); }
  /// Called by the runner before each step: a clean overlay titled with the
  /// scenario and the step.
  void BeginStepOverlay(const std::string& step, const std::string& type);
  RobotServo& Servo(const std::string& robot);
  /// The injected truth. For scoring only: an estimator works from sensor
  /// readings and the nominal model, and every use of this is a place where
  /// a result is compared with what really is.
  const Truth& TruthForScoring() const { return truth_; }
  /// Where a step records the noise-free positions of what it measured
  /// (Truth::SetMeasuredPoints), for its own and later steps' scoring.
  Truth& TruthRecorder() { return truth_; }

  /// One physics step: on a control tick every servo updates (torques are
  /// held between ticks), then the world steps and a frame is captured if one
  /// is due.
  void StepPhysics(bool control_tick);
  /// Whether steps print what they found (their tables and solver reports
  /// go to report.json either way); off under --quiet.
  bool verbose() const { return verbose_; }
  void set_verbose(bool verbose) { verbose_ = verbose; }
  /// Progress of the current step in [0, 1], shown on a terminal.
  std::function<void(double)> report_progress = [](double) {};

  /// Records `<step>.<name>` = value; throws std::runtime_error if the value
  /// is not finite (a metric must never be NaN).
  void SetMetric(const std::string& step, const std::string& name, double value);
  const std::map<std::string, double>& metrics() const { return metrics_; }
  /// Records `<step>.<name>` = value outside report.json: what varies with
  /// the machine (a planning time) or belongs to a benchmark log, never a
  /// result (timings.json, DIR/planner_benchmark.log).
  void RecordTiming(const std::string& step, const std::string& name, double value) {
    timings_[step + "." + name] = value;
  }
  const std::map<std::string, double>& timings() const { return timings_; }

  /// A table for stdout and report.json.
  void AddTable(Table table) { tables_.push_back(std::move(table)); }
  const std::vector<Table>& tables() const { return tables_; }

  /// A series `<step>_<what>` (series.h) the step appends rows to. It
  /// records only in the run that writes files (output_dir() set: the first
  /// Monte Carlo trial); elsewhere it drops its rows. Throws
  /// std::invalid_argument if the step already has a series `what`.
  Series& AddSeries(const std::string& step, const std::string& what,
                    std::vector<std::string> columns);
  const std::deque<Series>& series() const { return series_; }

  /// An estimator's parameter errors against the truth and their Cramér–Rao
  /// variances, for the Monte Carlo efficiency (CRLB trace / empirical MSE).
  struct EstimationRecord {
    Eigen::VectorXd errors;
    Eigen::VectorXd crlb_variances;
  };
  void RecordEstimation(const std::string& step, EstimationRecord record) {
    estimations_[step] = std::move(record);
  }
  const std::map<std::string, EstimationRecord>& estimations() const { return estimations_; }

  /// One trial's share of a pooled ratio of RMS values: the numerator's and
  /// the denominator's mean square. Under Monte Carlo the summary reports
  /// <step>.pooled_<name> = sqrt(Σ numerator / Σ denominator) with a 95 %
  /// interval (pooled_<name>_ci95_low / _high).
  struct RatioSample {
    double numerator_ms = 0.0;
    double denominator_ms = 0.0;
  };
  void RecordRatio(const std::string& step, const std::string& name, RatioSample sample) {
    ratios_[step + ".pooled_" + name] = sample;
  }
  /// Keyed by the pooled metric's name, <step>.pooled_<name>.
  const std::map<std::string, RatioSample>& ratios() const { return ratios_; }

  /// Results a step hands to later steps (a calibrated model, a planned
  /// path), keyed by the producing step's name.
  template <class T>
  void Publish(const std::string& step, T value) {
    artifacts_[step] = std::move(value);
  }
  /// The artifact `step` published, or nullptr if none was (optional inputs
  /// such as an injected truth); throws std::runtime_error if it has another
  /// type.
  template <class T>
  const T* FindArtifact(const std::string& step, const std::string& what) const {
    const auto it = artifacts_.find(step);
    if (it == artifacts_.end()) return nullptr;
    const T* value = std::any_cast<T>(&it->second);
    if (value == nullptr) throw std::runtime_error("step '" + step + "' does not provide " + what);
    return value;
  }
  /// The artifact `step` published; throws std::runtime_error naming what is
  /// missing or mistyped (a scenario that orders its steps wrongly).
  template <class T>
  const T& Artifact(const std::string& step, const std::string& what) const {
    const T* value = FindArtifact<T>(step, what);
    if (value == nullptr) {
      throw std::runtime_error("no step '" + step + "' has run before this one to provide " + what);
    }
    return *value;
  }

 private:
  bool verbose_ = true;
  std::map<std::string, double> timings_;
  const Scenario& scenario_;
  std::string output_dir_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<control::NominalDynamics> dynamics_;  // the servos' shared model
  std::vector<std::unique_ptr<RobotServo>> servos_;
  RandomStreams streams_;
  Truth truth_;
  FrameRecorder* recorder_;
  sim::Overlay overlay_;
  std::map<std::string, double> metrics_;
  std::vector<Table> tables_;
  std::deque<Series> series_;  // a deque: the references steps hold stay valid
  std::map<std::string, EstimationRecord> estimations_;
  std::map<std::string, RatioSample> ratios_;
  std::map<std::string, std::any> artifacts_;
};

}  // namespace testbed::runner
