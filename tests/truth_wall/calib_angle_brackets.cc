// Must not compile: calib/ may not see the simulated world.
#include <sim/world.h>
