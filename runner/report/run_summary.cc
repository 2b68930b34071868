#include "runner/report/run_summary.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

namespace testbed::runner {
namespace {

const char* StatusText(ScenarioOutcome::Status status) {
  switch (status) {
    case ScenarioOutcome::Status::kPassed:
      return "passed";
    case ScenarioOutcome::Status::kFailed:
      return "FAILED";
    case ScenarioOutcome::Status::kError:
      return "ERROR";
  }
  return "";
}

void Count(const std::vector<ExpectationResult>& expectations, ScenarioOutcome* outcome) {
  for (const ExpectationResult& e : expectations) {
    ++outcome->expectations;
    if (e.passed) continue;
    ++outcome->expectations_missed;
    const std::string judged = e.judged.empty() ? e.metric : e.judged;
    if (std::find(outcome->missed.begin(), outcome->missed.end(), judged) == outcome->missed.end())
      outcome->missed.push_back(judged);
  }
}

}  // namespace

ScenarioOutcome ScenarioOutcome::FromReport(const std::string& file, const std::string& out_dir,
                                            const Report& report) {
  ScenarioOutcome o;
  o.file = file;
  o.name = report.scenario;
  o.out_dir = out_dir;
  o.status = report.passed ? Status::kPassed : Status::kFailed;
  Count(report.expectations, &o);
  for (const PointReport& p : report.points) Count(p.expectations, &o);
  return o;
}

ScenarioOutcome ScenarioOutcome::FromError(const std::string& file, const std::string& message) {
  ScenarioOutcome o;
  o.file = file;
  o.name = std::filesystem::path(file).stem().string();
  o.status = Status::kError;
  o.error = message;
  return o;
}

std::string RunSummaryTable(const std::vector<ScenarioOutcome>& outcomes) {
  size_t width = 8;
  for (const ScenarioOutcome& o : outcomes) width = std::max(width, o.name.size());
  std::ostringstream os;
  char line[1024];
  std::snprintf(line, sizeof(line), "  %-*s  %-7s %13s  %s\n", static_cast<int>(width), "scenario",
                "verdict", "expectations", "missed / error");
  os << "run summary (" << outcomes.size() << " scenario files)\n" << line;
  int counts[3] = {0, 0, 0};
  for (const ScenarioOutcome& o : outcomes) {
    ++counts[static_cast<int>(o.status)];
    std::string detail = o.error;
    for (size_t i = 0; i < o.missed.size(); ++i) detail += (i == 0 ? "" : ", ") + o.missed[i];
    if (detail.size() > 200) detail = detail.substr(0, 200) + "…";
    const std::string met = o.status == ScenarioOutcome::Status::kError
                                ? "-"
                                : std::to_string(o.expectations - o.expectations_missed) + "/" +
                                      std::to_string(o.expectations) + " met";
    std::snprintf(line, sizeof(line), "  %-*s  %-7s %13s  %s\n", static_cast<int>(width),
                  o.name.c_str(), StatusText(o.status), met.c_str(), detail.c_str());
    os << line;
  }
  os << "  " << counts[0] << " passed, " << counts[1] << " failed, " << counts[2]
     << " could not run\n";
  return os.str();
}

std::string RunSummaryJson(const std::vector<ScenarioOutcome>& outcomes) {
  nlohmann::ordered_json j;
  j["scenarios"] = nlohmann::ordered_json::array();
  bool passed = true;
  for (const ScenarioOutcome& o : outcomes) {
    nlohmann::ordered_json x;
    x["file"] = o.file;
    x["name"] = o.name;
    x["verdict"] = StatusText(o.status);
    if (o.status == ScenarioOutcome::Status::kError) {
      x["error"] = o.error;
    } else {
      x["report"] = o.out_dir + "/report.json";
      x["expectations"] = o.expectations;
      x["expectations_missed"] = o.expectations_missed;
      x["missed"] = o.missed;
    }
    passed = passed && o.status == ScenarioOutcome::Status::kPassed;
    j["scenarios"].push_back(x);
  }
  j["passed"] = passed;
  return j.dump(2) + "\n";
}

}  // namespace testbed::runner
