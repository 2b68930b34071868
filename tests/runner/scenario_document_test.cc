// Scenario documents: `extends:` merges a base under a file (maps by key,
// named lists by name, null removes), `--set` overrides on top, every error
// names the source it came from (base file, extending file or option) with
// its line, and every bundled scenario dumps to YAML that validates and dumps
// to the same bytes again.

#include "runner/scenario/scenario_document.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "runner/scenario/scenario_loader.h"

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

std::string Data(const std::string& name) {
  return std::string(TESTBED_TEST_DATA_DIR) + "/extends/" + name;
}

// The message of the ScenarioError that loading throws ("" if none).
std::string LoadError(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenario(file, overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioDocumentTest, ExtendsMergesMapsAndNamedListsAndRemovesNulls) {
  const ScenarioDocument doc = LoadScenarioDocument(Data("child.yaml"));
  const YAML::Node& root = doc.root;
  EXPECT_FALSE(root["extends"]);
  EXPECT_EQ(root["name"].as<std::string>(), "child_scenario");
  EXPECT_EQ(root["seed"].as<int>(), 6);
  // Objects merged by name: box moved (its shape and size kept), pole added.
  const YAML::Node objects = root["world"]["objects"];
  ASSERT_EQ(objects.size(), 3u);
  EXPECT_EQ(objects[0]["name"].as<std::string>(), "ball");
  EXPECT_EQ(objects[1]["name"].as<std::string>(), "box");
  EXPECT_EQ(objects[1]["shape"].as<std::string>(), "box");
  EXPECT_DOUBLE_EQ(objects[1]["position_m"][1].as<double>(), -0.4);
  EXPECT_EQ(objects[2]["name"].as<std::string>(), "pole");
  // A step key replaced, the others kept; lists other than named ones replace.
  const YAML::Node step = root["steps"][0];
  EXPECT_EQ(step["segment_durations_s"].size(), 1u);
  EXPECT_DOUBLE_EQ(step["segment_durations_s"][0].as<double>(), 0.8);
  EXPECT_EQ(step["waypoints_rad"].size(), 2u);
  EXPECT_DOUBLE_EQ(step["settle_s"].as<double>(), 0.1);
  // Expectations: one removed by null, one added.
  EXPECT_TRUE(root["expect"]["track.joint_rms_rad"]);
  EXPECT_FALSE(root["expect"]["track.joint_max_error_rad"]);
  EXPECT_TRUE(root["expect"]["track.ee_max_error_mm"]);
  // The merged file is a valid scenario; the model path of the base
  // resolves against the base's folder.
  const Scenario s = LoadScenario(Data("child.yaml"));
  EXPECT_EQ(s.expectations.size(), 2u);
  EXPECT_TRUE(fs::is_regular_file(s.world.model_path)) << s.world.model_path;
}

TEST(ScenarioDocumentTest, SourcesAreTrackedThroughMerges) {
  const ScenarioDocument doc = LoadScenarioDocument(Data("child.yaml"));
  const SourceMap& sources = *doc.sources;
  EXPECT_EQ(sources.SourceOf("name").label, Data("child.yaml"));
  EXPECT_EQ(sources.SourceOf("robots[0]").label, Data("base.yaml"));
  EXPECT_EQ(sources.SourceOf("world.objects[0].shape").label, Data("base.yaml"));
  EXPECT_EQ(sources.SourceOf("world.objects[1].position_m[1]").label, Data("child.yaml"));
  EXPECT_EQ(sources.SourceOf("world.objects[1].shape").label, Data("base.yaml"));
  EXPECT_EQ(sources.SourceOf("world.objects[2]").label, Data("child.yaml"));
  EXPECT_EQ(sources.SourceOf("steps[0].waypoints_rad").label, Data("base.yaml"));
  EXPECT_EQ(sources.SourceOf("steps[0].segment_durations_s[0]").label, Data("child.yaml"));
}

TEST(ScenarioDocumentTest, ErrorsNameTheFileAndLineTheValueCameFrom) {
  // A bad key in the base, loaded through an extending file.
  EXPECT_EQ(LoadError(Data("extends_bad_base.yaml")),
            Data("bad_base.yaml") +
                ":12:5: steps[0].bogus_key: unknown key 'bogus_key' (expected one of: "
                "control_rate_hz, feedforward, kd_Nms_per_rad, kp_Nm_per_rad, name, render, "
                "robot, segment_durations_s, settle_s, type, waypoints_rad)");
  // A bad value two levels down names that file.
  EXPECT_EQ(LoadError(Data("grandchild_bad_value.yaml")),
            Data("grandchild_bad_value.yaml") +
                ":5:15: steps[0].settle_s: expected a number in [0, 3600], got -1");
  // Keys an extending file adds to its base's maps keep their lines.
  EXPECT_EQ(LoadError(Data("child_bad_expectation.yaml")),
            Data("child_bad_expectation.yaml") +
                ":6:25: expect.track.joint_rms_rad.maxx: unknown key 'maxx' (expected one of: max, "
                "min)");
  EXPECT_EQ(LoadError(Data("child_unknown_metric.yaml")).substr(0, 100),
            (Data("child_unknown_metric.yaml") + ":5:3: expect.track.settle_time_s: step 'track'")
                .substr(0, 100));
}

TEST(ScenarioDocumentTest, BadExtendsAreClearErrors) {
  EXPECT_NE(LoadError(Data("cycle_a.yaml")).find("extends: extends itself through"),
            std::string::npos)
      << LoadError(Data("cycle_a.yaml"));
  EXPECT_EQ(LoadError(Data("missing_base.yaml")),
            Data("missing_base.yaml") +
                ":1:10: extends: base scenario not found: " + Data("no_such_base.yaml"));
  EXPECT_EQ(LoadError(Data("remove_missing.yaml")),
            Data("remove_missing.yaml") +
                ":3:3: expect.track.no_such_metric: a null value removes a key of the base "
                "scenario, but the base has no 'track.no_such_metric'");
  EXPECT_EQ(LoadError(Data("remove_missing_item.yaml")),
            Data("remove_missing_item.yaml") +
                ":4:7: world.objects: no item named 'table' in the base scenario to remove");
}

TEST(ScenarioDocumentTest, OverridesAddressKeysIndicesAndNames) {
  const Scenario s = LoadScenario(Data("base.yaml"), {"seed=99", "steps.track.settle_s=0.5",
                                                      "world.objects[1].position_m=[0.4, 0.4, 0.2]",
                                                      "steps.0.segment_durations_s=[0.7]"});
  EXPECT_EQ(s.seed, 99u);
  EXPECT_DOUBLE_EQ(s.world.objects[1].position_m.x(), 0.4);
  const ScenarioDocument doc =
      LoadScenarioDocument(Data("base.yaml"), {"steps.track.settle_s=0.5"});
  EXPECT_DOUBLE_EQ(doc.root["steps"][0]["settle_s"].as<double>(), 0.5);
  EXPECT_EQ(doc.sources->SourceOf("steps[0].settle_s").label, "--set steps.track.settle_s=0.5");
}

TEST(ScenarioDocumentTest, OverridesAddressExpectationsByMetricName) {
  // A metric name has dots of its own: the expectation the file has wins,
  // and a final min or max addresses its bound.
  const ScenarioDocument tighter =
      LoadScenarioDocument(Data("base.yaml"), {"expect.track.joint_rms_rad.max=0.02"});
  EXPECT_DOUBLE_EQ(tighter.root["expect"]["track.joint_rms_rad"]["max"].as<double>(), 0.02);
  EXPECT_EQ(tighter.root["expect"].size(), 2u);
  const Scenario replaced =
      LoadScenario(Data("base.yaml"), {"expect.track.joint_max_error_rad={min: 0, max: 0.2}"});
  ASSERT_EQ(replaced.expectations.size(), 2u);
  for (const Expectation& e : replaced.expectations) {
    if (e.metric != "track.joint_max_error_rad") continue;
    EXPECT_EQ(e.min, 0.0);
    EXPECT_EQ(e.max, 0.2);
  }
  const Scenario added = LoadScenario(Data("base.yaml"), {"expect.track.ee_rms_error_mm.max=5"});
  EXPECT_EQ(added.expectations.size(), 3u);
  // A new metric that the step does not have is the option's error.
  EXPECT_EQ(LoadError(Data("base.yaml"), {"expect.track.settle_time_s.max=3"}),
            "--set expect.track.settle_time_s.max=3: expect.track.settle_time_s: step 'track' "
            "(track_joint_trajectory) has no metric 'settle_time_s' (it has: joint_rms_rad, "
            "joint_max_error_rad, ee_rms_error_mm, ee_max_error_mm, duration_s)");
}

TEST(ScenarioDocumentTest, NullOverrideRemovesAKeyAsUnderExtends) {
  const Scenario s = LoadScenario(Data("base.yaml"), {"expect.track.joint_rms_rad=null"});
  ASSERT_EQ(s.expectations.size(), 1u);
  EXPECT_EQ(s.expectations[0].metric, "track.joint_max_error_rad");
  // A removed step key takes its default again.
  const ScenarioDocument doc = LoadScenarioDocument(Data("base.yaml"), {"steps.track.settle_s=~"});
  EXPECT_FALSE(doc.root["steps"][0]["settle_s"]);
  EXPECT_EQ(LoadError(Data("base.yaml"), {"expect.track.nothing=null"}),
            "--set expect.track.nothing=null: expect.track.nothing: null removes a key, but there "
            "is no 'track.nothing' here");
  EXPECT_EQ(LoadError(Data("base.yaml"), {"steps.track=null"}),
            "--set steps.track=null: steps[0]: null removes a key of a map; a list item stays");
}

// Found by the overrides fuzzer: an expectation addressed after an earlier
// override removed the whole block threw yaml-cpp's InvalidNode, an error
// without a location.
TEST(ScenarioDocumentTest, AnExpectationAfterItsBlockWasRemovedIsAddedBack) {
  const ScenarioDocument doc = LoadScenarioDocument(
      // base.yaml has no tolerances: block; the expect: block is removed first.
      Data("base.yaml"),
      {"expect=~", "expect.track.joint_rms_rad.max=1", "tolerances.track.joint_rms_rad.rtol=0.1"});
  EXPECT_EQ(doc.root["expect"].size(), 1u);
  EXPECT_DOUBLE_EQ(doc.root["expect"]["track.joint_rms_rad"]["max"].as<double>(), 1.0);
  EXPECT_DOUBLE_EQ(doc.root["tolerances"]["track.joint_rms_rad"]["rtol"].as<double>(), 0.1);
  EXPECT_EQ(LoadError(Data("base.yaml"), {"expect=~", "expect[=1"}),
            "--set expect[=1: expect[: empty key in the path 'expect['");
}

TEST(ScenarioDocumentTest, BadOverridesAreClearErrors) {
  EXPECT_EQ(LoadError(Data("base.yaml"), {"steps.track.settle_s=-2"}),
            "--set steps.track.settle_s=-2: steps[0].settle_s: expected a number in [0, 3600], "
            "got -2");
  EXPECT_EQ(LoadError(Data("base.yaml"), {"steps.plan.settle_s=1"}),
            "--set steps.plan.settle_s=1: steps: no item 'plan' in this list (it has 1 items: "
            "track)");
  EXPECT_NE(LoadError(Data("base.yaml"), {"steps.track.setle_s=1"})
                .find("--set steps.track.setle_s=1: steps[0].setle_s: unknown key 'setle_s'"),
            std::string::npos);
  EXPECT_EQ(LoadError(Data("base.yaml"), {"seed"}),
            "--set seed: expected key.path=value (e.g. --set steps.calibration.poses=80)");
  EXPECT_EQ(LoadError(Data("base.yaml"), {"name.x=1"}),
            "--set name.x=1: name: 'x' goes below a single value ('base_scenario')");
}

// Every bundled scenario: the dump validates and dumps to the same bytes.
TEST(ScenarioDocumentTest, EveryBundledScenarioDumpsToAFixedPoint) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(TESTBED_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = LoadScenario(entry.path().string());
    const fs::path dumped =
        fs::temp_directory_path() / ("dump_" + entry.path().filename().string());
    std::ofstream(dumped) << s.resolved_document;
    const Scenario again = LoadScenario(dumped.string());
    EXPECT_EQ(again.resolved_document, s.resolved_document) << entry.path();
    EXPECT_EQ(again.name, s.name);
    EXPECT_EQ(again.steps.size(), s.steps.size());
    EXPECT_EQ(again.expectations.size(), s.expectations.size());
    fs::remove(dumped);
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

}  // namespace
}  // namespace testbed::runner
