#include "runner/steps/calibration/circle_point_series.h"

#include <algorithm>
#include <cmath>

#include "runner/run/run_context.h"

namespace testbed::runner {
namespace {

constexpr double kFirstBinHigh_mm = 1e-3;
constexpr int kBinsPerDecade = 10;

// The bin of a pair error: 0 up to 1 µm, then ten per decade.
size_t Bin(double error_mm) {
  if (error_mm <= kFirstBinHigh_mm) return 0;
  return 1 +
         static_cast<size_t>(std::floor(kBinsPerDecade * std::log10(error_mm / kFirstBinHigh_mm)));
}

double BinHigh(size_t bin) {
  return kFirstBinHigh_mm * std::pow(10.0, static_cast<double>(bin) / kBinsPerDecade);
}

}  // namespace

void RecordCirclePointReadings(RunContext& context, const std::string& step,
                               const std::string& what, const std::string& label,
                               const std::vector<calib::JointSweep>& sweeps,
                               const std::vector<Eigen::Vector3d>& nominal_M,
                               const std::vector<Eigen::Vector3d>& cp_M) {
  const int joints = sweeps.empty() || sweeps.front().q.empty()
                         ? 0
                         : static_cast<int>(sweeps.front().q.front().size());
  std::vector<std::string> columns = {"reading", "joint"};
  for (const std::string& q : NumberedColumns("q", joints, "rad")) columns.push_back(q);
  for (const char* c : {"x_mm", "y_mm", "z_mm", "residual_nominal_mm", "residual_cp_mm"})
    columns.push_back(c);
  Series& series = context.AddSeries(step, what, columns);
  series.Plot({"Position residual per " + label + ", nominal and circle point model (mm)",
               "reading",
               {"residual_nominal_mm", "residual_cp_mm"},
               SeriesPlot::Kind::kScatter,
               /*log_y=*/true});
  if (!series.enabled()) return;
  std::vector<double> row;
  size_t i = 0;
  for (const calib::JointSweep& sweep : sweeps) {
    for (size_t k = 0; k < sweep.p_M.size(); ++k, ++i) {
      row = {static_cast<double>(i), static_cast<double>(sweep.joint + 1)};
      row.insert(row.end(), sweep.q[k].data(), sweep.q[k].data() + sweep.q[k].size());
      for (int a = 0; a < 3; ++a) row.push_back(1e3 * sweep.p_M[k][a]);
      row.push_back(1e3 * (nominal_M[i] - sweep.p_M[k]).norm());
      row.push_back(1e3 * (cp_M[i] - sweep.p_M[k]).norm());
      series.Append(row);
    }
  }
}

void RecordWorkspacePoses(RunContext& context, const std::string& step,
                          const std::vector<Eigen::VectorXd>& q,
                          const std::vector<Eigen::Vector3d>& measured,
                          const std::vector<Eigen::Vector3d>& true_M,
                          const std::vector<Eigen::Vector3d>& nominal_M,
                          const std::vector<Eigen::Vector3d>& cp_M) {
  const int joints = q.empty() ? 0 : static_cast<int>(q.front().size());
  const bool truth = !true_M.empty();
  std::vector<std::string> columns = {"pose"};
  for (const std::string& c : NumberedColumns("q", joints, "rad")) columns.push_back(c);
  for (const char* c : {"x_mm", "y_mm", "z_mm", "residual_nominal_mm", "residual_cp_mm"})
    columns.push_back(c);
  if (truth) {
    columns.push_back("error_nominal_mm");
    columns.push_back("error_cp_mm");
  }
  Series& series = context.AddSeries(step, "workspace", columns);
  if (truth) {
    series.Plot(
        {"Workspace poses: position error vs the true target, nominal and circle point "
         "model (mm)",
         "pose",
         {"error_nominal_mm", "error_cp_mm"},
         SeriesPlot::Kind::kScatter});
  } else {
    series.Plot(
        {"Workspace poses: residual against the reading, nominal and circle point "
         "model (mm)",
         "pose",
         {"residual_nominal_mm", "residual_cp_mm"},
         SeriesPlot::Kind::kScatter});
  }
  if (!series.enabled()) return;
  std::vector<double> row;
  for (size_t i = 0; i < q.size(); ++i) {
    row = {static_cast<double>(i)};
    row.insert(row.end(), q[i].data(), q[i].data() + q[i].size());
    for (int a = 0; a < 3; ++a) row.push_back(1e3 * measured[i][a]);
    row.push_back(1e3 * (nominal_M[i] - measured[i]).norm());
    row.push_back(1e3 * (cp_M[i] - measured[i]).norm());
    if (truth) {
      row.push_back(1e3 * (nominal_M[i] - true_M[i]).norm());
      row.push_back(1e3 * (cp_M[i] - true_M[i]).norm());
    }
    series.Append(row);
  }
}

void RecordPairErrorHistogram(RunContext& context, const std::string& step,
                              const std::vector<Eigen::Vector3d>& measured,
                              const std::vector<Eigen::Vector3d>& nominal_M,
                              const std::vector<Eigen::Vector3d>& cp_M) {
  Series& series = context.AddSeries(step, "pair_errors",
                                     {"bin_low_mm", "bin_high_mm", "pairs_nominal", "pairs_cp"});
  series.Plot({"Pair distance errors (seed 002 criterion), pairs per bin; bins by upper edge (mm)",
               "bin_high_mm",
               {"pairs_nominal", "pairs_cp"},
               SeriesPlot::Kind::kBars});
  if (!series.enabled()) return;
  std::vector<double> nominal, cp;
  auto count = [](std::vector<double>& bins, double error_mm) {
    const size_t b = Bin(error_mm);
    if (bins.size() <= b) bins.resize(b + 1, 0.0);
    bins[b] += 1.0;
  };
  for (size_t i = 0; i < measured.size(); ++i) {
    for (size_t j = i + 1; j < measured.size(); ++j) {
      const double d = (measured[i] - measured[j]).norm();
      count(nominal, 1e3 * std::abs(d - (nominal_M[i] - nominal_M[j]).norm()));
      count(cp, 1e3 * std::abs(d - (cp_M[i] - cp_M[j]).norm()));
    }
  }
  const size_t bins = std::max(nominal.size(), cp.size());
  nominal.resize(bins, 0.0);
  cp.resize(bins, 0.0);
  for (size_t b = 0; b < bins; ++b)
    series.Append({b == 0 ? 0.0 : BinHigh(b - 1), BinHigh(b), nominal[b], cp[b]});
}

}  // namespace testbed::runner
