#pragma once
// Where the bundled data (models/: MJCF scenes, robots/ description files)
// is found at run time, so that an installed testbed reads its own copy and
// never the source tree it was built from. In order:
//  1. the environment variable TESTBED_MODELS_DIR, if it names a folder;
//  2. <prefix>/share/testbed/models beside an installed binary
//     (<prefix>/bin/testbed, as `cmake --install` lays it out);
//  3. the source tree's models/ (a binary run from its build tree).

#include <string>

namespace testbed::models {

/// The models folder (no trailing slash), resolved once per process.
const std::string& ModelsDirectory();

/// How ModelsDirectory() was found: "environment", "installed" or "source
/// tree" (for `testbed --version`).
const std::string& ModelsDirectoryOrigin();

}  // namespace testbed::models
