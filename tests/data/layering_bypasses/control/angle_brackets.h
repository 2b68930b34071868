// Angle brackets.
#include <sim/world.h>
