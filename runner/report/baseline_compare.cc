#include "runner/report/baseline_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "runner/report/provenance.h"
#include "runner/report/report.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

enum class Better { kEither, kLower, kHigher };

// The provenance of a run folder (its own, or its first scenario's in a
// multi-file run); null if there is none or it does not parse.
Json ReadProvenance(const fs::path& root) {
  fs::path file = root / "provenance.json";
  if (!fs::is_regular_file(file)) {
    std::vector<fs::path> found;
    if (fs::is_directory(root)) {
      for (const auto& entry : fs::directory_iterator(root)) {
        if (fs::is_regular_file(entry.path() / "provenance.json"))
          found.push_back(entry.path() / "provenance.json");
      }
    }
    if (found.empty()) return Json();
    std::sort(found.begin(), found.end());
    file = found.front();
  }
  std::ifstream in(file);
  return Json::parse(in, nullptr, false);
}

std::string DifferingProvenance(const fs::path& old_root, const fs::path& new_root) {
  const Json a = ReadProvenance(old_root), b = ReadProvenance(new_root);
  if (a.is_discarded() || b.is_discarded()) return "";
  return ProvenanceDifferences(a, b);
}

Json ReadReport(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read");
  try {
    Json j = Json::parse(in);
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    return j;
  } catch (const std::exception& e) {
    throw std::invalid_argument(path.string() + ": not a report.json: " + e.what());
  }
}

// The metrics of one report section (a run, or a point of a sweep) and the
// better side of each, from the expectations judged on it.
struct Section {
  std::map<std::string, double> metrics;
  std::map<std::string, Better> better;
  std::set<std::string> expected;  ///< the metrics an expectation judges
};

Section ReadSection(const Json& j, const fs::path& file) {
  Section s;
  const auto malformed = [&](const std::string& why) {
    return std::invalid_argument(file.string() + ": not a report.json: " + why);
  };
  if (!j.is_object() || !j.contains("metrics") || !j.at("metrics").is_object()) {
    throw malformed("expected \"metrics\" to be an object of numbers");
  }
  for (const auto& [name, value] : j.at("metrics").items()) {
    if (!value.is_number()) throw malformed("metric '" + name + "' is not a number");
  }
  if (j.contains("expectations") && !j.at("expectations").is_array()) {
    throw malformed("expected \"expectations\" to be an array");
  }
  try {
    for (const auto& [name, value] : j.at("metrics").items()) s.metrics[name] = value.get<double>();
    std::map<std::string, std::pair<bool, bool>> bounds;  // has min, has max
    for (const Json& e : j.value("expectations", Json::array())) {
      const std::string judged = e.value("judged_on", e.at("metric").get<std::string>());
      s.expected.insert(judged);
      bounds[judged].first |= e.contains("min");
      bounds[judged].second |= e.contains("max");
    }
    for (const auto& [metric, b] : bounds) {
      if (b.second && !b.first) s.better[metric] = Better::kLower;
      if (b.first && !b.second) s.better[metric] = Better::kHigher;
    }
  } catch (const Json::exception& e) {
    throw std::invalid_argument(file.string() + ": not a report.json: " + e.what());
  }
  return s;
}

// The report's "scenario" (the name its lines are reported under).
std::string ScenarioName(const Json& report, const fs::path& dir) {
  if (!report.is_object() || !report.contains("scenario")) return "scenario";
  if (!report.at("scenario").is_string()) {
    throw std::invalid_argument((dir / "report.json").string() +
                                ": not a report.json: expected \"scenario\" to be a string");
  }
  return report.at("scenario").get<std::string>();
}

