#include "runner/report/report.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <Eigen/Core>
#include <ceres/version.h>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>
#include <ompl/config.h>

namespace testbed::runner {

std::string FormatValue(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string Bound(const ExpectationResult& e) {
  if (e.min && e.max) return "in [" + FormatValue(*e.min) + ", " + FormatValue(*e.max) + "]";
  if (e.min) return ">= " + FormatValue(*e.min);
  return "<= " + FormatValue(*e.max);
}

std::string Table::ToText() const {
  std::vector<size_t> width(columns.size(), 0);
  for (size_t c = 0; c < columns.size(); ++c) width[c] = columns[c].size();
  for (const auto& row : rows) {
    for (size_t c = 0; c < row.size() && c < width.size(); ++c)
      width[c] = std::max(width[c], row[c].size());
  }
  std::ostringstream os;
  os << title << "\n";
  auto line = [&](const std::vector<std::string>& cells) {
    os << " ";
    for (size_t c = 0; c < width.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : "";
      os << " " << std::string(width[c] - cell.size(), ' ') << cell;
    }
    os << "\n";
  };
  line(columns);
  for (const auto& row : rows) line(row);
  return os.str();
}

namespace {

nlohmann::ordered_json MetricsJson(const std::map<std::string, double>& metrics) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, value] : metrics) j[name] = value;
  return j;
}

nlohmann::ordered_json ExpectationsJson(const std::vector<ExpectationResult>& expectations) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const ExpectationResult& e : expectations) {
    nlohmann::ordered_json x;
    x["metric"] = e.metric;
    if (!e.judged.empty() && e.judged != e.metric) x["judged_on"] = e.judged;
    if (e.min) x["min"] = *e.min;
    if (e.max) x["max"] = *e.max;
    x["value"] = e.value ? nlohmann::ordered_json(*e.value) : nlohmann::ordered_json(nullptr);
    x["passed"] = e.passed;
    if (e.not_applicable) x["not_applicable"] = true;
    j.push_back(x);
  }
  return j;
}

// The metric table as text, columns aligned.
void MetricRowsText(const std::map<std::string, double>& metrics,
                    const std::vector<ExpectationResult>& expectations, bool expectations_only,
                    std::ostringstream& os) {
  std::vector<MetricRow> rows = MetricTableRows(metrics, expectations);
  if (expectations_only) {
    std::erase_if(rows, [](const MetricRow& r) { return r.expected.empty(); });
    if (rows.empty()) return;
  }
  size_t width = 6;
  for (const MetricRow& r : rows) width = std::max(width, r.metric.size());
  char line[512];
  auto print = [&](const std::string& metric, const std::string& value, const std::string& expected,
                   const std::string& verdict) {
    std::snprintf(line, sizeof(line), "  %-*s %14s  %-18s %s\n", static_cast<int>(width),
                  metric.c_str(), value.c_str(), expected.c_str(), verdict.c_str());
    os << line;
  };
  print("metric", "value", "expected", "verdict");
  for (const MetricRow& r : rows) print(r.metric, r.value, r.expected, r.verdict);
}

}  // namespace

std::string Report::ToJson() const {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["description"] = description;
  j["seed"] = seed;
  j["trials"] = trials;
  j["versions"] = versions;
  if (points.empty()) {
    j["metrics"] = MetricsJson(metrics);
    j["expectations"] = ExpectationsJson(expectations);
  } else {
    j["sweep"] = sweep_keys;
    j["points"] = nlohmann::ordered_json::array();
    for (size_t p = 0; p < points.size(); ++p) {
      nlohmann::ordered_json x;
      x["point"] = p;
      x["values"] = nlohmann::ordered_json::object();
      for (size_t k = 0; k < sweep_keys.size(); ++k)
        x["values"][sweep_keys[k]] = points[p].values[k];
      x["metrics"] = MetricsJson(points[p].metrics);
      x["expectations"] = ExpectationsJson(points[p].expectations);
      x["passed"] = points[p].passed;
      j["points"].push_back(x);
    }
  }
  j["tables"] = nlohmann::ordered_json::array();
  for (const Table& t : tables) {
    nlohmann::ordered_json x;
    x["title"] = t.title;
    x["columns"] = t.columns;
    x["rows"] = t.rows;
    j["tables"].push_back(x);
  }
  j["mujoco_warnings"] = {{"count", mujoco_warning_count}, {"first", mujoco_warnings}};
  if (!tolerances.empty()) {
    j["tolerances"] = nlohmann::ordered_json::object();
    for (const auto& [metric, t] : tolerances)
      j["tolerances"][metric] = {{"rtol", t.first}, {"atol", t.second}};
  }
  if (rerun_of) j["rerun_of"] = {{"point", rerun_of->first}, {"trial", rerun_of->second}};
  if (!failures.empty()) {
    j["failures"] = nlohmann::ordered_json::array();
    for (const TrialFailure& f : failures) {
      j["failures"].push_back({{"point", f.point},
                               {"trial", f.trial},
                               {"seed", f.seed},
                               {"step", f.step},
                               {"reason", f.reason}});
    }
  }
  j["passed"] = passed;
  return j.dump(2) + "\n";
}

