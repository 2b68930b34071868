#include "runner/scenario/scenario_loader.h"
#include "models/description/data_directory.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "models/description/robot_catalog.h"
#include "models/description/text_file.h"
#include "runner/scenario/identifiers.h"
#include "runner/scenario/renamed_metrics.h"
#include "runner/scenario/scenario_docs.h"
#include "runner/scenario/scenario_document.h"
#include "runner/scenario/scenario_fields.h"
#include "runner/scenario/scenario_robots.h"
#include "runner/scenario/yaml_reader.h"
#include "runner/run/monte_carlo.h"
#include "runner/steps/step_types.h"
#include "sim/integrators.h"

namespace testbed::runner {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Names end up in metric keys, file names and MJCF: keep them plain.
std::string ReadIdentifier(const YamlValue& value, const std::string& what) {
  const std::string text = value.AsString();
  if (!IsPlainName(text)) {
    // A runaway name is not echoed whole.
    const std::string shown =
        text.size() > 40 ? text.substr(0, 40) + "…' (" + std::to_string(text.size()) + " characters"
                         : text + "'";
    value.Fail("expected " + what + " of at most " + std::to_string(kMaxNameLength) +
               " letters, digits, '_' or '-' (starting with a letter), got '" + shown +
               (text.size() > 40 ? ")" : ""));
  }
  return text;
}

sim::WorldObject ParseObject(const YamlValue& value, std::set<std::string>* names) {
  MapReader r(value);
  sim::WorldObject o;
  const YamlValue name = r.Required("name");
  o.name = ReadIdentifier(name, "an object name");
  if (!names->insert(o.name).second) name.Fail("duplicate object name '" + o.name + "'");
  const YamlValue shape = r.Required("shape");
  if (!sim::ParseObjectShape(shape.AsString(), &o.shape)) {
    shape.Fail("expected one of: sphere, box, capsule, cylinder; got '" + shape.AsString() + "'");
  }
  const int n = sim::ObjectSizeCount(o.shape);
  o.size_m.head(n) = r.Required("size_m").AsVector(n, Range::Positive());
  o.position_m = r.Required("position_m").AsVector(3);
  o.rpy_rad = r.Vector("rpy_deg", Eigen::Vector3d::Zero()) * kDegToRad;
  if (auto rgba = r.Optional("rgba")) {
    const Eigen::VectorXd c = rgba->AsVector(4, Range::Between(0, 1));
    for (int i = 0; i < 4; ++i) o.rgba[static_cast<size_t>(i)] = c[i];
  }
  r.Finish();
  return o;
}

void ParseWorld(YamlValue value, Scenario* scenario) {
  WorldSpec& world = scenario->world;
  world.model_path = models::ModelsDirectory() + "/scene.xml";
  world.model_where = {value.where().file, 0, 0};
  MapReader r(value);
  r.AcceptOnly({"model", "timestep_s", "integrator", "objects", "errors", "sensors"});
  if (auto model = r.Optional("model")) {
    world.model_path = ResolvePath(*model);
    world.model_where = model->where();
    if (!models::IsRegularFile(world.model_path)) {
      model->Fail("model file not found: " + world.model_path);
    }
  }
  // The resolved document names the model absolutely, so that a dump
  // validates wherever it is saved.
  YAML::Node(value.node())["model"] = world.model_path;
  world.timestep_s = r.Number("timestep_s", world.timestep_s, Range::Between(1e-5, 0.01));
  if (auto integrator = r.Optional("integrator")) {
    const std::string name = integrator->AsString();
    const std::optional<int> chosen = sim::IntegratorByName(name);
    if (!chosen)
      integrator->Fail("expected one of: " + sim::IntegratorNames() + "; got '" + name + "'");
    world.integrator = *chosen;
  }
  if (auto objects = r.Optional("objects")) {
    std::set<std::string> names;
    for (const YamlValue& o : objects->AsSequence())
      world.objects.push_back(ParseObject(o, &names));
  }
  if (auto errors = r.Optional("errors"))
    world.errors = ParseWorldFeatures(*errors, "errors", ErrorTypes(), *scenario);
  if (auto sensors = r.Optional("sensors")) {
    for (const YamlValue& s : sensors->AsSequence()) {
      if (!s.IsMap() || !s.node()["name"]) s.Fail("expected a sensor with a 'name'");
      const YamlValue name = s.Child(s.node()["name"], ChildPath(s.key_path(), "name"));
      const std::string text = ReadIdentifier(name, "a sensor name");
      if (std::count(world.sensor_names.begin(), world.sensor_names.end(), text)) {
        name.Fail("duplicate sensor name '" + text + "'");
      }
      world.sensor_names.push_back(text);
    }
    world.sensors = ParseWorldFeatures(*sensors, "sensors", SensorTypes(), *scenario);
  }
  r.Finish();
}

StepSpec ParseStep(const YamlValue& value, const Scenario& scenario, std::set<std::string>* names) {
  MapReader r(value, &StepCommonKeys());
  StepSpec step;
  step.where = value.where();
  const YamlValue name = r.Required("name");
  step.name = ReadIdentifier(name, "a step name");
  if (!names->insert(step.name).second) name.Fail("duplicate step name '" + step.name + "'");
  const YamlValue type = r.Required("type");
  step.type = type.AsString();
  const StepTypeInfo* info = FindStepType(step.type);
  if (info == nullptr) {
    std::string known;
    for (const StepTypeInfo& t : StepTypes()) known += (known.empty() ? "" : ", ") + t.type;
    type.Fail("unknown step type '" + step.type + "' (expected one of: " + known + ")");
  }
  r.UseKeys(&info->keys);
  step.step = info->parse(r, scenario);
  r.Finish();
  return step;
}

Expectation ParseBounds(const std::string& metric, const YamlValue& value) {
  MapReader r(value);
  Expectation e;
  e.metric = metric;
  e.where = value.where();
  if (auto min = r.Optional("min")) e.min = min->AsNumber();
  if (auto max = r.Optional("max")) e.max = max->AsNumber();
  r.Finish();
  if (!e.min && !e.max) value.Fail("expected at least one of 'min' or 'max'");
  if (e.min && e.max && *e.min > *e.max) value.Fail("'min' is greater than 'max'");
  return e;
}

// Metrics only a Monte Carlo summary has: <step>.efficiency (with its
// interval), <step>.trials and <step>.pooled_<metric> (with its interval)
// for a metric the step produces.
bool IsMonteCarloOnlyMetric(const StepTypeInfo& info, const std::string& name) {
  if (name == "efficiency" || name == "efficiency_ci95_low" || name == "efficiency_ci95_high" ||
      name == "trials") {
    return true;
  }
  const std::string pooled = "pooled_";
  if (name.rfind(pooled, 0) != 0) return false;
  std::string base = name.substr(pooled.size());
  for (const std::string suffix : {"_ci95_low", "_ci95_high"}) {
    if (base.size() > suffix.size() &&
        base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
      base.resize(base.size() - suffix.size());
      break;
    }
  }
  return StepProducesMetric(info, base);
}

// A metric name is <step>.<metric>; under Monte Carlo it is
// <step>.<metric>.<summary> or a Monte-Carlo-only metric (above).
// `metric` as the file names it (`key`'s text) or, for a renamed metric,
// its current name.
Expectation ParseExpectation(const std::string& metric, const YamlValue& key,
                             const YamlValue& value, const Scenario& scenario) {
  const size_t dot = metric.find('.');
  const std::string step_name = metric.substr(0, dot);
  const auto step = std::find_if(scenario.steps.begin(), scenario.steps.end(),
                                 [&](const StepSpec& s) { return s.name == step_name; });
  if (dot == std::string::npos || step == scenario.steps.end()) {
    key.Fail("expected a metric named <step>.<metric> with a step of this scenario, got '" +
             metric + "'");
  }
  const StepTypeInfo& info = *FindStepType(step->type);
  std::string name = metric.substr(dot + 1);
  if (const std::string current = CurrentMetricName(step->type, name); !current.empty()) {
    // A file of an earlier version: judged on the metric's current name.
    std::fprintf(stderr, "warning: %s: expect.%s: the metric '%s' is now '%s'; judged on it\n",
                 key.where().ToString().c_str(), metric.c_str(), name.c_str(), current.c_str());
    return ParseExpectation(step_name + "." + current, key, value, scenario);
  }
  // Every step's share of trials it completed (study_runner.h), in any run.
  if (name == "success_rate" || name == "success_rate_ci95_low" ||
      name == "success_rate_ci95_high") {
    return ParseBounds(metric, value);
  }
  const bool monte_carlo = scenario.monte_carlo_trials > 1;
  const bool mc_only = monte_carlo && IsMonteCarloOnlyMetric(info, name);
  if (monte_carlo && !mc_only) {
    const size_t last = name.rfind('.');
    const auto& suffixes = SummarySuffixes();
    const std::string suffix = last == std::string::npos ? "" : name.substr(last + 1);
    if (std::find(suffixes.begin(), suffixes.end(), suffix) == suffixes.end()) {
      std::string known;
      for (const std::string& s : suffixes) known += (known.empty() ? "" : ", ") + s;
      key.Fail("under monte_carlo a metric needs a summary suffix (" + known +
               ") or is <step>.efficiency or <step>.pooled_<metric>, got '" + metric + "'");
    }
    name = name.substr(0, last);
  }
  if (!monte_carlo && !StepProducesMetric(info, name)) {
    // A Monte Carlo summary asked of a single run: say what it needs.
    const size_t last = name.rfind('.');
    const auto& suffixes = SummarySuffixes();
    const bool summary =
        last != std::string::npos &&
        std::find(suffixes.begin(), suffixes.end(), name.substr(last + 1)) != suffixes.end() &&
        StepProducesMetric(info, name.substr(0, last));
    if (summary || IsMonteCarloOnlyMetric(info, name)) {
      key.Fail("'" + metric +
               "' is a Monte Carlo summary: it needs monte_carlo: {trials: N} with N > 1 "
               "(or run --trials N)");
    }
  }
  if (!mc_only && !StepProducesMetric(info, name)) {
    std::string list;
    for (const MetricDoc& m : info.metrics) list += (list.empty() ? "" : ", ") + m.name;
    key.Fail("step '" + step_name + "' (" + step->type + ") has no metric '" + name +
             "' (it has: " + list + ")");
  }
  return ParseBounds(metric, value);
}

// `tolerances:` is a map of metric names (<step>.<metric>[.<summary>], a
// step of this scenario) to {rtol, atol}, each finite and ≥ 0.
void ParseTolerances(const YamlValue& value, Scenario* s) {
  if (!value.IsMap()) value.Fail("expected a map of metrics to {rtol: R, atol: A}");
  MapReader r(value);
  for (const auto& entry : value.node()) {
    const std::string metric = entry.first.Scalar();
    const YamlValue bounds = *r.Optional(metric);
    const std::string step = metric.substr(0, metric.find('.'));
    const bool known = std::any_of(s->steps.begin(), s->steps.end(),
                                   [&](const StepSpec& spec) { return spec.name == step; });
    if (metric.find('.') == std::string::npos || !known) {
      bounds.Fail("expected a metric named <step>.<metric> with a step of this scenario, got '" +
                  metric + "'");
    }
    MapReader b(bounds);
    MetricTolerance t;
    const auto rtol = b.Optional("rtol");
    const auto atol = b.Optional("atol");
    if (rtol) t.rtol = rtol->AsNumber(Range::Between(0, 1e300));
    if (atol) t.atol = atol->AsNumber(Range::Between(0, 1e300));
    b.Finish();
    if (!rtol && !atol) bounds.Fail("expected at least one of 'rtol' or 'atol'");
    s->tolerances[metric] = t;
  }
}

// `sweep:` is a map of key paths to non-empty lists of values (any YAML: a
// scalar, a list such as a position, a map). Whether a
// path names a value of the scenario, and each value has its type, is
// checked when the points are loaded (the values applied as overrides).
std::vector<SweepAxis> ParseSweep(const YamlValue& value) {
  if (!value.IsMap() || value.node().size() == 0) {
    value.Fail(
        "expected a map of key paths to lists of values, e.g. "
        "{steps.calibration.poses: [10, 20, 50]}");
  }
  std::vector<SweepAxis> axes;
  MapReader r(value);
  for (const auto& entry : value.node()) {
    SweepAxis axis;
    axis.key = entry.first.Scalar();
    const YamlValue values = *r.Optional(axis.key);
    if (axis.key == "sweep" || axis.key.rfind("sweep.", 0) == 0) {
      values.Fail("a sweep cannot sweep itself");
    }
    if (!values.IsSequence() || values.node().size() == 0) {
      values.Fail("expected a non-empty list of values");
    }
    for (const YamlValue& v : values.AsSequence()) axis.values.push_back(SweepValueText(v.node()));
    axes.push_back(std::move(axis));
  }
  return axes;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides,
                      const std::vector<std::string>& point) {
  const ScenarioDocument doc = LoadScenarioDocument(path, overrides, point);
  const YamlValue document = doc.Root();
  MapReader r(document, &ScenarioKeys());
  r.AcceptOnly({"name", "description", "seed", "monte_carlo", "sweep", "robots", "world", "steps",
                "tolerances", "expect"});
  Scenario s;
  s.file = path;
  s.name = ReadIdentifier(r.Required("name"), "a scenario name");
  s.description = r.String("description", "");
  s.seed =
      static_cast<std::uint64_t>(r.Integer("seed", 0, Range::Between(0, 9.007199254740992e15)));

  if (auto mc = r.Optional("monte_carlo")) {
    MapReader m(*mc);
    s.monte_carlo_trials =
        static_cast<int>(m.Required("trials").AsInteger(Range::Between(1, 100000)));
    m.Finish();
  }

  if (auto sweep = r.Optional("sweep")) s.sweep = ParseSweep(*sweep);

  ParseRobots(r.Required("robots"), &s);

  if (!r.Has("world")) YAML::Node(document.node())["world"] = YAML::Node(YAML::NodeType::Map);
  ParseWorld(r.Required("world"), &s);

  const YamlValue steps = r.Required("steps");
  std::set<std::string> step_names;
  for (const YamlValue& step : steps.AsSequence())
    s.steps.push_back(ParseStep(step, s, &step_names));
  if (s.steps.empty()) steps.Fail("expected at least one step");

  if (auto expect = r.Optional("expect")) {
    MapReader e(*expect);
    for (const auto& entry : expect->node()) {
      const std::string metric = entry.first.Scalar();
      const YamlValue key = expect->Child(entry.first, "expect." + metric);
      // An empty key (`: …`) names no metric; asking the map for it would
      // escape as an unlocated key-table error.
      if (metric.empty()) key.Fail("expected a metric named <step>.<metric>, got an empty key");
      s.expectations.push_back(ParseExpectation(key.node().Scalar(), key, *e.Optional(metric), s));
    }
  }
  if (auto tolerances = r.Optional("tolerances")) ParseTolerances(*tolerances, &s);
  r.Finish();
  s.resolved_document = DumpDocument(doc.root);
  return s;
}

}  // namespace testbed::runner
