// An absolute path escapes every include view.
#include "/work/main/sim/world.h"