std::string Report::SummaryTable(bool expectations_only) const {
  std::ostringstream os;
  if (!expectations_only)
    for (const Table& t : tables) os << t.ToText() << "\n";
  os << "scenario " << scenario << " (seed " << seed;
  if (trials > 1) os << ", " << trials << " Monte Carlo trials";
  if (!points.empty()) os << ", " << points.size() << " sweep points";
  os << "): " << (passed ? "PASSED" : "FAILED") << "\n";
  if (points.empty()) MetricRowsText(metrics, expectations, expectations_only, os);
  for (size_t p = 0; p < points.size(); ++p) {
    os << "point " << p << " (";
    for (size_t k = 0; k < sweep_keys.size(); ++k)
      os << (k == 0 ? "" : ", ") << sweep_keys[k] << "=" << points[p].values[k];
    os << "): " << (points[p].passed ? "PASSED" : "FAILED") << "\n";
    MetricRowsText(points[p].metrics, points[p].expectations, expectations_only, os);
  }
  if (!failures.empty()) {
    const TrialFailure& f = failures.front();
    os << "  " << failures.size() << " trial(s) failed; the first: point " << f.point << ", trial "
       << f.trial << " (seed " << f.seed << "), step '" << f.step << "': " << f.reason
       << " (rerun it alone: --point " << f.point << " --trial " << f.trial << ")\n";
  }
  if (mujoco_warning_count > 0) {
    os << "  WARNING: MuJoCo warned " << mujoco_warning_count
       << " time(s) during this run; the first: " << mujoco_warnings.front() << "\n";
  }
  return os.str();
}

std::vector<MetricRow> MetricTableRows(const std::map<std::string, double>& metrics,
                                       const std::vector<ExpectationResult>& expectations) {
  auto judged_name = [](const ExpectationResult& e) {
    return e.judged.empty() ? e.metric : e.judged;
  };
  std::vector<MetricRow> rows;
  for (const auto& [name, value] : metrics) {
    std::vector<const ExpectationResult*> on_this;
    for (const ExpectationResult& x : expectations) {
      if (x.value && judged_name(x) == name) on_this.push_back(&x);
    }
    if (on_this.empty()) on_this.push_back(nullptr);
    for (const ExpectationResult* e : on_this) {
      rows.push_back(
          {name, FormatValue(value), e ? Bound(*e) : "", e ? (e->passed ? "ok" : "MISSED") : ""});
    }
  }
  for (const ExpectationResult& e : expectations) {
    if (!e.value) {
      rows.push_back(
          {e.metric, "-", Bound(e),
           e.not_applicable ? "n/a (its step completed in no trial)" : "MISSED (not produced)"});
    }
  }
  return rows;
}

std::map<std::string, std::string> BuildVersions() {
  return {
      {"testbed", TESTBED_VERSION},
      {"mujoco", mj_versionString()},
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"ceres", CERES_VERSION_STRING},
      {"ompl", std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                   std::to_string(OMPL_PATCH_VERSION)},
  };
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  // Per process: two writers never share a temporary file.
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      throw std::runtime_error("cannot write " + temp + ": " + std::strerror(errno));
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot rename " + temp + " to " + path + ": " + ec.message());
  }
}

}  // namespace testbed::runner
