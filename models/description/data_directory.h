#pragma once
// Where the bundled data (models/: MJCF scenes, robots/ description files)
// is found at run time, so that an installed testbed reads its own copy and
// never the source tree it was built from. In order:
//  0. `testbed --models-dir DIR` (OverrideModelsDirectory);
//  1. the environment variable TESTBED_MODELS_DIR (a folder that does not
//     exist is an error, never a silent fallback to the bundled data);
//  2. <prefix>/share/testbed/models beside an installed binary
//     (<prefix>/bin/testbed, as `cmake --install` lays it out);
//  3. the source tree's models/ (a binary run from its build tree).

#include <string>

namespace testbed::models {

/// The models folder (no trailing slash), resolved once per process.
const std::string& ModelsDirectory();

/// How ModelsDirectory() was found: "option", "environment", "installed" or
/// "source tree" (for `testbed --version`).
const std::string& ModelsDirectoryOrigin();

/// Makes `dir` the models folder. Throws std::invalid_argument when it is not
/// a folder, or when ModelsDirectory() was already resolved.
void OverrideModelsDirectory(const std::string& dir);

/// "" when TESTBED_MODELS_DIR is unset or names a folder, else the message
/// that says it does not (checked before anything reads the data).
std::string ModelsEnvironmentProblem();

}  // namespace testbed::models
