// Relative to the including file.
#include "../sim/world.h"
