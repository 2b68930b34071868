// A macro: what it names cannot be checked.
#define WORLD "sim/world.h"
#include WORLD