std::vector<std::pair<std::string, Section>> ReadSections(const Json& j, const fs::path& file) {
  std::vector<std::pair<std::string, Section>> sections;
  if (!j.contains("points")) {
    sections.emplace_back("", ReadSection(j, file));
    return sections;
  }
  if (!j.at("points").is_array()) {
    throw std::invalid_argument(file.string() +
                                ": not a report.json: expected \"points\" to be "
                                "an array");
  }
  for (const Json& point : j.at("points")) {
    if (!point.is_object() || (point.contains("point") && !point.at("point").is_number_integer()) ||
        (point.contains("values") && !point.at("values").is_object())) {
      throw std::invalid_argument(file.string() +
                                  ": not a report.json: expected each point to be an object "
                                  "with an integer \"point\" and an object \"values\"");
    }
    std::string label = "point " + std::to_string(point.value("point", 0)) + " (";
    bool first = true;
    // items() of a temporary would dangle: the values object is kept here.
    const Json values = point.value("values", Json::object());
    for (const auto& [key, value] : values.items()) {
      label += (first ? "" : ", ") + key + "=" +
               (value.is_string() ? value.get<std::string>() : value.dump());
      first = false;
    }
    sections.emplace_back(label + "): ", ReadSection(point, file));
  }
  return sections;
}

bool Unchanged(double old_value, double new_value, const CompareOptions& o) {
  return std::abs(new_value - old_value) <= o.atol + o.rtol * std::abs(old_value);
}

// The baseline scenario's own tolerances (report.json "tolerances"), by metric.
std::map<std::string, CompareOptions> ReadTolerances(const Json& j, const fs::path& file,
                                                     const CompareOptions& defaults) {
  std::map<std::string, CompareOptions> tolerances;
  if (!j.contains("tolerances")) return tolerances;
  const auto malformed =
      std::invalid_argument(file.string() +
                            ": not a report.json: expected \"tolerances\" to map metrics to "
                            "{rtol, atol} numbers >= 0");
  if (!j.at("tolerances").is_object()) throw malformed;
  for (const auto& [metric, t] : j.at("tolerances").items()) {
    if (!t.is_object() || !t.value("rtol", Json(0)).is_number() ||
        !t.value("atol", Json(0)).is_number()) {
      throw malformed;
    }
    CompareOptions o = defaults;
    o.rtol = t.value("rtol", 0.0);
    o.atol = t.value("atol", 0.0);
    if (!(o.rtol >= 0) || !(o.atol >= 0)) throw malformed;
    tolerances[metric] = o;
  }
  return tolerances;
}

void CompareScenario(const std::string& name, const fs::path& old_file, const fs::path& new_file,
                     const CompareOptions& options, Comparison* out) {
  JUnitSuite suite{name, new_file.string(), {}};
  if (!fs::is_regular_file(new_file)) {
    out->junit.push_back(SuiteForError(name, new_file.string(), "no report.json in the new run"));
    out->changes.push_back({MetricChange::Kind::kMissing, name, "report.json", {}, {}});
    out->regressed = true;
    ++out->scenarios;
    return;
  }
  const Json old_report = ReadReport(old_file);
  const auto old_sections = ReadSections(old_report, old_file);
  const auto new_sections = ReadSections(ReadReport(new_file), new_file);
  const std::map<std::string, CompareOptions> tolerances =
      ReadTolerances(old_report, old_file, options);
  if (old_sections.size() != new_sections.size()) {
    throw std::invalid_argument(name + ": the baseline has " + std::to_string(old_sections.size()) +
                                " sweep points, the new run " +
                                std::to_string(new_sections.size()));
  }
  for (size_t i = 0; i < old_sections.size(); ++i) {
    const auto& [label, old_s] = old_sections[i];
    const Section& new_s = new_sections[i].second;
    if (new_sections[i].first != label) {
      throw std::invalid_argument(name + ": sweep point " + std::to_string(i) + " is " + label +
                                  "in the baseline but " + new_sections[i].first +
                                  "in the new run");
    }
    for (const auto& [metric, old_value] : old_s.metrics) {
      if (options.only_expected && !old_s.expected.count(metric)) continue;
      ++out->metrics;
      JUnitCase c{label + metric, "", ""};
      const auto found = new_s.metrics.find(metric);
      if (found == new_s.metrics.end()) {
        out->changes.push_back({MetricChange::Kind::kMissing, name, label + metric, old_value, {}});
        c.failure = "not produced by the new run (baseline " + FormatValue(old_value) + ")";
      } else if (const auto t = tolerances.find(metric); !Unchanged(
                     old_value, found->second, t == tolerances.end() ? options : t->second)) {
        const auto b = old_s.better.find(metric);
        const Better better = b == old_s.better.end() ? Better::kEither : b->second;
        const bool improved = (better == Better::kLower && found->second < old_value) ||
                              (better == Better::kHigher && found->second > old_value);
        out->changes.push_back(
            {improved ? MetricChange::Kind::kImproved : MetricChange::Kind::kRegressed, name,
             label + metric, old_value, found->second});
        if (!improved) {
          c.failure =
              FormatValue(found->second) + " against the baseline's " + FormatValue(old_value);
        }
      }
      if (!c.failure.empty()) out->regressed = true;
      suite.cases.push_back(c);
    }
    for (const auto& [metric, new_value] : new_s.metrics) {
      if (options.only_expected && !new_s.expected.count(metric)) continue;
      if (!old_s.metrics.count(metric))
        out->changes.push_back({MetricChange::Kind::kNew, name, label + metric, {}, new_value});
    }
  }
  if (suite.cases.empty()) suite.cases.push_back({"report", "", ""});
  out->junit.push_back(suite);
  ++out->scenarios;
}

