// Must not compile: control/ sees the ToF readings, not the simulated sensor.
#include "sim/vl6180x.h"
