// The key tables are enforced: a parser that reads a key its table does not
// document, or passes a default the table does not state, fails loudly, and
// the loader hands every step and world entry its type's table.

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "runner/scenario/key_read_log.h"
#include "runner/scenario/scenario_docs.h"
#include "runner/scenario/scenario_loader.h"
#include "runner/scenario/yaml_reader.h"
#include "runner/steps/step_docs.h"
#include "runner/steps/step_types.h"
#include "runner/world/world_feature.h"

namespace testbed::runner {
namespace {

YamlValue Parse(const std::string& text) {
  return YamlValue(YAML::Load(text), "",
                   std::make_shared<SourceMap>(Source{"test.yaml", ".", true}));
}

const KeyTable& Table() {
  static const KeyTable table{"step type example",
                              {{"poses", "integer", "", "50", "in [1, 100]", "poses"},
                               {"design", "string", "", "d_optimal", "", "design"},
                               {"random", "map", "", "", "", "draws"},
                               {"random.sigma_m", "number", "m", "0", "in [0, 1]", "σ"},
                               {"links", "list of map", "", "", "", "links"},
                               {"links[].mass_kg", "number", "kg", kRequired, "> 0", "mass"},
                               {"copy", "map", "", "", "", "any names"},
                               {"copy.*", "string", "", "", "", "a metric"}}};
  return table;
}

std::string LogicError(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(KeyDocsTest, DocumentedKeysAndDefaultsRead) {
  const YamlValue v = Parse("{random: {sigma_m: 0.5}, links: [{mass_kg: 2}], copy: {a: b.c}}");
  MapReader r(v, &Table());
  EXPECT_EQ(r.Integer("poses", 50, Range::Between(1, 100)), 50);
  EXPECT_EQ(r.String("design", "d_optimal"), "d_optimal");
  MapReader random(*r.Optional("random"));
  EXPECT_EQ(random.Number("sigma_m", 0.0, Range::Between(0, 1)), 0.5);
  for (const YamlValue& item : r.Optional("links")->AsSequence()) {
    MapReader link(item);
    EXPECT_EQ(link.Required("mass_kg").AsNumber(), 2.0);
  }
  MapReader copy(*r.Optional("copy"));
  EXPECT_EQ(copy.Optional("a")->AsString(), "b.c");
  r.Finish();
}

TEST(KeyDocsTest, AnUndocumentedKeyIsAProgrammingError) {
  const YamlValue v = Parse("{random: {}, links: [{}]}");
  MapReader r(v, &Table());
  EXPECT_EQ(LogicError([&] { r.Number("settle_s", 0.0); }),
            "the parser of step type example reads key 'settle_s', which its key table does not "
            "document");
  // Nested maps and list items are checked at their path.
  MapReader random(*r.Optional("random"));
  EXPECT_NE(LogicError([&] { random.Number("rotation_rad", 0.0); }).find("'random.rotation_rad'"),
            std::string::npos);
  MapReader link(r.Optional("links")->AsSequence()[0]);
  EXPECT_NE(LogicError([&] { link.Optional("com_m"); }).find("'links[].com_m'"), std::string::npos);
}

TEST(KeyDocsTest, ADefaultOtherThanTheDocumentedOneIsAProgrammingError) {
  MapReader r(Parse("{}"), &Table());
  EXPECT_EQ(LogicError([&] { r.Integer("poses", 30, Range::Between(1, 100)); }),
            "the key table of step type example documents the default of 'poses' as '50', but its "
            "parser's default is '30'");
  EXPECT_NE(LogicError([&] { r.String("design", "random"); }), "");
}

TEST(KeyDocsTest, ATypeOrRangeOtherThanTheDocumentedOneIsAProgrammingError) {
  MapReader r(Parse("{}"), &Table());
  EXPECT_EQ(LogicError([&] { r.Number("poses", 50, Range::Between(1, 100)); }),
            "the key table of step type example documents 'poses' as integer, but its parser "
            "reads a number");
  EXPECT_EQ(LogicError([&] { r.Integer("poses", 50, Range::Between(1, 1000)); }),
            "the key table of step type example documents the range of 'poses' as 'in [1, 100]', "
            "but its parser's range is 'in [1, 1000]'");
}

TEST(KeyDocsTest, UnknownKeysListTheDocumentedOnes) {
  MapReader r(Parse("{posse: 3}"), &Table());
  r.Integer("poses", 50, Range::Between(1, 100));
  try {
    r.Finish();
    FAIL() << "an unknown key was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "unknown key 'posse' (expected one of: copy, design, links, poses, random)"),
              std::string::npos)
        << e.what();
  }
}

// The loader hands a step its type's table: a parser reading a key the
// table lacks fails on a bundled scenario.
TEST(KeyDocsTest, TheLoaderChecksStepsAgainstTheirTypesTable) {
  const Scenario s = LoadScenario(std::string(TESTBED_SCENARIOS_DIR) + "/smoke_panda.yaml");
  const StepTypeInfo& real = *FindStepType(s.steps.front().type);
  StepTypeInfo trimmed = real;
  std::erase_if(trimmed.keys.keys, [](const KeyDoc& k) { return k.name == "settle_s"; });
  const YAML::Node doc = YAML::Load(s.resolved_document);
  const YamlValue step =
      YamlValue(doc["steps"][0], "steps[0]", std::make_shared<SourceMap>(Source{"x", ".", true}));
  MapReader ok(step, &real.keys);
  EXPECT_NO_THROW(real.parse(ok, s));
  MapReader r(step, &trimmed.keys);
  EXPECT_NE(LogicError([&] { trimmed.parse(r, s); }).find("'settle_s'"), std::string::npos);
}

// Every step type's key table names each key once and states its type and
// meaning; every metric has a definition.
TEST(KeyDocsTest, EveryTableIsComplete) {
  for (const StepTypeInfo& t : StepTypes()) {
    std::set<std::string> names;
    for (const KeyDoc& k : t.keys.keys) {
      EXPECT_TRUE(names.insert(k.name).second) << t.type << ": " << k.name << " twice";
      EXPECT_FALSE(k.type.empty()) << t.type << "." << k.name;
      EXPECT_FALSE(k.meaning.empty()) << t.type << "." << k.name;
    }
    EXPECT_FALSE(t.metrics.empty()) << t.type;
    for (const MetricDoc& m : t.metrics) EXPECT_FALSE(m.definition.empty()) << t.type << m.name;
  }
}

// The other direction: every documented key is still asked for by its
// parser when the bundled scenarios and the test data load.
TEST(KeyDocsTest, EveryDocumentedKeyIsRead) {
  std::set<const KeyDoc*> read;
  SetKeyReadObserver([&](const KeyTable&, const KeyDoc& doc) { read.insert(&doc); });
  int loaded = 0;
  for (const char* dir : {TESTBED_SCENARIOS_DIR, TESTBED_TEST_DATA_DIR}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      try {
        LoadScenario(entry.path().string());
        ++loaded;
      } catch (const ScenarioError&) {
        // Files that test a refusal still read the keys before it.
      } catch (const std::runtime_error&) {
        // Not a scenario (a robot description, a stored report).
      }
    }
  }
  SetKeyReadObserver({});
  EXPECT_GE(loaded, 40);
  std::vector<const KeyTable*> tables = {&RenderKeys(), &ScenarioKeys(), &WorldKeys()};
  for (const StepTypeInfo& t : StepTypes()) tables.push_back(&t.keys);
  for (const WorldFeatureType& t : ErrorTypes()) tables.push_back(&t.keys);
  for (const WorldFeatureType& t : SensorTypes()) tables.push_back(&t.keys);
  std::string unread;
  for (const KeyTable* table : tables) {
    for (const KeyDoc& doc : table->keys) {
      // `extends` is merged away before the loader reads the document.
      if (table == &ScenarioKeys() && doc.name == "extends") continue;
      if (!read.count(&doc)) unread += "\n  " + table->owner + ": " + doc.name;
    }
  }
  EXPECT_TRUE(unread.empty()) << "documented but never read:" << unread;
}

}  // namespace
}  // namespace testbed::runner
