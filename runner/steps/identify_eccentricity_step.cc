// `type: identify_eccentricity` (seed 002 §6–7): the 90 eccentricity
// parameters by Levenberg–Marquardt (on per-reading point residuals with the
// tracker frame alongside, or on eq. 18's pairs), scored by eq. 18, from the
// readings and the model a circle_point_calibration step published.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "calib/eccentricity.h"
#include "runner/run/run_context.h"
#include "runner/score/workspace_scores.h"
#include "runner/steps/circle_point_step.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_failure.h"
#include "sim/joint_eccentricity.h"

namespace testbed::runner {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

struct Config {
  std::string from;
  std::vector<int> fixed_circles = {0, 2, 4};  // centres of circles 1, 3, 5
  calib::EccentricityOptions options;
};

class IdentifyEccentricityStep : public Step {
 public:
  explicit IdentifyEccentricityStep(Config c) : c_(std::move(c)) {}
  void Run(const std::string& name, RunContext& context) const override;

 private:
  Config c_;
};

std::unique_ptr<Step> Parse(MapReader& r, const Scenario& scenario) {
  Config c;
  const YamlValue from = r.Required("from");
  c.from = from.AsString();
  bool found = false;
  for (const StepSpec& s : scenario.steps)
    found = found || (s.name == c.from && s.type == "circle_point_calibration");
  if (!found) from.Fail("no earlier circle_point_calibration step named '" + c.from + "'");
  if (auto fixed = r.Optional("fixed_circles")) {
    c.fixed_circles.clear();
    const Eigen::VectorXd v = fixed->AsVector(-1, Range::Between(1, 64));
    for (int i = 0; i < v.size(); ++i) c.fixed_circles.push_back(static_cast<int>(v[i]) - 1);
  }
  c.options.max_iterations = static_cast<int>(
      r.Integer("max_iterations", c.options.max_iterations, Range::Between(1, 1000)));
  c.options.sine_cosine_start = r.Bool("sine_cosine_start", c.options.sine_cosine_start);
  // What to fit: the combinations the readings can see (truncated SVD), or
  // all 90 numbers held by the minimum-norm prior, as the seed did.
  const std::string identify = r.String("identify", "observable");
  if (identify != "observable" && identify != "all") {
    r.Required("identify").Fail("expected 'observable' or 'all', got '" + identify + "'");
  }
  c.options.observable_only = identify == "observable";
  // What the fit minimises: one residual per reading with the tracker frame
  // alongside (linear in the readings), or the seed's eq. 18 over all pairs.
  const std::string criterion = r.String("criterion", "points");
  if (criterion != "points" && criterion != "pairs") {
    r.Required("criterion").Fail("expected 'points' or 'pairs', got '" + criterion + "'");
  }
  c.options.criterion = criterion == "points" ? calib::EccentricityOptions::Criterion::kPoints
                                              : calib::EccentricityOptions::Criterion::kPairs;
  c.options.observability.min_relative_singular_value =
      r.Number("min_relative_singular_value", c.options.observability.min_relative_singular_value,
               Range::Between(1e-12, 0.5));
  c.options.refit_frame = r.Bool("refit_frame", c.options.refit_frame);
  c.options.significance_sigma =
      r.Number("significance_sigma", c.options.significance_sigma, Range::Between(0, 100));
  c.options.prior_weight_m =
      r.Number("prior_weight_um", c.options.prior_weight_m * 1e6, Range::Between(0, 1e6)) * 1e-6;
  return std::make_unique<IdentifyEccentricityStep>(std::move(c));
}

// Series `<step>_residuals`: the fitted readings (the sweeps', then the
// identification poses') with their position residual under the circle
// point model (before) and the eccentric one (after).
void RecordResiduals(RunContext& context, const std::string& step, const CirclePointArtifact& art,
                     const std::vector<Eigen::VectorXd>& q, const std::vector<Eigen::Vector3d>& p,
                     const std::vector<Eigen::Vector3d>& before,
                     const std::vector<Eigen::Vector3d>& after) {
  Series& series = context.AddSeries(
      step, "residuals", {"reading", "joint", "residual_cp_mm", "residual_eccentric_mm"});
  series.Plot(
      {"Position residual per fitted reading, circle point model (before) and eccentric "
       "model (after) (mm)",
       "reading",
       {"residual_cp_mm", "residual_eccentric_mm"},
       SeriesPlot::Kind::kScatter,
       /*log_y=*/true});
  if (!series.enabled()) return;
  // The swept joint (from 1); 0 for a multi-joint identification pose.
  std::vector<double> joint;
  for (const calib::JointSweep& s : art.sweeps)
    joint.resize(joint.size() + s.q.size(), s.joint + 1);
  joint.resize(q.size(), 0.0);
  for (size_t i = 0; i < q.size(); ++i) {
    series.Append({static_cast<double>(i), joint[i], 1e3 * (before[i] - p[i]).norm(),
                   1e3 * (after[i] - p[i]).norm()});
  }
}

// The scaled singular values and the combinations left out (or, when all
// are fitted, held only by the prior).
void PrintObservability(const calib::Observability& o, bool truncated) {
  std::printf("scaled singular values of the fit's Jacobian at X = 0 (relative to the largest):");
  for (int i = 0; i < o.num_parameters(); ++i) {
    std::printf("%s%.1e", i % 10 ? " " : "\n  ", o.singular_values[i] / o.singular_values[0]);
  }
  const int dropped = o.num_parameters() - o.rank;
  std::printf("\n%d combinations %s below the threshold; the strongest of them:\n", dropped,
              truncated ? "left out (not identified)" : "weakly observable (held by the prior)");
  const std::vector<std::string> names = calib::EccentricityParameterNames(
      o.num_parameters() / 15, calib::EccentricModel::Form::kSineCosine);
  for (int k = 0; k < std::min(dropped, 12); ++k)
    std::printf("  sigma %.1e: %s\n", o.singular_values[o.rank + k] / o.singular_values[0],
                o.DescribeDropped(k, names).c_str());
}

// Recovery of each error function: RMS over each joint's swept angles of
// identified − injected (um for dx dy dz, urad for ex ey), as a table, the
// function_error_rms_* metrics and one series per joint.
void RecordRecovery(RunContext& context, const std::string& name, const CirclePointArtifact& art,
                    const calib::EccentricityResult& result,
                    const std::vector<sim::JointMotionErrors>& truth) {
  const int n = static_cast<int>(art.sweeps.size());
  Table recovery{"RMS over each joint's sweep of identified - injected error function (um, urad)",
                 {"joint", "dx", "dy", "dz", "ex", "ey"},
                 {}};
  static const char* const errors[5] = {"dx", "dy", "dz", "ex", "ey"};
  for (int j = 0; j < n; ++j) {
    std::vector<std::string> row = {std::to_string(j + 1)};
    const calib::JointSweep& s = art.sweeps[static_cast<size_t>(j)];
    // Both functions at the sweep's angles: the RMS below and the series.
    std::vector<std::string> columns = {"q_rad"};
    for (int k = 0; k < 5; ++k) {
      const std::string unit = k < 3 ? "_um" : "_urad";
      columns.push_back(std::string("identified_") + errors[k] + unit);
      columns.push_back(std::string("injected_") + errors[k] + unit);
    }
    Series& series = context.AddSeries(name, "error_functions_j" + std::to_string(j + 1), columns);
    series.Plot({"Joint " + std::to_string(j + 1) +
                     ": identified vs injected error functions over its angle (um, urad)",
                 "q_rad", std::vector<std::string>(columns.begin() + 1, columns.end()),
                 SeriesPlot::Kind::kScatter});
    std::vector<std::vector<double>> rows(s.q.size());
    for (size_t i = 0; i < s.q.size(); ++i) rows[i] = {s.q[i][j]};
    for (int k = 0; k < 5; ++k) {
      double s2 = 0.0;
      for (size_t i = 0; i < s.q.size(); ++i) {
        const double qj = s.q[i][j];
        const double identified = result.parameters.Evaluate(j, k, qj);
        const double true_value =
            truth[static_cast<size_t>(j)].errors[static_cast<size_t>(k)].Evaluate(qj);
        const double e = identified - true_value;
        s2 += e * e;
        rows[i].push_back(1e6 * identified);
        rows[i].push_back(1e6 * true_value);
      }
      const double rms = 1e6 * std::sqrt(s2 / static_cast<double>(std::max<size_t>(1, s.q.size())));
      row.push_back(Fmt("%.2f", rms));
      context.SetMetric(name,
                        "function_error_rms_j" + std::to_string(j + 1) + "_" + errors[k] +
                            (k < 3 ? "_um" : "_urad"),
                        rms);
    }
    recovery.rows.push_back(std::move(row));
    if (series.enabled()) {
      for (const std::vector<double>& r : rows) series.Append(r);
    }
  }
  context.AddTable(std::move(recovery));
}

// The first harmonic's part `which` (0: D, 1: A, 2: φ) of an injected error.
double FirstHarmonic(const sim::PeriodicError& e, int which) {
  if (which == 0) return e.offset;
  if (e.terms.empty()) return 0.0;
  return which == 1 ? e.terms.front().amplitude : e.terms.front().phase_rad;
}

// Tables 5–7 layouts, as data (report.json) and text (printed once per run):
// injected / identified per entry, or identified alone without a truth.
void ReportParameterTables(RunContext& context, const CirclePointArtifact& art,
                           const calib::EccentricityResult& result,
                           const std::vector<sim::JointMotionErrors>& truth, bool injected) {
  const char* titles[3] = {"Table 5 layout. Eccentricity displacement parameters D",
                           "Table 6 layout. Eccentricity amplitude parameters A",
                           "Table 7 layout. Eccentricity phase difference parameters phi (rad)"};
  const char* cols[5] = {"dx (mm)", "dy (mm)", "dz (mm)", "ex (deg)", "ey (deg)"};
  const int n = static_cast<int>(truth.size());
  for (int t = 0; t < 3; ++t) {
    std::string title = titles[t];
    title.append(art.measured
                     ? (injected ? ": injected / identified" : ": injected (none) / identified")
                     : ": identified");
    Table table{title, {"joint"}, {}};
    for (const char* c : cols) table.columns.push_back(c);
    const Eigen::MatrixXd& id = t == 0   ? result.parameters.D
                                : t == 1 ? result.parameters.A
                                         : result.parameters.phi;
    for (int j = 0; j < n; ++j) {
      std::vector<std::string> row = {std::to_string(j + 1)};
      for (int k = 0; k < 5; ++k) {
        const double unit = t == 2 ? 1.0 : (k < 3 ? 1e3 : 1.0 / kDeg);
        std::string cell;
        if (art.measured) {
          cell = Fmt("%.6f", FirstHarmonic(
                                 truth[static_cast<size_t>(j)].errors[static_cast<size_t>(k)], t) *
                                 unit);
          cell.append(" / ");
        }
        cell.append(Fmt("%.6f", id(j, k) * unit));
        row.push_back(cell);
      }
      table.rows.push_back(std::move(row));
    }
    context.AddTable(std::move(table));
  }
}

// Where the model is used: the circle point step's fresh workspace poses,
// scored for the eccentric model beside the circle point one: against the
// readings (pairs), and against the truth when the readings were measured.
void ScoreWorkspacePoses(RunContext& context, const std::string& name, const std::string& from,
                         const CirclePointArtifact& art, const calib::EccentricModel& fitted,
                         const calib::EccentricityResult& result) {
  const calib::PosePoints& ws = art.workspace;
  if (ws.q.empty()) return;
  const std::vector<Eigen::Vector3d> cp_M =
      calib::ModelPoints(art.result.model.chain, ws.q, art.result.reflector_F);
  const std::vector<Eigen::Vector3d> ecc_M =
      calib::EccentricModelPoints(fitted, ws.q, result.parameters);
  if (!art.measured) {
    const calib::DistanceErrors cp = calib::PairwiseDistanceErrors(ws.p_M, cp_M);
    const calib::DistanceErrors ecc = calib::PairwiseDistanceErrors(ws.p_M, ecc_M);
    score::RecordWorkspacePairErrors(context, name, "", ecc);
    score::RecordWorkspacePairErrors(context, name, "_cp", cp);
    context.SetMetric(name, "workspace_pair_error_ratio_vs_cp", ecc.average_m / cp.average_m);
    return;
  }
  const std::vector<Eigen::Vector3d>& true_M =
      context.TruthForScoring().MeasuredPoints(WorkspaceTruthKey(from));
  const score::WorkspaceScore cp = score::ScoreWorkspace(ws.p_M, true_M, cp_M);
  const score::WorkspaceScore ecc = score::ScoreWorkspace(ws.p_M, true_M, ecc_M);
  if (context.verbose())
    std::printf(
        "Workspace (%d fresh multi-joint poses): pair distance error avg %.4f mm, max %.4f mm "
        "(circle point %.4f / %.4f); position vs truth RMS %.4f mm, max %.4f mm (circle point "
        "%.4f / %.4f)\n",
        static_cast<int>(ws.q.size()), ecc.pairs.average_m * 1e3, ecc.pairs.max_m * 1e3,
        cp.pairs.average_m * 1e3, cp.pairs.max_m * 1e3, ecc.position_rms_m * 1e3,
        ecc.position_max_m * 1e3, cp.position_rms_m * 1e3, cp.position_max_m * 1e3);
  score::RecordWorkspaceScore(context, name, "", ecc);
  score::RecordWorkspaceScore(context, name, "_cp", cp);
  context.SetMetric(name, "workspace_pair_error_ratio_vs_cp",
                    ecc.pairs.average_m / cp.pairs.average_m);
  context.SetMetric(name, "workspace_position_rms_ratio_vs_cp",
                    ecc.position_rms_m / cp.position_rms_m);
}

// The fit's own figures: in-sample criterion, convergence, observability.
void RecordFitMetrics(RunContext& context, const std::string& name, const CirclePointArtifact& art,
                      const calib::EccentricityResult& result, int joints) {
  context.SetMetric(name, "distance_error_avg_mm", result.after.average_m * 1e3);
  context.SetMetric(name, "distance_error_max_mm", result.after.max_m * 1e3);
  context.SetMetric(name, "improvement_over_cp_pct",
                    100.0 * (art.cp_average_m - result.after.average_m) / result.after.average_m);
  // Always 1 when the step completes (RequireConverged); kept for the
  // scenario files that bound it.
  context.SetMetric(name, "converged", result.solver.converged() ? 1.0 : 0.0);
  context.SetMetric(name, "iterations", result.solver.iterations);
  context.SetMetric(name, "parameters", 15.0 * joints);
  context.SetMetric(name, "observable_parameters", result.observability.rank);
  if (result.significant_components >= 0)
    context.SetMetric(name, "significant_components", result.significant_components);
  context.SetMetric(name, "condition_number", result.observability.condition_number());
  context.SetMetric(name, "identified_condition_number",
                    result.observability.identified_condition_number());
}

void IdentifyEccentricityStep::Run(const std::string& name, RunContext& context) const {
  const CirclePointArtifact& art =
      context.Artifact<CirclePointArtifact>(c_.from, "the circle point readings and model");
  // The fitted readings: the sweeps', then the multi-joint identification
  // poses' (if the protocol measured any).
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector3d> p;
  for (const calib::JointSweep& s : art.sweeps) {
    q.insert(q.end(), s.q.begin(), s.q.end());
    p.insert(p.end(), s.p_M.begin(), s.p_M.end());
  }
  q.insert(q.end(), art.identification.q.begin(), art.identification.q.end());
  p.insert(p.end(), art.identification.p_M.begin(), art.identification.p_M.end());
  std::vector<Eigen::Vector3d> fixed;
  for (const int k : c_.fixed_circles) {
    if (k >= static_cast<int>(art.result.circles.size())) {
      throw std::runtime_error("fixed circle " + std::to_string(k + 1) + " does not exist");
    }
    fixed.push_back(art.result.circles[static_cast<size_t>(k)].center);
  }
  const calib::EccentricModel model(art.result.model.chain, art.result.reflector_F);
  const auto wall0 = std::chrono::steady_clock::now();
  calib::EccentricityResult result;
  try {
    result = calib::IdentifyEccentricity(model, q, p, fixed, c_.options);
  } catch (const std::invalid_argument& e) {
    throw StepFailure(std::string("eccentricity identification impossible: ") + e.what());
  }
  calib::RequireConverged(result.solver, "the eccentricity fit (Levenberg-Marquardt)");
  const double solve_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // The model to predict with: the fitted motion in the re-fitted frame.
  const calib::EccentricModel fitted = calib::WithFrameCorrection(model, result);
  RecordResiduals(context, name, art, q, p,
                  calib::ModelPoints(art.result.model.chain, q, art.result.reflector_F),
                  calib::EccentricModelPoints(fitted, q, result.parameters));

  // Scoring: the injected eccentricities (truth), if any; readings from a
  // file have none, and the injected columns and the recovery of each error
  // function are left out.
  const int n = model.chain().num_joints();
  const std::vector<sim::JointMotionErrors>* injection =
      art.measured ? context.TruthForScoring().Eccentricity(art.robot) : nullptr;
  const std::vector<sim::JointMotionErrors> none(static_cast<size_t>(n));
  const std::vector<sim::JointMotionErrors>& truth = injection ? *injection : none;
  if (context.verbose()) {
    std::printf("\n[%s] %s; solve %.2f s wall\n", name.c_str(), result.FullReport().c_str(),
                solve_s);
    PrintObservability(result.observability, c_.options.observable_only);
  }
  ReportParameterTables(context, art, result, truth, injection != nullptr);
  if (art.measured) RecordRecovery(context, name, art, result, truth);
  if (context.verbose())
    std::printf(
        "\nDistance error after: average %.4f mm, max %.4f mm (circle point: %.4f / %.4f; seed 002 "
        "test 2: 0.4031 / 1.4906 -> 0.1096 / 0.8673)\n",
        result.after.average_m * 1e3, result.after.max_m * 1e3, art.cp_average_m * 1e3,
        art.cp_max_m * 1e3);
  // The hold-out readings of the circle point step, never fitted.
  if (!art.validation_p_M.empty()) {
    const calib::DistanceErrors validation = calib::PairwiseDistanceErrors(
        art.validation_p_M,
        calib::EccentricModelPoints(fitted, art.validation_q, result.parameters));
    if (context.verbose())
      std::printf("Hold-out distance error: average %.4f mm, max %.4f mm (%ld pairs)\n",
                  validation.average_m * 1e3, validation.max_m * 1e3, validation.pairs);
    context.SetMetric(name, "validation_distance_error_avg_mm", validation.average_m * 1e3);
    context.SetMetric(name, "validation_distance_error_max_mm", validation.max_m * 1e3);
  }
  ScoreWorkspacePoses(context, name, c_.from, art, fitted, result);
  std::fflush(stdout);
  RecordFitMetrics(context, name, art, result, n);
}

}  // namespace

StepTypeInfo IdentifyEccentricityStepType() {
  return {"identify_eccentricity",
          "seed 002: 90 joint-eccentricity parameters by Levenberg–Marquardt on per-reading point "
          "residuals with the tracker frame (or eq. 18's pair distances), scored by eq. 18",
          IdentifyEccentricityMetrics(),
          &Parse,
          {"", IdentifyEccentricityKeys()}};
}

}  // namespace testbed::runner
