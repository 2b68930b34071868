#include "runner/report/describe.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "runner/scenario/scenario_docs.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_types.h"
#include "runner/world/world_feature.h"
#include "sim/head_motion.h"

namespace testbed::runner {
namespace {

// One describable thing: a step type, a world feature type or render.
struct Topic {
  std::string type;
  std::string kind;  // "step type", "world.errors type", ...
  std::string summary;
  const KeyTable* keys;
  const std::vector<MetricDoc>* metrics;  // nullptr: none
};

const KeyTable& RenderTopicKeys() { return RenderKeys(); }

std::vector<Topic> Topics() {
  std::vector<Topic> topics;
  topics.push_back({"scenario", "top level", "the keys at the top of a scenario file",
                    &ScenarioKeys(), nullptr});
  topics.push_back({"world", "map of the top level",
                    "the simulated cell: its MJCF model, physics, obstacles, injected errors "
                    "and sensors",
                    &WorldKeys(), nullptr});
  for (const StepTypeInfo& t : StepTypes())
    topics.push_back({t.type, "step type", t.summary, &t.keys, &t.metrics});
  for (const WorldFeatureType& t : ErrorTypes())
    topics.push_back({t.type, "world.errors type", t.summary, &t.keys, nullptr});
  for (const WorldFeatureType& t : SensorTypes())
    topics.push_back({t.type, "world.sensors type", t.summary, &t.keys, nullptr});
  topics.push_back({"render", "map of a step",
                    "the frames a step records (off-screen PNG under DIR/frames/)",
                    &RenderTopicKeys(), nullptr});
  return topics;
}

std::string Join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

// Words of `text` on lines of at most `width` characters after `indent`.
std::string Wrap(const std::string& text, const std::string& indent, size_t width = 78) {
  std::istringstream words(text);
  std::string word, line, out;
  while (words >> word) {
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

std::string DefaultText(const KeyDoc& k) {
  return k.default_text.empty() ? "none (not used)" : k.default_text;
}

// The link target of a topic's Markdown section "### `TYPE` (KIND)" as
// GitHub makes it: spaces become '-', '.' goes ("robot_geometry-worlderrors-type").
std::string Anchor(const std::string& type, const std::string& kind) {
  std::string anchor;
  for (const char c : type + " " + kind) {
    if (c == ' ')
      anchor += '-';
    else if (c != '.')
      anchor += c;
  }
  return anchor;
}

// A map with a table of its own points to it (in Markdown, to its section).
std::string Meaning(const KeyDoc& k, bool markdown) {
  if (k.nested == nullptr) return k.meaning;
  std::string type, anchor;
  for (const Topic& t : Topics()) {
    if (t.keys != k.nested) continue;
    type = t.type;
    anchor = Anchor(t.type, t.kind);
  }
  return k.meaning + " (its keys: " +
         (markdown ? "[" + type + "](#" + anchor + ")" : "testbed describe " + type) + ")";
}

std::string Cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string Code(const std::string& text) { return "`" + text + "`"; }

const Topic& FindTopic(const std::vector<Topic>& topics, const std::string& type) {
  for (const Topic& t : topics) {
    if (t.type == type) return t;
  }
  throw std::invalid_argument("unknown type '" + type + "' (expected one of: " +
                              Join(DescribableTypes(), ", ") + ", or cameras MODEL)");
}

std::string CommonKeysNote(const Topic& t) {
  if (t.keys->common == nullptr) return "";
  std::vector<std::string> names;
  for (const KeyDoc& k : t.keys->common->keys) names.push_back(k.name);
  return t.keys->common->owner + " also has: " + Join(names, ", ");
}

// --- The head motion presets of follow_head's `motion.preset` ---------------
// Listed with their values in the units of the motion.* keys, so that what a
// key left out keeps can be looked up (sim/head_motion.cc holds the sources).

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

std::string Num(double v) {
  char text[32];
  // + 0.0: a negative zero (a normalised -y has x = -0) prints as "0".
  std::snprintf(text, sizeof text, "%.4g", v + 0.0);
  return text;
}

template <typename Vector>
std::string List(const Vector& v, double scale) {
  std::vector<std::string> items;
  for (Eigen::Index i = 0; i < v.size(); ++i) items.push_back(Num(scale * v[i]));
  // Appended piecewise: GCC 12 warns (-Wrestrict) on "[" + std::string.
  std::string out = "[";
  out += Join(items, ", ");
  out += ']';
  return out;
}

// Peak speed of a quintic move of `distance` in `duration` (1.875 · d / T).
std::string QuinticPeak(double distance, double duration_s) {
  return Num(1.875 * distance / duration_s);
}

std::string DriftText(const sim::HeadMotionOptions& o) {
  return List(o.drift_rate.head<3>(), 60e3) + " mm/min, " +
         List(o.drift_rate.tail<3>(), 60.0 * kDegPerRad) + " deg/min (random sign per axis)";
}

std::string SwayText(const sim::HeadMotionOptions& o) {
  return List(o.sway_amplitude.head<3>(), 1e3) + " mm, " +
         List(o.sway_amplitude.tail<3>(), kDegPerRad) + " deg at " + Num(o.sway_min_hz) + "–" +
         Num(o.sway_max_hz) + " Hz";
}

std::string ShiftsText(const sim::HeadMotionOptions& o) {
  if (!(o.shift_rate_per_s > 0.0)) return "none";
  return Num(60.0 * o.shift_rate_per_s) + "/min of up to " + Num(1e3 * o.shift_m) + " mm and " +
         Num(o.shift_rad * kDegPerRad) + " deg in " + Num(o.shift_min_s) + "–" +
         Num(o.shift_max_s) + " s";
}

std::string TurnsText(const sim::HeadMotionOptions& o) {
  if (!(o.turn_every_s > 0.0)) return "none";
  const double largest_deg = std::max(o.turn_yaw_rad, o.turn_pitch_rad) * kDegPerRad;
  return "every " + Num(o.turn_every_s) + " s from " + Num(o.turn_start_s) + " s: yaw up to " +
         Num(o.turn_yaw_rad * kDegPerRad) + " deg, pitch up to " +
         Num(o.turn_pitch_rad * kDegPerRad) + " deg, out in " + Num(o.turn_duration_s) +
         " s (peak " + QuinticPeak(largest_deg, o.turn_duration_s) + " deg/s), held " +
         Num(o.turn_hold_s) + " s";
}

std::string JerksText(const sim::HeadMotionOptions& o) {
  if (o.jerk_times_s.empty()) return "none";
  const Eigen::Map<const Eigen::VectorXd> times(o.jerk_times_s.data(),
                                                static_cast<Eigen::Index>(o.jerk_times_s.size()));
  const double mm = 1e3 * o.jerk_distance_m;
  return "at " + List(times, 1.0) + " s: " + Num(mm) + " mm along " +
         List(o.jerk_direction.normalized(), 1.0) + " in " + Num(o.jerk_duration_s) + " s (peak " +
         QuinticPeak(mm, o.jerk_duration_s) + " mm/s), held " + Num(o.jerk_hold_s) +
         " s, back in " + Num(o.jerk_return_s) + " s";
}

struct PresetValues {
  std::string name, summary, duration, drift, sway, shifts, turns, jerks;
};

PresetValues ValuesOf(const std::string& name) {
  sim::HeadMotionOptions o;
  sim::HeadMotionPreset(name, &o);
  return {name,
          sim::HeadMotionPresetSummary(name),
          Num(o.duration_s) + " s",
          DriftText(o),
          SwayText(o),
          ShiftsText(o),
          TurnsText(o),
          JerksText(o)};
}

const char* kPresetsIntro =
    "Motion presets (motion.preset; a motion.* key left out keeps the preset's value; "
    "directions in the start frame: x forward through the face, y to the subject's left, z up)";

std::string MotionPresetsText() {
  std::string out = "\n";
  out += Wrap(std::string(kPresetsIntro) + ":", "");
  for (const std::string& name : sim::HeadMotionPresetNames()) {
    const PresetValues v = ValuesOf(name);
    out += "  " + v.name + "\n" + Wrap(v.summary, "      ");
    for (const auto& [label, text] : {std::pair{"duration", v.duration},
                                      {"drift", v.drift},
                                      {"sway", v.sway},
                                      {"shifts", v.shifts},
                                      {"turns", v.turns},
                                      {"jerks", v.jerks}}) {
      out += Wrap(std::string(label) + " " + text, "      ");
    }
  }
  return out;
}

std::string MotionPresetsMarkdown() {
  std::string out = "\n";
  out += kPresetsIntro;
  out +=
      ":\n\n| preset | what | duration | drift | sway | shifts | turns | jerks |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& name : sim::HeadMotionPresetNames()) {
    const PresetValues v = ValuesOf(name);
    out += "| " + Code(v.name) + " | " + Cell(v.summary) + " | " + Cell(v.duration) + " | " +
           Cell(v.drift) + " | " + Cell(v.sway) + " | " + Cell(v.shifts) + " | " + Cell(v.turns) +
           " | " + Cell(v.jerks) + " |\n";
  }
  return out;
}

// What a topic documents beyond its keys and metrics.
std::string TopicAppendix(const Topic& t, bool markdown) {
  if (t.type != "follow_head") return "";
  return markdown ? MotionPresetsMarkdown() : MotionPresetsText();
}

// A metric's definition, with the judging rule of a safety metric.
std::string MetricDefinition(const MetricDoc& m) {
  return m.worst_case ? m.definition + "; safety: under --trials judged on the worst trial"
                      : m.definition;
}

std::string TypeText(const Topic& t) {
  std::string out = t.type + " (" + t.kind + "): " + t.summary + "\n";
  const std::string note = CommonKeysNote(t);
  out += "\nKeys" + (note.empty() ? std::string(":") : " (" + note + "):") + "\n";
  for (const KeyDoc& k : t.keys->keys) {
    std::string head = "  " + k.name + "  " + k.type;
    if (!k.unit.empty()) head += " [" + k.unit + "]";
    head += ", default " + DefaultText(k);
    if (!k.range.empty()) head += ", " + k.range;
    out += head + "\n" + Wrap(Meaning(k, false), "      ");
  }
  if (t.metrics != nullptr) {
    out += "\nMetrics (<step name>.<metric>; '*' stands for any suffix):\n";
    for (const MetricDoc& m : *t.metrics) {
      out += "  " + m.name + (m.unit.empty() ? "" : " [" + m.unit + "]") + "\n" +
             Wrap(MetricDefinition(m), "      ");
    }
  }
  out += TopicAppendix(t, false);
  return out;
}

std::string TypeMarkdown(const Topic& t) {
  std::string out = "### " + Code(t.type) + " (" + t.kind + ")\n\n" + t.summary + ".\n\n";
  const std::string note = CommonKeysNote(t);
  if (!note.empty()) out += "Keys (" + note + "):\n\n";
  out += "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyDoc& k : t.keys->keys) {
    out += "| " + Code(k.name) + " | " + Cell(k.type) + " | " + Cell(k.unit) + " | " +
           Cell(DefaultText(k)) + " | " + Cell(k.range) + " | " + Cell(Meaning(k, true)) + " |\n";
  }
  if (t.metrics != nullptr) {
    out += "\n| metric | unit | definition |\n|---|---|---|\n";
    for (const MetricDoc& m : *t.metrics) {
      out +=
          "| " + Code(m.name) + " | " + Cell(m.unit) + " | " + Cell(MetricDefinition(m)) + " |\n";
    }
  }
  out += TopicAppendix(t, true);
  return out;
}

}  // namespace

std::vector<std::string> DescribableTypes() {
  std::vector<std::string> names;
  for (const Topic& t : Topics()) names.push_back(t.type);
  return names;
}

std::string DescribeOverview(bool markdown) {
  if (markdown) {
    return "Step types:\n\n" + StepTypesMarkdownTable() + "\nWorld errors and sensors:\n\n" +
           WorldFeaturesMarkdownTable();
  }
  std::string out;
  std::string heading;
  for (const Topic& t : Topics()) {
    const std::string group = t.kind == "top level" || t.kind == "map of the top level"
                                  ? "The scenario file"
                              : t.kind == "step type"     ? "Step types"
                              : t.kind == "map of a step" ? "Other"
                                                          : t.kind + "s";
    if (group != heading) {
      heading = group;
      // Appended piecewise: GCC 12 warns (-Wrestrict) on "\n" + std::string.
      if (!out.empty()) out += '\n';
      out += heading;
      out += ":\n";
    }
    std::string head = "  " + t.type;
    head.resize(std::max<size_t>(head.size() + 2, 28), ' ');
    out += head + t.summary + "\n";
  }
  out +=
      "\ntestbed describe TYPE prints its keys and metrics; testbed describe cameras MODEL the "
      "cameras of an MJCF file or bundled model.\n";
  return out;
}

std::string DescribeType(const std::string& type, bool markdown) {
  const std::vector<Topic> topics = Topics();
  const Topic& t = FindTopic(topics, type);
  return markdown ? TypeMarkdown(t) : TypeText(t);
}

std::string DescribeAllMarkdown() {
  std::string out =
      "# Scenario keys and metrics\n\n"
      "<!-- generated by: testbed describe --update-readme README.md; do not edit -->\n\n"
      "Every key a scenario file's top level, its `world:` map, each step type, `world.errors` "
      "/ `world.sensors` type and `render:` map accepts, and every metric a step records, from the "
      "tables the parsers are checked "
      "against (`testbed describe TYPE` prints the same). A default in parentheses is not "
      "written into the resolved scenario (it is computed from the robot or model, or stays "
      "implicit); any other default is exactly what `testbed dump` fills in.\n";
  for (const Topic& t : Topics()) {
    out += '\n';
    out += TypeMarkdown(t);
  }
  return out;
}

std::string StepTypesMarkdownTable() {
  std::string out = "| type | what | metrics |\n|---|---|---|\n";
  for (const StepTypeInfo& t : StepTypes()) {
    std::vector<std::string> names;
    for (const MetricDoc& m : t.metrics) names.push_back(Code(m.name));
    out += "| [" + Code(t.type) + "](docs/scenario_keys.md#" + Anchor(t.type, "step type") +
           ") | " + Cell(t.summary) + " | " + Cell(Join(names, ", ")) + " |\n";
  }
  return out;
}

std::string WorldFeaturesMarkdownTable() {
  std::string out = "| type | what | keys |\n|---|---|---|\n";
  auto rows = [&](const std::vector<WorldFeatureType>& types, const std::string& list) {
    for (const WorldFeatureType& t : types) {
      std::vector<std::string> names;
      for (const KeyDoc& k : t.keys.keys) {
        if (k.name.find_first_of(".[") == std::string::npos) names.push_back(Code(k.name));
      }
      out += "| [" + Code(list + ": " + t.type) + "](docs/scenario_keys.md#" +
             Anchor(t.type, "world." + list + " type") + ") | " + Cell(t.summary) + " | " +
             Cell(Join(names, ", ")) + " |\n";
    }
  };
  rows(ErrorTypes(), "errors");
  rows(SensorTypes(), "sensors");
  return out;
}

}  // namespace testbed::runner
