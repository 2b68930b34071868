// What `testbed describe scenario` and `describe world` print; the
// scenario loader is checked against them.
#include "runner/scenario/scenario_docs.h"

namespace testbed::runner {

const KeyTable& ScenarioKeys() {
  static const KeyTable keys{
      "the scenario file",
      {{"name", "string", "", kRequired, "letters, digits, _ and -",
        "the scenario's name (the report's title and the output's)"},
       {"description", "string", "", "", "", "one line on what the scenario shows"},
       {"extends", "string", "", "", "a scenario file",
        "a base scenario, relative to this file: maps merge by key, named lists (steps, "
        "world.objects, world.errors, world.sensors) by name, KEY: null removes the base's key "
        "and {name: X, remove: true} its item X"},
       {"seed", "integer", "", "0", "in [0, 9.0072e+15]",
        "the run seed; every random stream (errors, sensors, steps) is drawn from it by name "
        "(run --seed N overrides it)"},
       {"monte_carlo", "map", "", "", "", "repeat the whole scenario over independent seeds"},
       {"monte_carlo.trials", "integer", "", kRequired, "in [1, 100000]",
        "trials; expectations then name summaries (<metric>.mean, .p95, …, run --trials N "
        "overrides it)"},
       {"sweep", "map", "", "", "",
        "key path → list of values: one run (or Monte Carlo) per point of the grid"},
       {"sweep.*", "list", "", "", "values of the key's kind (scalars, lists, maps)",
        "the values of the key path (as --set addresses it) this key names"},
       {"robots", "list", "", kRequired, "robots of the model",
        "the robots the scenario uses, by name (a bundled robot) or as {name, description}"},
       {"robots[].name", "string", "", kRequired, "a bundled robot, or any name with a description",
        "the robot (a bundled one's MJCF names and tables come from models/robots/<name>.yaml; "
        "a name the catalog does not know is the robot its description file describes)"},
       {"robots[].description", "string", "", "(the bundled one)",
        "a robot description file (relative to the scenario)",
        "the robot's description (models/robots/README.md) the estimators and controllers use, "
        "in place of the bundled one (e.g. a calibrated export)"},
       {"robots[].simulated_as", "string", "", "(the description the model fits)",
        "a description file the model fits to 0.01 mm",
        "the arm the simulation is: for a calibration of a robot of your own handed to a later "
        "run, the description its MJCF is built from (description: then within 20 mm of it)"},
       {"world", "map", "", "(scene.xml, no objects)", "", "the simulated cell", &WorldKeys()},
       {"steps", "list", "", kRequired, "at least one step",
        "what the scenario does, in order (testbed describe TYPE for each step type's keys)"},
       {"expect", "map", "", "", "",
        "metric → bounds: the run exits 1 if a metric misses one (report.json lists each)"},
       {"expect.*", "map", "", "", "{min: A} and/or {max: B}, min ≤ max",
        "the bounds of the metric <step>.<metric> this key names (under monte_carlo a summary: "
        "<step>.<metric>.p95, …)"},
       {"tolerances", "map", "", "", "",
        "metric → {rtol, atol}: how far the metric may move before `testbed compare` calls it "
        "changed (in report.json; the command line's --rtol/--atol for the others)"},
       {"tolerances.*", "map", "", "", "{rtol: R} and/or {atol: A}, each >= 0 (absent: 0)",
        "the tolerance of the metric this key names: unchanged if |new − old| <= atol + "
        "rtol·|old| (atol in the metric's unit)"}}};
  return keys;
}

const KeyTable& WorldKeys() {
  static const KeyTable keys{
      "world",
      {{"model", "string", "", "(models/scene.xml)", "an MJCF file",
        "the model, relative to the scenario file"},
       {"timestep_s", "number", "s", "0.001", "in [1e-05, 0.01]", "the physics timestep"},
       {"integrator", "enum{euler|rk4|implicit}", "", "(the model file's)", "",
        "MuJoCo's integrator (Euler treats joint damping implicitly too)"},
       {"objects", "list", "", "", "", "obstacles added to the model (planning sees them)"},
       {"objects[].name", "string", "", kRequired, "letters, digits, _ and -", "the object's name"},
       {"objects[].shape", "enum{sphere|box|capsule|cylinder}", "", kRequired, "", "its shape"},
       {"objects[].size_m", "vector[n]", "m", kRequired, "> 0",
        "MuJoCo's size: radius (sphere), half sizes (box), radius and half length (capsule, "
        "cylinder)"},
       {"objects[].position_m", "vector[3]", "m", kRequired, "", "its centre, world frame"},
       {"objects[].rpy_deg", "vector[3]", "deg", "[0, 0, 0]", "",
        "its orientation (roll, pitch, yaw about fixed x, y, z)"},
       {"objects[].rgba", "vector[4]", "", "", "in [0, 1]", "its colour in the frames"},
       {"errors", "list", "", "", "",
        "errors injected into the simulated robots (testbed describe TYPE for each type)"},
       {"sensors", "list", "", "", "",
        "sensors that measure the simulated world (testbed describe TYPE for each type)"}}};
  return keys;
}

}  // namespace testbed::runner
