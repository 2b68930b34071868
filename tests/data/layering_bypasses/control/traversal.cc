// A ../ segment.
#include "control/../sim/world.h"
