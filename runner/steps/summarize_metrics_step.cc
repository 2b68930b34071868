#include "runner/steps/summarize_metrics_step.h"

#include <algorithm>
#include <map>

#include "runner/run/run_context.h"
#include "runner/scenario/identifiers.h"
#include "runner/scenario/scenario.h"
#include "runner/steps/step_types.h"
#include "runner/steps/step_docs.h"

namespace testbed::runner {
namespace {

struct Ratio {
  std::string numerator;
  std::string denominator;
};

class SummarizeMetricsStep : public Step {
 public:
  SummarizeMetricsStep(std::map<std::string, std::string> copies,
                       std::map<std::string, Ratio> ratios)
      : copies_(std::move(copies)), ratios_(std::move(ratios)) {}

  void Run(const std::string& name, RunContext& context) const override {
    auto value = [&](const std::string& metric) {
      const auto it = context.metrics().find(metric);
      if (it == context.metrics().end()) {
        throw std::runtime_error("step '" + name + "': metric " + metric + " was not produced");
      }
      return it->second;
    };
    for (const auto& [target, source] : copies_) context.SetMetric(name, target, value(source));
    for (const auto& [target, r] : ratios_) {
      const double den = value(r.denominator);
      if (den == 0.0)
        throw std::runtime_error("step '" + name + "': " + r.denominator + " is zero");
      context.SetMetric(name, target, value(r.numerator) / den);
    }
  }

 private:
  std::map<std::string, std::string> copies_;
  std::map<std::string, Ratio> ratios_;
};

// A source must be <earlier step>.<one of its metrics>.
std::string ReadSource(const YamlValue& v, const Scenario& scenario) {
  const std::string metric = v.AsString();
  const size_t dot = metric.find('.');
  const std::string step = metric.substr(0, dot);
  const auto it = std::find_if(scenario.steps.begin(), scenario.steps.end(),
                               [&](const StepSpec& s) { return s.name == step; });
  if (dot == std::string::npos || it == scenario.steps.end() ||
      !StepProducesMetric(*FindStepType(it->type), metric.substr(dot + 1))) {
    v.Fail("expected a metric <step>.<metric> of an earlier step, got '" + metric + "'");
  }
  return metric;
}

std::unique_ptr<Step> Parse(MapReader& r, const Scenario& scenario) {
  std::map<std::string, std::string> copies;
  std::map<std::string, Ratio> ratios;
  if (auto copy = r.Optional("copy")) {
    MapReader m(*copy);
    for (const auto& entry : copy->node()) {
      const std::string target = entry.first.Scalar();
      const YamlValue v = *m.Optional(target);
      if (!IsMetricName(target)) v.Fail("expected a metric name [a-z][a-z0-9_]* (at most 128)");
      copies[target] = ReadSource(v, scenario);
    }
  }
  if (auto ratio = r.Optional("ratio")) {
    MapReader m(*ratio);
    for (const auto& entry : ratio->node()) {
      const std::string target = entry.first.Scalar();
      const YamlValue v = *m.Optional(target);
      const std::vector<YamlValue> pair = v.AsSequence();
      if (pair.size() != 2 || !IsMetricName(target)) {
        v.Fail(
            "expected [numerator, denominator] metrics and a name [a-z][a-z0-9_]* (at most 128)");
      }
      ratios[target] = {ReadSource(pair[0], scenario), ReadSource(pair[1], scenario)};
    }
  }
  if (copies.empty() && ratios.empty()) r.self().Fail("expected 'copy' or 'ratio' entries");
  return std::make_unique<SummarizeMetricsStep>(std::move(copies), std::move(ratios));
}

}  // namespace

StepTypeInfo SummarizeMetricsStepType() {
  return {"summarize_metrics",
          "names copies and ratios of earlier steps' metrics",
          SummarizeMetricsMetrics(),
          &Parse,
          {"", SummarizeMetricsKeys()}};
}

}  // namespace testbed::runner