const char* KindText(MetricChange::Kind kind) {
  switch (kind) {
    case MetricChange::Kind::kRegressed:
      return "REGRESSED";
    case MetricChange::Kind::kImproved:
      return "improved";
    case MetricChange::Kind::kMissing:
      return "MISSING";
    case MetricChange::Kind::kNew:
      return "new";
  }
  return "";
}

}  // namespace

Comparison CompareRunDirs(const std::string& baseline_dir, const std::string& run_dir,
                          const CompareOptions& options) {
  if (!(options.rtol >= 0) || !(options.atol >= 0) || !std::isfinite(options.rtol) ||
      !std::isfinite(options.atol)) {
    throw std::invalid_argument("--rtol and --atol must be finite and >= 0");
  }
  const fs::path old_root(baseline_dir), new_root(run_dir);
  if (!fs::is_directory(old_root)) throw std::invalid_argument(baseline_dir + ": not a folder");
  if (!fs::is_directory(new_root)) throw std::invalid_argument(run_dir + ": not a folder");
  Comparison out;
  out.provenance_differences = DifferingProvenance(old_root, new_root);
  if (fs::is_regular_file(old_root / "report.json")) {
    const std::string name = ScenarioName(ReadReport(old_root / "report.json"), old_root);
    CompareScenario(name, old_root / "report.json", new_root / "report.json", options, &out);
    return out;
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(old_root)) {
    if (entry.is_directory() && fs::is_regular_file(entry.path() / "report.json"))
      names.push_back(entry.path().filename().string());
  }
  if (names.empty()) {
    throw std::invalid_argument(baseline_dir +
                                ": no report.json in it or in any folder directly under it");
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    CompareScenario(name, old_root / name / "report.json", new_root / name / "report.json", options,
                    &out);
  }
  return out;
}

std::string Comparison::ToText() const {
  std::ostringstream os;
  size_t width = 6;
  for (const MetricChange& c : changes)
    width = std::max(width, c.scenario.size() + c.metric.size() + 1);
  char line[1024];
  if (!changes.empty()) {
    std::snprintf(line, sizeof(line), "  %-*s %14s %14s  %s\n", static_cast<int>(width), "metric",
                  "baseline", "new", "verdict");
    os << line;
  }
  std::map<MetricChange::Kind, int> count;
  for (const MetricChange& c : changes) {
    ++count[c.kind];
    const std::string name = c.scenario + "/" + c.metric;
    std::snprintf(line, sizeof(line), "  %-*s %14s %14s  %s\n", static_cast<int>(width),
                  name.c_str(), c.baseline ? FormatValue(*c.baseline).c_str() : "-",
                  c.current ? FormatValue(*c.current).c_str() : "-", KindText(c.kind));
    os << line;
  }
  if (!provenance_differences.empty()) {
    os << "the runs were made differently (provenance.json):\n" << provenance_differences;
  }
  os << "compared " << metrics << " metrics of " << scenarios
     << " scenario(s): " << count[MetricChange::Kind::kRegressed] << " regressed, "
     << count[MetricChange::Kind::kMissing] << " missing, " << count[MetricChange::Kind::kImproved]
     << " improved, " << count[MetricChange::Kind::kNew]
     << " new: " << (regressed ? "REGRESSION" : "no regression") << "\n";
  return os.str();
}

}  // namespace testbed::runner
