// Must not compile: planning/ may not see the injected truth.
#include "planning/../runner/world/truth.h"
