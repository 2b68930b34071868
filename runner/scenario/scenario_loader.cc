#include "runner/scenario/scenario_loader.h"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

#include "models/kinematics/robot_catalog.h"
#include "runner/scenario/yaml_reader.h"
#include "runner/steps/step_types.h"

namespace testbed::runner {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// Names end up in metric keys, file names and MJCF: keep them plain.
std::string ReadIdentifier(const YamlValue& value, const std::string& what) {
  const std::string text = value.AsString();
  static const std::regex kIdentifier("[A-Za-z][A-Za-z0-9_-]*");
  if (!std::regex_match(text, kIdentifier)) {
    value.Fail("expected " + what + " made of letters, digits, '_' or '-' (starting with a letter), got '" +
               text + "'");
  }
  return text;
}

std::string ResolvePath(const std::string& scenario_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::absolute(scenario_file).parent_path() / p).lexically_normal().string();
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
  if (auto rpy = r.Optional("rpy_deg")) o.rpy_rad = rpy->AsVector(3) * kDegToRad;
  if (auto rgba = r.Optional("rgba")) {
    const Eigen::VectorXd c = rgba->AsVector(4, Range::Between(0, 1));
    for (int i = 0; i < 4; ++i) o.rgba[static_cast<size_t>(i)] = c[i];
  }
  r.Finish();
  return o;
}

WorldSpec ParseWorld(std::optional<YamlValue> value, const std::string& file) {
  WorldSpec world;
  world.model_path = std::string(TESTBED_MODELS_DIR) + "/scene.xml";
  if (!value) return world;
  MapReader r(*value);
  r.AcceptOnly({"model", "timestep_s", "objects"});
  if (auto model = r.Optional("model")) {
    world.model_path = ResolvePath(file, model->AsString());
    if (!std::filesystem::is_regular_file(world.model_path)) {
      model->Fail("model file not found: " + world.model_path);
    }
  }
  world.timestep_s = r.Number("timestep_s", world.timestep_s, Range::Between(1e-5, 0.01));
  if (auto objects = r.Optional("objects")) {
    std::set<std::string> names;
    for (const YamlValue& o : objects->AsSequence()) world.objects.push_back(ParseObject(o, &names));
  }
  r.Finish();
  return world;
}

StepSpec ParseStep(const YamlValue& value, const Scenario& scenario, std::set<std::string>* names) {
  MapReader r(value);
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
  step.step = info->parse(r, scenario);
  r.Finish();
  return step;
}

Expectation ParseExpectation(const YamlValue& key, const YamlValue& value,
                             const Scenario& scenario) {
  const std::string metric = key.node().Scalar();
  const size_t dot = metric.find('.');
  const std::string step_name = metric.substr(0, dot);
  const auto step = std::find_if(scenario.steps.begin(), scenario.steps.end(),
                                 [&](const StepSpec& s) { return s.name == step_name; });
  if (dot == std::string::npos || step == scenario.steps.end()) {
    key.Fail("expected a metric named <step>.<metric> with a step of this scenario, got '" +
               metric + "'");
  }
  const StepTypeInfo& info = *FindStepType(step->type);
  const std::vector<std::string>& metrics = info.metrics;
  const std::string name = metric.substr(dot + 1);
  if (!StepProducesMetric(info, name)) {
    std::string known;
    for (const std::string& m : metrics) known += (known.empty() ? "" : ", ") + m;
    key.Fail("step '" + step_name + "' (" + step->type + ") has no metric '" + name +
               "' (it has: " + known + ")");
  }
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

}  // namespace

Scenario LoadScenario(const std::string& path) {
  const YamlValue document = LoadYamlFile(path);
  MapReader r(document);
  r.AcceptOnly({"name", "description", "seed", "robots", "world", "steps", "expect"});
  Scenario s;
  s.file = path;
  s.name = ReadIdentifier(r.Required("name"), "a scenario name");
  s.description = r.String("description", "");
  s.seed = static_cast<std::uint64_t>(r.Integer("seed", 0, Range::Between(0, 9.007199254740992e15)));

  const YamlValue robots = r.Required("robots");
  for (const YamlValue& robot : robots.AsSequence()) {
    const std::string name = robot.AsString();
    try {
      models::RobotByName(name);
    } catch (const std::invalid_argument& e) {
      robot.Fail(e.what());
    }
    if (std::find(s.robots.begin(), s.robots.end(), name) != s.robots.end()) {
      robot.Fail("robot '" + name + "' is listed twice");
    }
    s.robots.push_back(name);
  }
  if (s.robots.empty()) robots.Fail("expected at least one robot");

  s.world = ParseWorld(r.Optional("world"), path);

  const YamlValue steps = r.Required("steps");
  std::set<std::string> step_names;
  for (const YamlValue& step : steps.AsSequence()) s.steps.push_back(ParseStep(step, s, &step_names));
  if (s.steps.empty()) steps.Fail("expected at least one step");

  if (auto expect = r.Optional("expect")) {
    MapReader e(*expect);
    for (const auto& entry : expect->node()) {
      const std::string metric = entry.first.Scalar();
      const YamlValue key(entry.first, "expect." + metric, path);
      s.expectations.push_back(ParseExpectation(key, *e.Optional(metric), s));
    }
  }
  r.Finish();
  return s;
}

}  // namespace testbed::runner
